<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="HalfCar" guid="{5b0c3c52-8f0e-4d7a-9a51-1d2f6a0c4b01}" description="4-DOF half-car (Table 1) of the drive-by monitoring paper; wheels couple to any track or road model" generationTool="driveby fmu-export 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="HalfCar" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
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
    <SimpleType name="Angle">
      <Real quantity="Angle" unit="rad"/>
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
    <ScalarVariable name="m_s" valueReference="1" description="Body (sprung) mass" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Mass" unit="kg" start="16200.0"/>
    </ScalarVariable>
    <ScalarVariable name="I_s" valueReference="2" description="Pitch moment of inertia" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="MomentOfInertia" unit="kg.m2" start="111193.0"/>
    </ScalarVariable>
    <ScalarVariable name="m_u1" valueReference="3" description="Axle mass, axle 1 (leading)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Mass" unit="kg" start="700.0"/>
    </ScalarVariable>
    <ScalarVariable name="m_u2" valueReference="4" description="Axle mass, axle 2" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Mass" unit="kg" start="1100.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_s1" valueReference="5" description="Suspension stiffness, axle 1" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="TranslationalSpringConstant" unit="N/m" start="400000.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_s2" valueReference="6" description="Suspension stiffness, axle 2" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="TranslationalSpringConstant" unit="N/m" start="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="C_s1" valueReference="7" description="Suspension damping, axle 1" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="TranslationalDampingConstant" unit="N.s/m" start="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="C_s2" valueReference="8" description="Suspension damping, axle 2" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="TranslationalDampingConstant" unit="N.s/m" start="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_t1" valueReference="9" description="Tyre stiffness, axle 1" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="TranslationalSpringConstant" unit="N/m" start="1750000.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_t2" valueReference="10" description="Tyre stiffness, axle 2" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="TranslationalSpringConstant" unit="N/m" start="3500000.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_1" valueReference="11" description="Axle 1 ahead of the centre of gravity" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" start="4.13"/>
    </ScalarVariable>
    <ScalarVariable name="D_2" valueReference="12" description="Axle 2 behind the centre of gravity" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" start="4.13"/>
    </ScalarVariable>
    <ScalarVariable name="speed" valueReference="13" description="Vehicle speed along the line, linear over each step (positions are its exact integral); set once before initialisation, a constant speed" causality="input" variability="continuous">
      <Real declaredType="Velocity" unit="m/s" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_start" valueReference="14" description="Position of axle 1 at the start time" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gamma" valueReference="15" description="Newmark gamma (beta = (0.5 + gamma)^2 / 4)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="16" description="Gravity (static wheel loads)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Acceleration" unit="m/s2" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="y_1" valueReference="17" description="Surface elevation under axle 1 (up positive)" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="y_2" valueReference="18" description="Surface elevation under axle 2 (up positive)" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="acc_s" valueReference="19" description="Sprung-mass bounce acceleration" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_rate" valueReference="20" description="Sprung-mass pitch rate" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="u_s" valueReference="21" description="Sprung-mass bounce displacement" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="theta_s" valueReference="22" description="Sprung-mass pitch (front up positive)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Angle" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="u_u1" valueReference="23" description="Axle 1 displacement" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="u_u2" valueReference="24" description="Axle 2 displacement" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x_1" valueReference="25" description="Position of axle 1 (leading)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x_2" valueReference="26" description="Position of axle 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="F_1" valueReference="27" description="Force of wheel 1 on the surface, down positive" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_2" valueReference="28" description="Force of wheel 2 on the surface, down positive" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="axle_speed" valueReference="29" description="Speed of the axles along the line (for the speed input of Road and Track)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="t_outputs" valueReference="30" description="Time of acc_s .. u_u2: the current time once inputs are set, the previous communication point while they are held after a step (F_1, F_2 are always the current step's, for the profile y_ref)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Time" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_11" valueReference="31" description="dF_1/dy_1 of the pending step" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalSpringConstant" unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_12" valueReference="32" description="dF_1/dy_2 of the pending step" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalSpringConstant" unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_21" valueReference="33" description="dF_2/dy_1 of the pending step" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalSpringConstant" unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_22" valueReference="34" description="dF_2/dy_2 of the pending step" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalSpringConstant" unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="y_1_ref" valueReference="35" description="Profile under axle 1 that F_1, F_2 are for (the held one after a step): F(y) = F + dF_dy (y - y_ref)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_2_ref" valueReference="36" description="Profile under axle 2 that F_1, F_2 are for" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_11" valueReference="37" description="Track's dw_1/dF_1 (from its dw_dF_11; 0 when unconnected: y taken as it is)" causality="input" variability="continuous">
      <Real declaredType="TranslationalCompliance" unit="m/N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_12" valueReference="38" description="Track's dw_1/dF_2" causality="input" variability="continuous">
      <Real declaredType="TranslationalCompliance" unit="m/N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_21" valueReference="39" description="Track's dw_2/dF_1" causality="input" variability="continuous">
      <Real declaredType="TranslationalCompliance" unit="m/N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_22" valueReference="40" description="Track's dw_2/dF_2" causality="input" variability="continuous">
      <Real declaredType="TranslationalCompliance" unit="m/N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_1_ref" valueReference="41" description="Track's F_1_ref: its displacements are y + dw_dF (F - F_ref)" causality="input" variability="continuous">
      <Real declaredType="Force" unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_2_ref" valueReference="42" description="Track's F_2_ref" causality="input" variability="continuous">
      <Real declaredType="Force" unit="N" start="0.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="20" dependencies="18 19 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="21" dependencies="18 19 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="22" dependencies="18 19 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="23" dependencies="18 19 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="24" dependencies="18 19 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="25" dependencies="18 19 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="26" dependencies="14" dependenciesKind="dependent"/>
      <Unknown index="27" dependencies="14" dependenciesKind="dependent"/>
      <Unknown index="28" dependencies="18 19 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="29" dependencies="18 19 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="30" dependencies="14" dependenciesKind="dependent"/>
      <Unknown index="31" dependencies="" dependenciesKind=""/>
      <Unknown index="32" dependencies="" dependenciesKind=""/>
      <Unknown index="33" dependencies="" dependenciesKind=""/>
      <Unknown index="34" dependencies="" dependenciesKind=""/>
      <Unknown index="35" dependencies="" dependenciesKind=""/>
      <Unknown index="36" dependencies="18 19 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="37" dependencies="18 19 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="20" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="21" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="22" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="23" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="24" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="25" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="26" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="27" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="28" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="29" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="30" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="31" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="32" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="33" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="34" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="35" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="36" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="37" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 19 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
