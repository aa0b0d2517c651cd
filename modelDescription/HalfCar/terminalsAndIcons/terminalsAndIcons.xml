<?xml version="1.0" encoding="UTF-8"?>
<fmiTerminalsAndIcons fmiVersion="3.0">
  <Terminals>
    <Terminal name="contact_1" matchingRule="bus" terminalKind="org.driveby.wheel-contact" description="Wheel 1 on the surface: connect to a Track or Road contact_1">
      <TerminalMemberVariable variableName="x_1" memberName="position" variableKind="signal"/>
      <TerminalMemberVariable variableName="F_1" memberName="force" variableKind="signal"/>
      <TerminalMemberVariable variableName="y_1" memberName="surface" variableKind="signal"/>
      <TerminalMemberVariable variableName="y_1_ref" memberName="surface_ref" variableKind="signal"/>
      <TerminalMemberVariable variableName="dF_dy_11" memberName="dF_dy_1" variableKind="signal"/>
      <TerminalMemberVariable variableName="dF_dy_12" memberName="dF_dy_2" variableKind="signal"/>
      <TerminalMemberVariable variableName="F_1_ref" memberName="force_ref" variableKind="signal"/>
      <TerminalMemberVariable variableName="dw_dF_11" memberName="dw_dF_1" variableKind="signal"/>
      <TerminalMemberVariable variableName="dw_dF_12" memberName="dw_dF_2" variableKind="signal"/>
    </Terminal>
    <Terminal name="contact_2" matchingRule="bus" terminalKind="org.driveby.wheel-contact" description="Wheel 2 on the surface: connect to a Track or Road contact_2">
      <TerminalMemberVariable variableName="x_2" memberName="position" variableKind="signal"/>
      <TerminalMemberVariable variableName="F_2" memberName="force" variableKind="signal"/>
      <TerminalMemberVariable variableName="y_2" memberName="surface" variableKind="signal"/>
      <TerminalMemberVariable variableName="y_2_ref" memberName="surface_ref" variableKind="signal"/>
      <TerminalMemberVariable variableName="dF_dy_21" memberName="dF_dy_1" variableKind="signal"/>
      <TerminalMemberVariable variableName="dF_dy_22" memberName="dF_dy_2" variableKind="signal"/>
      <TerminalMemberVariable variableName="F_2_ref" memberName="force_ref" variableKind="signal"/>
      <TerminalMemberVariable variableName="dw_dF_21" memberName="dw_dF_1" variableKind="signal"/>
      <TerminalMemberVariable variableName="dw_dF_22" memberName="dw_dF_2" variableKind="signal"/>
    </Terminal>
    <Terminal name="travel" matchingRule="bus" terminalKind="org.driveby.travel" description="The axles' speed along the line, for the surface's and the estimator's speed">
      <TerminalMemberVariable variableName="axle_speed" memberName="speed" variableKind="signal"/>
    </Terminal>
    <Terminal name="sensors" matchingRule="bus" terminalKind="org.driveby.body-sensors" description="The body's bounce acceleration and pitch rate, for the ProfileEstimator">
      <TerminalMemberVariable variableName="acc_s" memberName="acc_s" variableKind="signal"/>
      <TerminalMemberVariable variableName="pitch_rate" memberName="pitch_rate" variableKind="signal"/>
    </Terminal>
  </Terminals>
</fmiTerminalsAndIcons>
