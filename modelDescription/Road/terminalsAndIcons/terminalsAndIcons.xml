<?xml version="1.0" encoding="UTF-8"?>
<fmiTerminalsAndIcons fmiVersion="3.0">
  <Terminals>
    <Terminal name="contact_1" matchingRule="bus" terminalKind="org.driveby.wheel-contact" description="The road under wheel 1: connect to a HalfCar contact_1">
      <TerminalMemberVariable variableName="x_1" memberName="position" variableKind="signal"/>
      <TerminalMemberVariable variableName="y_1" memberName="surface" variableKind="signal"/>
    </Terminal>
    <Terminal name="contact_2" matchingRule="bus" terminalKind="org.driveby.wheel-contact" description="The road under wheel 2: connect to a HalfCar contact_2">
      <TerminalMemberVariable variableName="x_2" memberName="position" variableKind="signal"/>
      <TerminalMemberVariable variableName="y_2" memberName="surface" variableKind="signal"/>
    </Terminal>
    <Terminal name="travel" matchingRule="bus" terminalKind="org.driveby.travel" description="The wheels' speed along the road">
      <TerminalMemberVariable variableName="speed" memberName="speed" variableKind="signal"/>
    </Terminal>
  </Terminals>
</fmiTerminalsAndIcons>
