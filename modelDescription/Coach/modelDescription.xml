<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Coach" instantiationToken="{c0ac4e5b-3d1f-4b8e-9a7c-6f2e1d0b9a41}" description="The Manchester Benchmark bogie coach (Iwnicki 1998) in the pitch plane: car body, two bogies, four wheelsets; they couple to any track or road model" generationTool="driveby fmu-export 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="Coach" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUState="true" canSerializeFMUState="true" canBeInstantiatedOnlyOncePerProcess="false" hasEventMode="false" providesIntermediateUpdate="false" providesDirectionalDerivatives="true"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="m/N">
      <BaseUnit kg="-1" s="2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Time" quantity="Time" unit="s"/>
    <Float64Type name="Length" quantity="Length" unit="m"/>
    <Float64Type name="Mass" quantity="Mass" unit="kg"/>
    <Float64Type name="Force" quantity="Force" unit="N"/>
    <Float64Type name="Velocity" quantity="Velocity" unit="m/s"/>
    <Float64Type name="Acceleration" quantity="Acceleration" unit="m/s2"/>
    <Float64Type name="AngularVelocity" quantity="AngularVelocity" unit="rad/s"/>
    <Float64Type name="TranslationalSpringConstant" quantity="TranslationalSpringConstant" unit="N/m"/>
    <Float64Type name="TranslationalCompliance" quantity="TranslationalCompliance" unit="m/N"/>
    <Float64Type name="TranslationalDampingConstant" quantity="TranslationalDampingConstant" unit="N.s/m"/>
    <Float64Type name="MomentOfInertia" quantity="MomentOfInertia" unit="kg.m2"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Calls that return fmi3Error, with the reason"/>
    <Category name="logStatusWarning" description="Calls that return fmi3Warning"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" declaredType="Time"/>
    <Float64 name="m_body" valueReference="1" description="Car body mass" causality="parameter" variability="fixed" declaredType="Mass" start="32000.0"/>
    <Float64 name="I_body" valueReference="2" description="Car body pitch moment of inertia" causality="parameter" variability="fixed" declaredType="MomentOfInertia" start="1970000.0"/>
    <Float64 name="m_bogie" valueReference="3" description="Bogie frame mass (each)" causality="parameter" variability="fixed" declaredType="Mass" start="2615.0"/>
    <Float64 name="I_bogie" valueReference="4" description="Bogie frame pitch moment of inertia (each)" causality="parameter" variability="fixed" declaredType="MomentOfInertia" start="1476.0"/>
    <Float64 name="m_wheelset" valueReference="5" description="Wheelset mass (each)" causality="parameter" variability="fixed" declaredType="Mass" start="1813.0"/>
    <Float64 name="K_primary" valueReference="6" description="Primary suspension stiffness a wheelset" causality="parameter" variability="fixed" declaredType="TranslationalSpringConstant" start="2400000.0"/>
    <Float64 name="C_primary" valueReference="7" description="Primary suspension damping a wheelset" causality="parameter" variability="fixed" declaredType="TranslationalDampingConstant" start="8000.0"/>
    <Float64 name="K_secondary" valueReference="8" description="Secondary suspension stiffness a bogie" causality="parameter" variability="fixed" declaredType="TranslationalSpringConstant" start="860000.0"/>
    <Float64 name="C_secondary" valueReference="9" description="Secondary suspension damping a bogie" causality="parameter" variability="fixed" declaredType="TranslationalDampingConstant" start="40000.0"/>
    <Float64 name="bogie_wheelbase" valueReference="10" description="Distance between a bogie's wheelsets" causality="parameter" variability="fixed" declaredType="Length" start="2.56"/>
    <Float64 name="bogie_spacing" valueReference="11" description="Distance between the bogie centres" causality="parameter" variability="fixed" declaredType="Length" start="19.0"/>
    <Float64 name="K_contact" valueReference="12" description="Wheel-rail contact stiffness a wheelset (both rails; a linearised Hertz contact)" causality="parameter" variability="fixed" declaredType="TranslationalSpringConstant" start="2217568685.6373277"/>
    <Float64 name="speed" valueReference="13" description="Vehicle speed along the line, linear over each step (positions are its exact integral); set once before initialisation, a constant speed" causality="input" variability="continuous" declaredType="Velocity" start="20.0"/>
    <Float64 name="x_start" valueReference="14" description="Position of wheelset 1 (leading) at the start time" causality="parameter" variability="fixed" declaredType="Length" start="0.0"/>
    <Float64 name="gamma" valueReference="15" description="Newmark gamma (beta = (0.5 + gamma)^2 / 4)" causality="parameter" variability="fixed" start="0.5"/>
    <Float64 name="g" valueReference="16" description="Gravity (static wheel loads)" causality="parameter" variability="fixed" declaredType="Acceleration" start="9.81"/>
    <Int32 name="rails" valueReference="17" description="How many rails share each wheelset's force: F_1 .. F_4 and their map are a rail's (2: a Track of one rail; 1: the wheelset's whole force, for a road or a rail model that carries both)" causality="parameter" variability="fixed" start="2"/>
    <Float64 name="y_1" valueReference="18" description="Surface elevation under wheelset 1 (up positive)" causality="input" variability="continuous" declaredType="Length" start="0.0"/>
    <Float64 name="y_2" valueReference="19" description="Surface elevation under wheelset 2 (up positive)" causality="input" variability="continuous" declaredType="Length" start="0.0"/>
    <Float64 name="y_3" valueReference="20" description="Surface elevation under wheelset 3 (up positive)" causality="input" variability="continuous" declaredType="Length" start="0.0"/>
    <Float64 name="y_4" valueReference="21" description="Surface elevation under wheelset 4 (up positive)" causality="input" variability="continuous" declaredType="Length" start="0.0"/>
    <Float64 name="acc_s" valueReference="22" description="Car body bounce acceleration at its centre" causality="output" variability="continuous" declaredType="Acceleration"/>
    <Float64 name="pitch_rate" valueReference="23" description="Car body pitch rate" causality="output" variability="continuous" declaredType="AngularVelocity"/>
    <Float64 name="acc_bogie_1" valueReference="24" description="Leading bogie frame's bounce acceleration at its centre" causality="output" variability="continuous" declaredType="Acceleration"/>
    <Float64 name="pitch_rate_bogie_1" valueReference="25" description="Leading bogie frame's pitch rate" causality="output" variability="continuous" declaredType="AngularVelocity"/>
    <Float64 name="acc_bogie_2" valueReference="26" description="Trailing bogie frame's bounce acceleration at its centre" causality="output" variability="continuous" declaredType="Acceleration"/>
    <Float64 name="pitch_rate_bogie_2" valueReference="27" description="Trailing bogie frame's pitch rate" causality="output" variability="continuous" declaredType="AngularVelocity"/>
    <Float64 name="acc_axle_1" valueReference="28" description="Axle box acceleration of wheelset 1" causality="output" variability="continuous" declaredType="Acceleration"/>
    <Float64 name="acc_axle_2" valueReference="29" description="Axle box acceleration of wheelset 2" causality="output" variability="continuous" declaredType="Acceleration"/>
    <Float64 name="acc_axle_3" valueReference="30" description="Axle box acceleration of wheelset 3" causality="output" variability="continuous" declaredType="Acceleration"/>
    <Float64 name="acc_axle_4" valueReference="31" description="Axle box acceleration of wheelset 4" causality="output" variability="continuous" declaredType="Acceleration"/>
    <Float64 name="x_1" valueReference="32" description="Position of wheelset 1 (leading)" causality="output" variability="continuous" declaredType="Length"/>
    <Float64 name="x_2" valueReference="33" description="Position of wheelset 2" causality="output" variability="continuous" declaredType="Length"/>
    <Float64 name="x_3" valueReference="34" description="Position of wheelset 3" causality="output" variability="continuous" declaredType="Length"/>
    <Float64 name="x_4" valueReference="35" description="Position of wheelset 4" causality="output" variability="continuous" declaredType="Length"/>
    <Float64 name="F_1" valueReference="36" description="Force of wheelset 1 on each of its rails (the whole wheelset's with rails = 1), down positive" causality="output" variability="continuous" declaredType="Force"/>
    <Float64 name="F_2" valueReference="37" description="Force of wheelset 2 on each of its rails (the whole wheelset's with rails = 1), down positive" causality="output" variability="continuous" declaredType="Force"/>
    <Float64 name="F_3" valueReference="38" description="Force of wheelset 3 on each of its rails (the whole wheelset's with rails = 1), down positive" causality="output" variability="continuous" declaredType="Force"/>
    <Float64 name="F_4" valueReference="39" description="Force of wheelset 4 on each of its rails (the whole wheelset's with rails = 1), down positive" causality="output" variability="continuous" declaredType="Force"/>
    <Float64 name="axle_speed" valueReference="40" description="Speed of the wheelsets along the line (for the speed input of Road and Track)" causality="output" variability="continuous" declaredType="Velocity"/>
    <Float64 name="t_outputs" valueReference="41" description="Time of the sensors' outputs: the current time once inputs are set, the previous communication point while they are held after a step (F_1 .. F_4 are always the current step's, for the profile y_ref)" causality="output" variability="continuous" declaredType="Time"/>
    <Float64 name="dF_dy_11" valueReference="42" description="dF_1/dy_1 of the pending step" causality="output" variability="continuous" declaredType="TranslationalSpringConstant"/>
    <Float64 name="dF_dy_12" valueReference="43" description="dF_1/dy_2 of the pending step" causality="output" variability="continuous" declaredType="TranslationalSpringConstant"/>
    <Float64 name="dF_dy_13" valueReference="44" description="dF_1/dy_3 of the pending step" causality="output" variability="continuous" declaredType="TranslationalSpringConstant"/>
    <Float64 name="dF_dy_14" valueReference="45" description="dF_1/dy_4 of the pending step" causality="output" variability="continuous" declaredType="TranslationalSpringConstant"/>
    <Float64 name="dF_dy_21" valueReference="46" description="dF_2/dy_1 of the pending step" causality="output" variability="continuous" declaredType="TranslationalSpringConstant"/>
    <Float64 name="dF_dy_22" valueReference="47" description="dF_2/dy_2 of the pending step" causality="output" variability="continuous" declaredType="TranslationalSpringConstant"/>
    <Float64 name="dF_dy_23" valueReference="48" description="dF_2/dy_3 of the pending step" causality="output" variability="continuous" declaredType="TranslationalSpringConstant"/>
    <Float64 name="dF_dy_24" valueReference="49" description="dF_2/dy_4 of the pending step" causality="output" variability="continuous" declaredType="TranslationalSpringConstant"/>
    <Float64 name="dF_dy_31" valueReference="50" description="dF_3/dy_1 of the pending step" causality="output" variability="continuous" declaredType="TranslationalSpringConstant"/>
    <Float64 name="dF_dy_32" valueReference="51" description="dF_3/dy_2 of the pending step" causality="output" variability="continuous" declaredType="TranslationalSpringConstant"/>
    <Float64 name="dF_dy_33" valueReference="52" description="dF_3/dy_3 of the pending step" causality="output" variability="continuous" declaredType="TranslationalSpringConstant"/>
    <Float64 name="dF_dy_34" valueReference="53" description="dF_3/dy_4 of the pending step" causality="output" variability="continuous" declaredType="TranslationalSpringConstant"/>
    <Float64 name="dF_dy_41" valueReference="54" description="dF_4/dy_1 of the pending step" causality="output" variability="continuous" declaredType="TranslationalSpringConstant"/>
    <Float64 name="dF_dy_42" valueReference="55" description="dF_4/dy_2 of the pending step" causality="output" variability="continuous" declaredType="TranslationalSpringConstant"/>
    <Float64 name="dF_dy_43" valueReference="56" description="dF_4/dy_3 of the pending step" causality="output" variability="continuous" declaredType="TranslationalSpringConstant"/>
    <Float64 name="dF_dy_44" valueReference="57" description="dF_4/dy_4 of the pending step" causality="output" variability="continuous" declaredType="TranslationalSpringConstant"/>
    <Float64 name="y_1_ref" valueReference="58" description="Profile under wheelset 1 that F_1 .. F_4 are for (the held one after a step): F(y) = F + dF_dy (y - y_ref)" causality="output" variability="continuous" declaredType="Length"/>
    <Float64 name="y_2_ref" valueReference="59" description="Profile under wheelset 2 that F_1 .. F_4 are for (the held one after a step)" causality="output" variability="continuous" declaredType="Length"/>
    <Float64 name="y_3_ref" valueReference="60" description="Profile under wheelset 3 that F_1 .. F_4 are for (the held one after a step)" causality="output" variability="continuous" declaredType="Length"/>
    <Float64 name="y_4_ref" valueReference="61" description="Profile under wheelset 4 that F_1 .. F_4 are for (the held one after a step)" causality="output" variability="continuous" declaredType="Length"/>
    <Float64 name="dw_dF_11" valueReference="62" description="Track's dw_1/dF_1 (0 when unconnected: y taken as it is)" causality="input" variability="continuous" declaredType="TranslationalCompliance" start="0.0"/>
    <Float64 name="dw_dF_12" valueReference="63" description="Track's dw_1/dF_2" causality="input" variability="continuous" declaredType="TranslationalCompliance" start="0.0"/>
    <Float64 name="dw_dF_13" valueReference="64" description="Track's dw_1/dF_3" causality="input" variability="continuous" declaredType="TranslationalCompliance" start="0.0"/>
    <Float64 name="dw_dF_14" valueReference="65" description="Track's dw_1/dF_4" causality="input" variability="continuous" declaredType="TranslationalCompliance" start="0.0"/>
    <Float64 name="dw_dF_21" valueReference="66" description="Track's dw_2/dF_1" causality="input" variability="continuous" declaredType="TranslationalCompliance" start="0.0"/>
    <Float64 name="dw_dF_22" valueReference="67" description="Track's dw_2/dF_2" causality="input" variability="continuous" declaredType="TranslationalCompliance" start="0.0"/>
    <Float64 name="dw_dF_23" valueReference="68" description="Track's dw_2/dF_3" causality="input" variability="continuous" declaredType="TranslationalCompliance" start="0.0"/>
    <Float64 name="dw_dF_24" valueReference="69" description="Track's dw_2/dF_4" causality="input" variability="continuous" declaredType="TranslationalCompliance" start="0.0"/>
    <Float64 name="dw_dF_31" valueReference="70" description="Track's dw_3/dF_1" causality="input" variability="continuous" declaredType="TranslationalCompliance" start="0.0"/>
    <Float64 name="dw_dF_32" valueReference="71" description="Track's dw_3/dF_2" causality="input" variability="continuous" declaredType="TranslationalCompliance" start="0.0"/>
    <Float64 name="dw_dF_33" valueReference="72" description="Track's dw_3/dF_3" causality="input" variability="continuous" declaredType="TranslationalCompliance" start="0.0"/>
    <Float64 name="dw_dF_34" valueReference="73" description="Track's dw_3/dF_4" causality="input" variability="continuous" declaredType="TranslationalCompliance" start="0.0"/>
    <Float64 name="dw_dF_41" valueReference="74" description="Track's dw_4/dF_1" causality="input" variability="continuous" declaredType="TranslationalCompliance" start="0.0"/>
    <Float64 name="dw_dF_42" valueReference="75" description="Track's dw_4/dF_2" causality="input" variability="continuous" declaredType="TranslationalCompliance" start="0.0"/>
    <Float64 name="dw_dF_43" valueReference="76" description="Track's dw_4/dF_3" causality="input" variability="continuous" declaredType="TranslationalCompliance" start="0.0"/>
    <Float64 name="dw_dF_44" valueReference="77" description="Track's dw_4/dF_4" causality="input" variability="continuous" declaredType="TranslationalCompliance" start="0.0"/>
    <Float64 name="F_1_ref" valueReference="78" description="Track's F_1_ref: its displacements are y + dw_dF (F - F_ref)" causality="input" variability="continuous" declaredType="Force" start="0.0"/>
    <Float64 name="F_2_ref" valueReference="79" description="Track's F_2_ref" causality="input" variability="continuous" declaredType="Force" start="0.0"/>
    <Float64 name="F_3_ref" valueReference="80" description="Track's F_3_ref" causality="input" variability="continuous" declaredType="Force" start="0.0"/>
    <Float64 name="F_4_ref" valueReference="81" description="Track's F_4_ref" causality="input" variability="continuous" declaredType="Force" start="0.0"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="22" dependencies="18 19 20 21 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="23" dependencies="18 19 20 21 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="24" dependencies="18 19 20 21 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="25" dependencies="18 19 20 21 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="26" dependencies="18 19 20 21 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="27" dependencies="18 19 20 21 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="28" dependencies="18 19 20 21 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="29" dependencies="18 19 20 21 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="30" dependencies="18 19 20 21 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="31" dependencies="18 19 20 21 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="32" dependencies="13" dependenciesKind="dependent"/>
    <Output valueReference="33" dependencies="13" dependenciesKind="dependent"/>
    <Output valueReference="34" dependencies="13" dependenciesKind="dependent"/>
    <Output valueReference="35" dependencies="13" dependenciesKind="dependent"/>
    <Output valueReference="36" dependencies="18 19 20 21 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="37" dependencies="18 19 20 21 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="38" dependencies="18 19 20 21 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="39" dependencies="18 19 20 21 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="40" dependencies="13" dependenciesKind="dependent"/>
    <Output valueReference="41" dependencies="" dependenciesKind=""/>
    <Output valueReference="42" dependencies="" dependenciesKind=""/>
    <Output valueReference="43" dependencies="" dependenciesKind=""/>
    <Output valueReference="44" dependencies="" dependenciesKind=""/>
    <Output valueReference="45" dependencies="" dependenciesKind=""/>
    <Output valueReference="46" dependencies="" dependenciesKind=""/>
    <Output valueReference="47" dependencies="" dependenciesKind=""/>
    <Output valueReference="48" dependencies="" dependenciesKind=""/>
    <Output valueReference="49" dependencies="" dependenciesKind=""/>
    <Output valueReference="50" dependencies="" dependenciesKind=""/>
    <Output valueReference="51" dependencies="" dependenciesKind=""/>
    <Output valueReference="52" dependencies="" dependenciesKind=""/>
    <Output valueReference="53" dependencies="" dependenciesKind=""/>
    <Output valueReference="54" dependencies="" dependenciesKind=""/>
    <Output valueReference="55" dependencies="" dependenciesKind=""/>
    <Output valueReference="56" dependencies="" dependenciesKind=""/>
    <Output valueReference="57" dependencies="" dependenciesKind=""/>
    <Output valueReference="58" dependencies="18 19 20 21 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="59" dependencies="18 19 20 21 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="60" dependencies="18 19 20 21 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="61" dependencies="18 19 20 21 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 19 20 21 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="23" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 19 20 21 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="24" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 19 20 21 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="25" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 19 20 21 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="26" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 19 20 21 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="27" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 19 20 21 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="28" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 19 20 21 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="29" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 19 20 21 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="30" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 19 20 21 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="31" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 19 20 21 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="32" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="33" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="35" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="36" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 19 20 21 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 19 20 21 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 19 20 21 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="39" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 19 20 21 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="43" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="44" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="45" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="46" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="52" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="53" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="54" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="55" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="56" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="57" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="58" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 19 20 21 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="59" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 19 20 21 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="60" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 19 20 21 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="61" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 19 20 21 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
  </ModelStructure>
</fmiModelDescription>
