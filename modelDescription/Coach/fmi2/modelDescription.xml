<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Coach" guid="{c0ac4e5b-3d1f-4b8e-9a7c-6f2e1d0b9a41}" description="The Manchester Benchmark bogie coach (Iwnicki 1998) in the pitch plane: car body, two bogies, four wheelsets; they couple to any track or road model" generationTool="driveby fmu-export 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Coach" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <SimpleType name="Time">
      <Real quantity="Time" unit="s"/>
    </SimpleType>
    <SimpleType name="Length">
      <Real quantity="Length" unit="m"/>
    </SimpleType>
    <SimpleType name="Mass">
      <Real quantity="Mass" unit="kg"/>
    </SimpleType>
    <SimpleType name="Force">
      <Real quantity="Force" unit="N"/>
    </SimpleType>
    <SimpleType name="Velocity">
      <Real quantity="Velocity" unit="m/s"/>
    </SimpleType>
    <SimpleType name="Acceleration">
      <Real quantity="Acceleration" unit="m/s2"/>
    </SimpleType>
    <SimpleType name="AngularVelocity">
      <Real quantity="AngularVelocity" unit="rad/s"/>
    </SimpleType>
    <SimpleType name="TranslationalSpringConstant">
      <Real quantity="TranslationalSpringConstant" unit="N/m"/>
    </SimpleType>
    <SimpleType name="TranslationalCompliance">
      <Real quantity="TranslationalCompliance" unit="m/N"/>
    </SimpleType>
    <SimpleType name="TranslationalDampingConstant">
      <Real quantity="TranslationalDampingConstant" unit="N.s/m"/>
    </SimpleType>
    <SimpleType name="MomentOfInertia">
      <Real quantity="MomentOfInertia" unit="kg.m2"/>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Calls that return fmi3Error, with the reason"/>
    <Category name="logStatusWarning" description="Calls that return fmi3Warning"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous">
      <Real declaredType="Time" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="m_body" valueReference="1" description="Car body mass" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Mass" unit="kg" start="32000.0"/>
    </ScalarVariable>
    <ScalarVariable name="I_body" valueReference="2" description="Car body pitch moment of inertia" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="MomentOfInertia" unit="kg.m2" start="1970000.0"/>
    </ScalarVariable>
    <ScalarVariable name="m_bogie" valueReference="3" description="Bogie frame mass (each)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Mass" unit="kg" start="2615.0"/>
    </ScalarVariable>
    <ScalarVariable name="I_bogie" valueReference="4" description="Bogie frame pitch moment of inertia (each)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="MomentOfInertia" unit="kg.m2" start="1476.0"/>
    </ScalarVariable>
    <ScalarVariable name="m_wheelset" valueReference="5" description="Wheelset mass (each)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Mass" unit="kg" start="1813.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_primary" valueReference="6" description="Primary suspension stiffness a wheelset" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="TranslationalSpringConstant" unit="N/m" start="2400000.0"/>
    </ScalarVariable>
    <ScalarVariable name="C_primary" valueReference="7" description="Primary suspension damping a wheelset" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="TranslationalDampingConstant" unit="N.s/m" start="8000.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_secondary" valueReference="8" description="Secondary suspension stiffness a bogie" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="TranslationalSpringConstant" unit="N/m" start="860000.0"/>
    </ScalarVariable>
    <ScalarVariable name="C_secondary" valueReference="9" description="Secondary suspension damping a bogie" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="TranslationalDampingConstant" unit="N.s/m" start="40000.0"/>
    </ScalarVariable>
    <ScalarVariable name="bogie_wheelbase" valueReference="10" description="Distance between a bogie's wheelsets" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" start="2.56"/>
    </ScalarVariable>
    <ScalarVariable name="bogie_spacing" valueReference="11" description="Distance between the bogie centres" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" start="19.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_contact" valueReference="12" description="Wheel-rail contact stiffness a wheelset (both rails; a linearised Hertz contact)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="TranslationalSpringConstant" unit="N/m" start="2217568685.6373277"/>
    </ScalarVariable>
    <ScalarVariable name="speed" valueReference="13" description="Vehicle speed along the line, linear over each step (positions are its exact integral); set once before initialisation, a constant speed" causality="input" variability="continuous">
      <Real declaredType="Velocity" unit="m/s" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_start" valueReference="14" description="Position of wheelset 1 (leading) at the start time" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gamma" valueReference="15" description="Newmark gamma (beta = (0.5 + gamma)^2 / 4)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="16" description="Gravity (static wheel loads)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Acceleration" unit="m/s2" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="rails" valueReference="17" description="How many rails share each wheelset's force: F_1 .. F_4 and their map are a rail's (2: a Track of one rail; 1: the wheelset's whole force, for a road or a rail model that carries both)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="y_1" valueReference="18" description="Surface elevation under wheelset 1 (up positive)" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="y_2" valueReference="19" description="Surface elevation under wheelset 2 (up positive)" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="y_3" valueReference="20" description="Surface elevation under wheelset 3 (up positive)" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="y_4" valueReference="21" description="Surface elevation under wheelset 4 (up positive)" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="acc_s" valueReference="22" description="Car body bounce acceleration at its centre" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_rate" valueReference="23" description="Car body pitch rate" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="acc_bogie_1" valueReference="24" description="Leading bogie frame's bounce acceleration at its centre" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_rate_bogie_1" valueReference="25" description="Leading bogie frame's pitch rate" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="acc_bogie_2" valueReference="26" description="Trailing bogie frame's bounce acceleration at its centre" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_rate_bogie_2" valueReference="27" description="Trailing bogie frame's pitch rate" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="acc_axle_1" valueReference="28" description="Axle box acceleration of wheelset 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="acc_axle_2" valueReference="29" description="Axle box acceleration of wheelset 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="acc_axle_3" valueReference="30" description="Axle box acceleration of wheelset 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="acc_axle_4" valueReference="31" description="Axle box acceleration of wheelset 4" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="x_1" valueReference="32" description="Position of wheelset 1 (leading)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x_2" valueReference="33" description="Position of wheelset 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x_3" valueReference="34" description="Position of wheelset 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x_4" valueReference="35" description="Position of wheelset 4" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="F_1" valueReference="36" description="Force of wheelset 1 on each of its rails (the whole wheelset's with rails = 1), down positive" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_2" valueReference="37" description="Force of wheelset 2 on each of its rails (the whole wheelset's with rails = 1), down positive" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_3" valueReference="38" description="Force of wheelset 3 on each of its rails (the whole wheelset's with rails = 1), down positive" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_4" valueReference="39" description="Force of wheelset 4 on each of its rails (the whole wheelset's with rails = 1), down positive" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="axle_speed" valueReference="40" description="Speed of the wheelsets along the line (for the speed input of Road and Track)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="t_outputs" valueReference="41" description="Time of the sensors' outputs: the current time once inputs are set, the previous communication point while they are held after a step (F_1 .. F_4 are always the current step's, for the profile y_ref)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Time" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_11" valueReference="42" description="dF_1/dy_1 of the pending step" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalSpringConstant" unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_12" valueReference="43" description="dF_1/dy_2 of the pending step" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalSpringConstant" unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_13" valueReference="44" description="dF_1/dy_3 of the pending step" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalSpringConstant" unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_14" valueReference="45" description="dF_1/dy_4 of the pending step" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalSpringConstant" unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_21" valueReference="46" description="dF_2/dy_1 of the pending step" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalSpringConstant" unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_22" valueReference="47" description="dF_2/dy_2 of the pending step" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalSpringConstant" unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_23" valueReference="48" description="dF_2/dy_3 of the pending step" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalSpringConstant" unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_24" valueReference="49" description="dF_2/dy_4 of the pending step" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalSpringConstant" unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_31" valueReference="50" description="dF_3/dy_1 of the pending step" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalSpringConstant" unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_32" valueReference="51" description="dF_3/dy_2 of the pending step" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalSpringConstant" unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_33" valueReference="52" description="dF_3/dy_3 of the pending step" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalSpringConstant" unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_34" valueReference="53" description="dF_3/dy_4 of the pending step" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalSpringConstant" unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_41" valueReference="54" description="dF_4/dy_1 of the pending step" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalSpringConstant" unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_42" valueReference="55" description="dF_4/dy_2 of the pending step" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalSpringConstant" unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_43" valueReference="56" description="dF_4/dy_3 of the pending step" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalSpringConstant" unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_44" valueReference="57" description="dF_4/dy_4 of the pending step" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalSpringConstant" unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="y_1_ref" valueReference="58" description="Profile under wheelset 1 that F_1 .. F_4 are for (the held one after a step): F(y) = F + dF_dy (y - y_ref)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_2_ref" valueReference="59" description="Profile under wheelset 2 that F_1 .. F_4 are for (the held one after a step)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_3_ref" valueReference="60" description="Profile under wheelset 3 that F_1 .. F_4 are for (the held one after a step)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_4_ref" valueReference="61" description="Profile under wheelset 4 that F_1 .. F_4 are for (the held one after a step)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_11" valueReference="62" description="Track's dw_1/dF_1 (0 when unconnected: y taken as it is)" causality="input" variability="continuous">
      <Real declaredType="TranslationalCompliance" unit="m/N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_12" valueReference="63" description="Track's dw_1/dF_2" causality="input" variability="continuous">
      <Real declaredType="TranslationalCompliance" unit="m/N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_13" valueReference="64" description="Track's dw_1/dF_3" causality="input" variability="continuous">
      <Real declaredType="TranslationalCompliance" unit="m/N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_14" valueReference="65" description="Track's dw_1/dF_4" causality="input" variability="continuous">
      <Real declaredType="TranslationalCompliance" unit="m/N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_21" valueReference="66" description="Track's dw_2/dF_1" causality="input" variability="continuous">
      <Real declaredType="TranslationalCompliance" unit="m/N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_22" valueReference="67" description="Track's dw_2/dF_2" causality="input" variability="continuous">
      <Real declaredType="TranslationalCompliance" unit="m/N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_23" valueReference="68" description="Track's dw_2/dF_3" causality="input" variability="continuous">
      <Real declaredType="TranslationalCompliance" unit="m/N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_24" valueReference="69" description="Track's dw_2/dF_4" causality="input" variability="continuous">
      <Real declaredType="TranslationalCompliance" unit="m/N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_31" valueReference="70" description="Track's dw_3/dF_1" causality="input" variability="continuous">
      <Real declaredType="TranslationalCompliance" unit="m/N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_32" valueReference="71" description="Track's dw_3/dF_2" causality="input" variability="continuous">
      <Real declaredType="TranslationalCompliance" unit="m/N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_33" valueReference="72" description="Track's dw_3/dF_3" causality="input" variability="continuous">
      <Real declaredType="TranslationalCompliance" unit="m/N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_34" valueReference="73" description="Track's dw_3/dF_4" causality="input" variability="continuous">
      <Real declaredType="TranslationalCompliance" unit="m/N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_41" valueReference="74" description="Track's dw_4/dF_1" causality="input" variability="continuous">
      <Real declaredType="TranslationalCompliance" unit="m/N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_42" valueReference="75" description="Track's dw_4/dF_2" causality="input" variability="continuous">
      <Real declaredType="TranslationalCompliance" unit="m/N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_43" valueReference="76" description="Track's dw_4/dF_3" causality="input" variability="continuous">
      <Real declaredType="TranslationalCompliance" unit="m/N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_44" valueReference="77" description="Track's dw_4/dF_4" causality="input" variability="continuous">
      <Real declaredType="TranslationalCompliance" unit="m/N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_1_ref" valueReference="78" description="Track's F_1_ref: its displacements are y + dw_dF (F - F_ref)" causality="input" variability="continuous">
      <Real declaredType="Force" unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_2_ref" valueReference="79" description="Track's F_2_ref" causality="input" variability="continuous">
      <Real declaredType="Force" unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_3_ref" valueReference="80" description="Track's F_3_ref" causality="input" variability="continuous">
      <Real declaredType="Force" unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_4_ref" valueReference="81" description="Track's F_4_ref" causality="input" variability="continuous">
      <Real declaredType="Force" unit="N" start="0.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="23" dependencies="19 20 21 22 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="24" dependencies="19 20 21 22 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="25" dependencies="19 20 21 22 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="26" dependencies="19 20 21 22 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="27" dependencies="19 20 21 22 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="28" dependencies="19 20 21 22 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="29" dependencies="19 20 21 22 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="30" dependencies="19 20 21 22 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="31" dependencies="19 20 21 22 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="32" dependencies="19 20 21 22 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="33" dependencies="14" dependenciesKind="dependent"/>
      <Unknown index="34" dependencies="14" dependenciesKind="dependent"/>
      <Unknown index="35" dependencies="14" dependenciesKind="dependent"/>
      <Unknown index="36" dependencies="14" dependenciesKind="dependent"/>
      <Unknown index="37" dependencies="19 20 21 22 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="38" dependencies="19 20 21 22 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="39" dependencies="19 20 21 22 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="40" dependencies="19 20 21 22 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="41" dependencies="14" dependenciesKind="dependent"/>
      <Unknown index="42" dependencies="" dependenciesKind=""/>
      <Unknown index="43" dependencies="" dependenciesKind=""/>
      <Unknown index="44" dependencies="" dependenciesKind=""/>
      <Unknown index="45" dependencies="" dependenciesKind=""/>
      <Unknown index="46" dependencies="" dependenciesKind=""/>
      <Unknown index="47" dependencies="" dependenciesKind=""/>
      <Unknown index="48" dependencies="" dependenciesKind=""/>
      <Unknown index="49" dependencies="" dependenciesKind=""/>
      <Unknown index="50" dependencies="" dependenciesKind=""/>
      <Unknown index="51" dependencies="" dependenciesKind=""/>
      <Unknown index="52" dependencies="" dependenciesKind=""/>
      <Unknown index="53" dependencies="" dependenciesKind=""/>
      <Unknown index="54" dependencies="" dependenciesKind=""/>
      <Unknown index="55" dependencies="" dependenciesKind=""/>
      <Unknown index="56" dependencies="" dependenciesKind=""/>
      <Unknown index="57" dependencies="" dependenciesKind=""/>
      <Unknown index="58" dependencies="" dependenciesKind=""/>
      <Unknown index="59" dependencies="19 20 21 22 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="19 20 21 22 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="61" dependencies="19 20 21 22 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="62" dependencies="19 20 21 22 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="23" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 20 21 22 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="24" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 20 21 22 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="25" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 20 21 22 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="26" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 20 21 22 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="27" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 20 21 22 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="28" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 20 21 22 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="29" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 20 21 22 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="30" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 20 21 22 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="31" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 20 21 22 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="32" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 20 21 22 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="33" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="34" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="35" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="36" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="37" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 20 21 22 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="38" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 20 21 22 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="39" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 20 21 22 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="40" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 20 21 22 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="41" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="42" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="43" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="44" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="45" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="55" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="56" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="57" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="58" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="59" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 20 21 22 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 20 21 22 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="61" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 20 21 22 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="62" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 20 21 22 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
