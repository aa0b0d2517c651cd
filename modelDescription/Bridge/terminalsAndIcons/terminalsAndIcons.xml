<?xml version="1.0" encoding="UTF-8"?>
<fmiTerminalsAndIcons fmiVersion="3.0">
  <Terminals>
    <Terminal name="contact_1" matchingRule="bus" terminalKind="org.driveby.wheel-contact" description="The deck under wheel 1: connect to a HalfCar contact_1">
      <TerminalMemberVariable variableName="x_1" memberName="position" variableKind="signal"/>
      <TerminalMemberVariable variableName="F_1" memberName="force" variableKind="signal"/>
      <TerminalMemberVariable variableName="w_1" memberName="surface" variableKind="signal"/>
      <TerminalMemberVariable variableName="y_1_ref" memberName="surface_ref" variableKind="signal"/>
      <TerminalMemberVariable variableName="dF_dy_11" memberName="dF_dy_1" variableKind="signal"/>
      <TerminalMemberVariable variableName="dF_dy_12" memberName="dF_dy_2" variableKind="signal"/>
      <TerminalMemberVariable variableName="F_1_ref" memberName="force_ref" variableKind="signal"/>
      <TerminalMemberVariable variableName="dw_dF_11" memberName="dw_dF_1" variableKind="signal"/>
      <TerminalMemberVariable variableName="dw_dF_12" memberName="dw_dF_2" variableKind="signal"/>
    </Terminal>
    <Terminal name="contact_2" matchingRule="bus" terminalKind="org.driveby.wheel-contact" description="The deck under wheel 2: connect to a HalfCar contact_2">
      <TerminalMemberVariable variableName="x_2" memberName="position" variableKind="signal"/>
      <TerminalMemberVariable variableName="F_2" memberName="force" variableKind="signal"/>
      <TerminalMemberVariable variableName="w_2" memberName="surface" variableKind="signal"/>
      <TerminalMemberVariable variableName="y_2_ref" memberName="surface_ref" variableKind="signal"/>
      <TerminalMemberVariable variableName="dF_dy_21" memberName="dF_dy_1" variableKind="signal"/>
      <TerminalMemberVariable variableName="dF_dy_22" memberName="dF_dy_2" variableKind="signal"/>
      <TerminalMemberVariable variableName="F_2_ref" memberName="force_ref" variableKind="signal"/>
      <TerminalMemberVariable variableName="dw_dF_21" memberName="dw_dF_1" variableKind="signal"/>
      <TerminalMemberVariable variableName="dw_dF_22" memberName="dw_dF_2" variableKind="signal"/>
    </Terminal>
    <Terminal name="travel" matchingRule="bus" terminalKind="org.driveby.travel" description="The wheels' speed along the line">
      <TerminalMemberVariable variableName="speed" memberName="speed" variableKind="signal"/>
    </Terminal>
  </Terminals>
</fmiTerminalsAndIcons>
