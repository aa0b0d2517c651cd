<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="ProfileEstimator" instantiationToken="{e8f2b6a1-4d7c-4a39-9c1e-5b8d3f0a7d04}" description="Road or loaded track profile from measured bounce acceleration and pitch rate: the paper's direct Newmark-beta inverse, or a Kalman filter with a fixed-lag RTS smoother for noisy sensors" generationTool="driveby fmu-export 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="ProfileEstimator" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUState="true" canSerializeFMUState="true" canBeInstantiatedOnlyOncePerProcess="false" hasEventMode="false" providesIntermediateUpdate="false" providesDirectionalDerivatives="false"/>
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
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Time" quantity="Time" unit="s"/>
    <Float64Type name="Length" quantity="Length" unit="m"/>
    <Float64Type name="Angle" quantity="Angle" unit="rad"/>
    <Float64Type name="Mass" quantity="Mass" unit="kg"/>
    <Float64Type name="Velocity" quantity="Velocity" unit="m/s"/>
    <Float64Type name="Acceleration" quantity="Acceleration" unit="m/s2"/>
    <Float64Type name="AngularVelocity" quantity="AngularVelocity" unit="rad/s"/>
    <Float64Type name="TranslationalSpringConstant" quantity="TranslationalSpringConstant" unit="N/m"/>
    <Float64Type name="TranslationalDampingConstant" quantity="TranslationalDampingConstant" unit="N.s/m"/>
    <Float64Type name="MomentOfInertia" quantity="MomentOfInertia" unit="kg.m2"/>
    <Float64Type name="DisplacementSpectralDensity" quantity="DisplacementSpectralDensity" unit="m3"/>
    <EnumerationType name="EstimationMethod">
      <Item name="direct" value="1" description="The paper's direct inverse: exact on noise-free data, unstable on noise"/>
      <Item name="kalman" value="2" description="Kalman filter and fixed-lag RTS smoother for noisy sensors"/>
    </EnumerationType>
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
    <Float64 name="y_1_start" valueReference="16" description="Initial profile under axle 1 (vehicle at rest on it; the prior mean for kalman)" causality="parameter" variability="fixed" declaredType="Length" start="0.0"/>
    <Float64 name="y_2_start" valueReference="17" description="Initial profile under axle 2" causality="parameter" variability="fixed" declaredType="Length" start="0.0"/>
    <Float64 name="acc_s" valueReference="18" description="Measured sprung-mass bounce acceleration" causality="input" variability="continuous" declaredType="Acceleration" start="0.0"/>
    <Float64 name="pitch_rate" valueReference="19" description="Measured sprung-mass pitch rate" causality="input" variability="continuous" declaredType="AngularVelocity" start="0.0"/>
    <Float64 name="y_1" valueReference="20" description="Estimated profile under axle 1 (kalman: the filter's, lag-free)" causality="output" variability="continuous" declaredType="Length"/>
    <Float64 name="y_2" valueReference="21" description="Estimated profile under axle 2" causality="output" variability="continuous" declaredType="Length"/>
    <Float64 name="u_s" valueReference="22" description="Sprung-mass bounce displacement" causality="output" variability="continuous" declaredType="Length"/>
    <Float64 name="theta_s" valueReference="23" description="Sprung-mass pitch" causality="output" variability="continuous" declaredType="Angle"/>
    <Float64 name="u_u1" valueReference="24" description="Axle 1 displacement" causality="output" variability="continuous" declaredType="Length"/>
    <Float64 name="u_u2" valueReference="25" description="Axle 2 displacement" causality="output" variability="continuous" declaredType="Length"/>
    <Float64 name="x_1" valueReference="26" description="Position of axle 1 (leading)" causality="output" variability="continuous" declaredType="Length"/>
    <Float64 name="x_2" valueReference="27" description="Position of axle 2" causality="output" variability="continuous" declaredType="Length"/>
    <Enumeration name="method" valueReference="28" description="Estimation method" causality="parameter" variability="fixed" declaredType="EstimationMethod" start="1"/>
    <Float64 name="noise_acc" valueReference="29" description="kalman: standard deviation of the bounce acceleration noise" causality="parameter" variability="fixed" declaredType="Acceleration" start="0.01"/>
    <Float64 name="noise_pitch_rate" valueReference="30" description="kalman: standard deviation of the pitch-rate noise" causality="parameter" variability="fixed" declaredType="AngularVelocity" start="0.0001"/>
    <Float64 name="prior_Gd_n0" valueReference="31" description="kalman: ISO 8608 G_d(0.1 /m) of the profile prior (waviness 2, a random walk)" causality="parameter" variability="fixed" declaredType="DisplacementSpectralDensity" start="8e-6"/>
    <Float64 name="lag" valueReference="32" description="kalman: lag of the fixed-lag smoother outputs" causality="parameter" variability="fixed" declaredType="Time" start="2.0"/>
    <Float64 name="y_start_std" valueReference="33" description="kalman: standard deviation of the unknown initial profile" causality="parameter" variability="fixed" declaredType="Length" start="0.01"/>
    <Float64 name="y_1_smooth" valueReference="34" description="Smoothed profile under axle 1 at t_smooth, stitched: the previous point's plus the rise between the two in the newest smoother (its level wanders; direct: y_1)" causality="output" variability="continuous" declaredType="Length"/>
    <Float64 name="y_2_smooth" valueReference="35" description="Smoothed profile under axle 2 at t_smooth" causality="output" variability="continuous" declaredType="Length"/>
    <Float64 name="t_smooth" valueReference="36" description="Time of the smoothed outputs: time - lag, or the start time before that (direct: time)" causality="output" variability="continuous" declaredType="Time"/>
    <Float64 name="t_estimate" valueReference="37" description="Time of y_1, y_2, the state and position outputs: the current time once the sample is set, the previous communication point while it is held after a step" causality="output" variability="continuous" declaredType="Time"/>
    <Int32 name="method_code" valueReference="38" description="The method as an integer, for importers without Enumerations: 1 direct, 2 kalman (0: as `method` says)" causality="parameter" variability="fixed" start="0"/>
    <Float64 name="sample_delay" valueReference="39" description="How long after it was taken a sample is set (one step when fed from HalfCar in a master that reads outputs before it sets inputs, like Ecos; a logger's latency): the estimate is of that earlier time, and t_estimate says so" causality="parameter" variability="fixed" declaredType="Time" start="0.0"/>
    <Float64 name="bias_acc_std" valueReference="40" description="kalman: prior standard deviation of the accelerometer's bias, a state of the filter (0 with bias_acc_walk 0: none)" causality="parameter" variability="fixed" declaredType="Acceleration" start="0.0"/>
    <Float64 name="bias_pitch_rate_std" valueReference="41" description="kalman: prior standard deviation of the gyroscope's bias" causality="parameter" variability="fixed" declaredType="AngularVelocity" start="0.0"/>
    <Float64 name="bias_acc_walk" valueReference="42" description="kalman: random-walk density of the accelerometer's bias, m/s2 per sqrt(s)" causality="parameter" variability="fixed" start="0.0"/>
    <Float64 name="bias_pitch_rate_walk" valueReference="43" description="kalman: random-walk density of the gyroscope's bias, rad/s per sqrt(s)" causality="parameter" variability="fixed" start="0.0"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="20" dependencies="18 19 13" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="21" dependencies="18 19 13" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="22" dependencies="18 19 13" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="23" dependencies="18 19 13" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="24" dependencies="18 19 13" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="25" dependencies="18 19 13" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="26" dependencies="13" dependenciesKind="dependent"/>
    <Output valueReference="27" dependencies="13" dependenciesKind="dependent"/>
    <Output valueReference="34" dependencies="18 19 13" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="35" dependencies="18 19 13" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="36" dependencies="" dependenciesKind=""/>
    <Output valueReference="37" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="20" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="21" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="23" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="24" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="25" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="26" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 28 29 30 31 32 33 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="27" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 28 29 30 31 32 33 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="35" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="36" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17 28 29 30 31 32 33 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 15 16 17 28 29 30 31 32 33 38 39 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
  </ModelStructure>
</fmiModelDescription>
