<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="HalfCar" instantiationToken="{5b0c3c52-8f0e-4d7a-9a51-1d2f6a0c4b01}" description="4-DOF half-car (Table 1) of the drive-by monitoring paper; wheels couple to any track or road model" generationTool="driveby fmu-export 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="HalfCar" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUState="true" canSerializeFMUState="true" canBeInstantiatedOnlyOncePerProcess="false" hasEventMode="false" providesIntermediateUpdate="false" providesDirectionalDerivatives="true"/>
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
    <Float64Type name="Time" quantity="Time" unit="s"/>
    <Float64Type name="Length" quantity="Length" unit="m"/>
    <Float64Type name="Angle" quantity="Angle" unit="rad"/>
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
    <Float64 name="m_s" valueReference="1" description="Body (sprung) mass" causality="parameter" variability="fixed" declaredType="Mass" start="16200.0"/>
    <Float64 name="I_s" valueReference="2" description="Pitch moment of inertia" causality="parameter" variability="fixed" declaredType="MomentOfInertia" start="111193.0"/>
    <Float64 name="m_u1" valueReference="3" description="Axle mass, axle 1 (leading)" causality="parameter" variability="fixed" declaredType="Mass" start="700.0"/>
    <Float64 name="m_u2" valueReference="4" description="Axle mass, axle 2" causality="parameter" variability="fixed" declaredType="Mass" start="1100.0"/>
    <Float64 name="K_s1" valueReference="5" description="Suspension stiffness, axle 1" causality="parameter" variability="fixed" declaredType="TranslationalSpringConstant" start="400000.0"/>
    <Float64 name="K_s2" valueReference="6" description="Suspension stiffness, axle 2" causality="parameter" variability="fixed" declaredType="TranslationalSpringConstant" start="1000000.0"/>
    <Float64 name="C_s1" valueReference="7" description="Suspension damping, axle 1" causality="parameter" variability="fixed" declaredType="TranslationalDampingConstant" start="10000.0"/>
    <Float64 name="C_s2" valueReference="8" description="Suspension damping, axle 2" causality="parameter" variability="fixed" declaredType="TranslationalDampingConstant" start="20000.0"/>
    <Float64 name="K_t1" valueReference="9" description="Tyre stiffness, axle 1" causality="parameter" variability="fixed" declaredType="TranslationalSpringConstant" start="1750000.0"/>
    <Float64 name="K_t2" valueReference="10" description="Tyre stiffness, axle 2" causality="parameter" variability="fixed" declaredType="TranslationalSpringConstant" start="3500000.0"/>
    <Float64 name="D_1" valueReference="11" description="Axle 1 ahead of the centre of gravity" causality="parameter" variability="fixed" declaredType="Length" start="4.13"/>
    <Float64 name="D_2" valueReference="12" description="Axle 2 behind the centre of gravity" causality="parameter" variability="fixed" declaredType="Length" start="4.13"/>
    <Float64 name="speed" valueReference="13" description="Vehicle speed along the line, linear over each step (positions are its exact integral); set once before initialisation, a constant speed" causality="input" variability="continuous" declaredType="Velocity" start="20.0"/>
    <Float64 name="x_start" valueReference="14" description="Position of axle 1 at the start time" causality="parameter" variability="fixed" declaredType="Length" start="0.0"/>
    <Float64 name="gamma" valueReference="15" description="Newmark gamma (beta = (0.5 + gamma)^2 / 4)" causality="parameter" variability="fixed" start="0.5"/>
    <Float64 name="g" valueReference="16" description="Gravity (static wheel loads)" causality="parameter" variability="fixed" declaredType="Acceleration" start="9.81"/>
    <Float64 name="y_1" valueReference="17" description="Surface elevation under axle 1 (up positive)" causality="input" variability="continuous" declaredType="Length" start="0.0"/>
    <Float64 name="y_2" valueReference="18" description="Surface elevation under axle 2 (up positive)" causality="input" variability="continuous" declaredType="Length" start="0.0"/>
    <Float64 name="acc_s" valueReference="19" description="Sprung-mass bounce acceleration" causality="output" variability="continuous" declaredType="Acceleration"/>
    <Float64 name="pitch_rate" valueReference="20" description="Sprung-mass pitch rate" causality="output" variability="continuous" declaredType="AngularVelocity"/>
    <Float64 name="u_s" valueReference="21" description="Sprung-mass bounce displacement" causality="output" variability="continuous" declaredType="Length"/>
    <Float64 name="theta_s" valueReference="22" description="Sprung-mass pitch (front up positive)" causality="output" variability="continuous" declaredType="Angle"/>
    <Float64 name="u_u1" valueReference="23" description="Axle 1 displacement" causality="output" variability="continuous" declaredType="Length"/>
    <Float64 name="u_u2" valueReference="24" description="Axle 2 displacement" causality="output" variability="continuous" declaredType="Length"/>
    <Float64 name="x_1" valueReference="25" description="Position of axle 1 (leading)" causality="output" variability="continuous" declaredType="Length"/>
    <Float64 name="x_2" valueReference="26" description="Position of axle 2" causality="output" variability="continuous" declaredType="Length"/>
    <Float64 name="F_1" valueReference="27" description="Force of wheel 1 on the surface, down positive" causality="output" variability="continuous" declaredType="Force"/>
    <Float64 name="F_2" valueReference="28" description="Force of wheel 2 on the surface, down positive" causality="output" variability="continuous" declaredType="Force"/>
    <Float64 name="axle_speed" valueReference="29" description="Speed of the axles along the line (for the speed input of Road and Track)" causality="output" variability="continuous" declaredType="Velocity"/>
    <Float64 name="t_outputs" valueReference="30" description="Time of acc_s .. u_u2: the current time once inputs are set, the previous communication point while they are held after a step (F_1, F_2 are always the current step's, for the profile y_ref)" causality="output" variability="continuous" declaredType="Time"/>
    <Float64 name="dF_dy_11" valueReference="31" description="dF_1/dy_1 of the pending step" causality="output" variability="continuous" declaredType="TranslationalSpringConstant"/>
    <Float64 name="dF_dy_12" valueReference="32" description="dF_1/dy_2 of the pending step" causality="output" variability="continuous" declaredType="TranslationalSpringConstant"/>
    <Float64 name="dF_dy_21" valueReference="33" description="dF_2/dy_1 of the pending step" causality="output" variability="continuous" declaredType="TranslationalSpringConstant"/>
    <Float64 name="dF_dy_22" valueReference="34" description="dF_2/dy_2 of the pending step" causality="output" variability="continuous" declaredType="TranslationalSpringConstant"/>
    <Float64 name="y_1_ref" valueReference="35" description="Profile under axle 1 that F_1, F_2 are for (the held one after a step): F(y) = F + dF_dy (y - y_ref)" causality="output" variability="continuous" declaredType="Length"/>
    <Float64 name="y_2_ref" valueReference="36" description="Profile under axle 2 that F_1, F_2 are for" causality="output" variability="continuous" declaredType="Length"/>
    <Float64 name="dw_dF_11" valueReference="37" description="Track's dw_1/dF_1 (from its dw_dF_11; 0 when unconnected: y taken as it is)" causality="input" variability="continuous" declaredType="TranslationalCompliance" start="0.0"/>
    <Float64 name="dw_dF_12" valueReference="38" description="Track's dw_1/dF_2" causality="input" variability="continuous" declaredType="TranslationalCompliance" start="0.0"/>
    <Float64 name="dw_dF_21" valueReference="39" description="Track's dw_2/dF_1" causality="input" variability="continuous" declaredType="TranslationalCompliance" start="0.0"/>
    <Float64 name="dw_dF_22" valueReference="40" description="Track's dw_2/dF_2" causality="input" variability="continuous" declaredType="TranslationalCompliance" start="0.0"/>
    <Float64 name="F_1_ref" valueReference="41" description="Track's F_1_ref: its displacements are y + dw_dF (F - F_ref)" causality="input" variability="continuous" declaredType="Force" start="0.0"/>
    <Float64 name="F_2_ref" valueReference="42" description="Track's F_2_ref" causality="input" variability="continuous" declaredType="Force" start="0.0"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="19" dependencies="17 18 37 38 39 40 41 42" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="20" dependencies="17 18 37 38 39 40 41 42" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="21" dependencies="17 18 37 38 39 40 41 42" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="22" dependencies="17 18 37 38 39 40 41 42" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="23" dependencies="17 18 37 38 39 40 41 42" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="24" dependencies="17 18 37 38 39 40 41 42" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="25" dependencies="13" dependenciesKind="dependent"/>
    <Output valueReference="26" dependencies="13" dependenciesKind="dependent"/>
    <Output valueReference="27" dependencies="17 18 37 38 39 40 41 42" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="28" dependencies="17 18 37 38 39 40 41 42" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="29" dependencies="13" dependenciesKind="dependent"/>
    <Output valueReference="30" dependencies="" dependenciesKind=""/>
    <Output valueReference="31" dependencies="" dependenciesKind=""/>
    <Output valueReference="32" dependencies="" dependenciesKind=""/>
    <Output valueReference="33" dependencies="" dependenciesKind=""/>
    <Output valueReference="34" dependencies="" dependenciesKind=""/>
    <Output valueReference="35" dependencies="17 18 37 38 39 40 41 42" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="36" dependencies="17 18 37 38 39 40 41 42" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="19" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 37 38 39 40 41 42" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="20" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 37 38 39 40 41 42" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="21" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 37 38 39 40 41 42" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 37 38 39 40 41 42" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="23" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 37 38 39 40 41 42" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="24" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 37 38 39 40 41 42" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="25" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="26" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="27" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 37 38 39 40 41 42" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="28" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 37 38 39 40 41 42" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="29" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="30" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="31" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="32" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="33" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="35" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 37 38 39 40 41 42" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="36" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 37 38 39 40 41 42" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
  </ModelStructure>
</fmiModelDescription>
