<?xml version="1.0" encoding="UTF-8"?>
<fmiTerminalsAndIcons fmiVersion="3.0">
  <Terminals>
    <Terminal name="sensors" matchingRule="bus" terminalKind="org.driveby.body-sensors" description="The measured body motion: connect to a HalfCar sensors">
      <TerminalMemberVariable variableName="acc_s" memberName="acc_s" variableKind="signal"/>
      <TerminalMemberVariable variableName="pitch_rate" memberName="pitch_rate" variableKind="signal"/>
    </Terminal>
    <Terminal name="travel" matchingRule="bus" terminalKind="org.driveby.travel" description="The vehicle's speed">
      <TerminalMemberVariable variableName="speed" memberName="speed" variableKind="signal"/>
    </Terminal>
  </Terminals>
</fmiTerminalsAndIcons>
