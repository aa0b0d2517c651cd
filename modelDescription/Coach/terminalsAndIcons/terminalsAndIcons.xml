<?xml version="1.0" encoding="UTF-8"?>
<fmiTerminalsAndIcons fmiVersion="3.0">
  <Terminals>
    <Terminal name="contact_1" matchingRule="bus" terminalKind="org.driveby.wheel-contact" description="Wheelset 1 (leading) on the surface: its position, force and the surface under it">
      <TerminalMemberVariable variableName="x_1" memberName="position" variableKind="signal"/>
      <TerminalMemberVariable variableName="F_1" memberName="force" variableKind="signal"/>
      <TerminalMemberVariable variableName="y_1" memberName="surface" variableKind="signal"/>
    </Terminal>
    <Terminal name="contact_2" matchingRule="bus" terminalKind="org.driveby.wheel-contact" description="Wheelset 2 on the surface">
      <TerminalMemberVariable variableName="x_2" memberName="position" variableKind="signal"/>
      <TerminalMemberVariable variableName="F_2" memberName="force" variableKind="signal"/>
      <TerminalMemberVariable variableName="y_2" memberName="surface" variableKind="signal"/>
    </Terminal>
    <Terminal name="contact_3" matchingRule="bus" terminalKind="org.driveby.wheel-contact" description="Wheelset 3 on the surface">
      <TerminalMemberVariable variableName="x_3" memberName="position" variableKind="signal"/>
      <TerminalMemberVariable variableName="F_3" memberName="force" variableKind="signal"/>
      <TerminalMemberVariable variableName="y_3" memberName="surface" variableKind="signal"/>
    </Terminal>
    <Terminal name="contact_4" matchingRule="bus" terminalKind="org.driveby.wheel-contact" description="Wheelset 4 on the surface">
      <TerminalMemberVariable variableName="x_4" memberName="position" variableKind="signal"/>
      <TerminalMemberVariable variableName="F_4" memberName="force" variableKind="signal"/>
      <TerminalMemberVariable variableName="y_4" memberName="surface" variableKind="signal"/>
    </Terminal>
    <Terminal name="travel" matchingRule="bus" terminalKind="org.driveby.travel" description="The wheelsets' speed along the line, for the surface's speed">
      <TerminalMemberVariable variableName="axle_speed" memberName="speed" variableKind="signal"/>
    </Terminal>
  </Terminals>
</fmiTerminalsAndIcons>
