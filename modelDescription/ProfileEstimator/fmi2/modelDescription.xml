<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ProfileEstimator" guid="{e8f2b6a1-4d7c-4a39-9c1e-5b8d3f0a7d04}" description="Road or loaded track profile from measured bounce acceleration and pitch rate: the paper's direct Newmark-beta inverse, or a Kalman filter with a fixed-lag RTS smoother for noisy sensors" generationTool="driveby fmu-export 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="ProfileEstimator" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <SimpleType name="TranslationalDampingConstant">
      <Real quantity="TranslationalDampingConstant" unit="N.s/m"/>
    </SimpleType>
    <SimpleType name="MomentOfInertia">
      <Real quantity="MomentOfInertia" unit="kg.m2"/>
    </SimpleType>
    <SimpleType name="DisplacementSpectralDensity">
      <Real quantity="DisplacementSpectralDensity" unit="m3"/>
    </SimpleType>
    <SimpleType name="EstimationMethod">
      <Enumeration>
        <Item name="direct" value="1" description="The paper's direct inverse: exact on noise-free data, unstable on noise"/>
        <Item name="kalman" value="2" description="Kalman filter and fixed-lag RTS smoother for noisy sensors"/>
      </Enumeration>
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
    <ScalarVariable name="y_1_start" valueReference="16" description="Initial profile under axle 1 (vehicle at rest on it; the prior mean for kalman)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="y_2_start" valueReference="17" description="Initial profile under axle 2" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="acc_s" valueReference="18" description="Measured sprung-mass bounce acceleration" causality="input" variability="continuous">
      <Real declaredType="Acceleration" unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_rate" valueReference="19" description="Measured sprung-mass pitch rate" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="y_1" valueReference="20" description="Estimated profile under axle 1 (kalman: the filter's, lag-free)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_2" valueReference="21" description="Estimated profile under axle 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="u_s" valueReference="22" description="Sprung-mass bounce displacement" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="theta_s" valueReference="23" description="Sprung-mass pitch" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Angle" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="u_u1" valueReference="24" description="Axle 1 displacement" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="u_u2" valueReference="25" description="Axle 2 displacement" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x_1" valueReference="26" description="Position of axle 1 (leading)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x_2" valueReference="27" description="Position of axle 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="method" valueReference="28" description="Estimation method" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="EstimationMethod" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="noise_acc" valueReference="29" description="kalman: standard deviation of the bounce acceleration noise" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Acceleration" unit="m/s2" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="noise_pitch_rate" valueReference="30" description="kalman: standard deviation of the pitch-rate noise" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="AngularVelocity" unit="rad/s" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="prior_Gd_n0" valueReference="31" description="kalman: ISO 8608 G_d(0.1 /m) of the profile prior (waviness 2, a random walk)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="DisplacementSpectralDensity" unit="m3" start="8e-6"/>
    </ScalarVariable>
    <ScalarVariable name="lag" valueReference="32" description="kalman: lag of the fixed-lag smoother outputs" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Time" unit="s" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="y_start_std" valueReference="33" description="kalman: standard deviation of the unknown initial profile" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="y_1_smooth" valueReference="34" description="Smoothed profile under axle 1 at t_smooth, stitched: the previous point's plus the rise between the two in the newest smoother (its level wanders; direct: y_1)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_2_smooth" valueReference="35" description="Smoothed profile under axle 2 at t_smooth" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="t_smooth" valueReference="36" description="Time of the smoothed outputs: time - lag, or the start time before that (direct: time)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Time" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="t_estimate" valueReference="37" description="Time of y_1, y_2, the state and position outputs: the current time once the sample is set, the previous communication point while it is held after a step" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Time" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="method_code" valueReference="38" description="The method as an integer, for importers without Enumerations: 1 direct, 2 kalman (0: as `method` says)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="sample_delay" valueReference="39" description="How long after it was taken a sample is set (one step when fed from HalfCar in a master that reads outputs before it sets inputs, like Ecos; a logger's latency): the estimate is of that earlier time, and t_estimate says so" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Time" unit="s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_acc_std" valueReference="40" description="kalman: prior standard deviation of the accelerometer's bias, a state of the filter (0 with bias_acc_walk 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Acceleration" unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_pitch_rate_std" valueReference="41" description="kalman: prior standard deviation of the gyroscope's bias" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="AngularVelocity" unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_acc_walk" valueReference="42" description="kalman: random-walk density of the accelerometer's bias, m/s2 per sqrt(s)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias_pitch_rate_walk" valueReference="43" description="kalman: random-walk density of the gyroscope's bias, rad/s per sqrt(s)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="21" dependencies="14 19 20" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="22" dependencies="14 19 20" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="23" dependencies="14 19 20" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="24" dependencies="14 19 20" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="25" dependencies="14 19 20" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="26" dependencies="14 19 20" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="27" dependencies="14" dependenciesKind="dependent"/>
      <Unknown index="28" dependencies="14" dependenciesKind="dependent"/>
      <Unknown index="35" dependencies="14 19 20" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="36" dependencies="14 19 20" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="37" dependencies="" dependenciesKind=""/>
      <Unknown index="38" dependencies="" dependenciesKind=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="21" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 29 30 31 32 33 34 39 40 41 42 43 44" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="22" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 29 30 31 32 33 34 39 40 41 42 43 44" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="23" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 29 30 31 32 33 34 39 40 41 42 43 44" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="24" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 29 30 31 32 33 34 39 40 41 42 43 44" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="25" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 29 30 31 32 33 34 39 40 41 42 43 44" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="26" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 29 30 31 32 33 34 39 40 41 42 43 44" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="27" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 29 30 31 32 33 34 39 40 41 42 43 44" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="28" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 29 30 31 32 33 34 39 40 41 42 43 44" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="35" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 29 30 31 32 33 34 39 40 41 42 43 44" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="36" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 29 30 31 32 33 34 39 40 41 42 43 44" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="37" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 29 30 31 32 33 34 39 40 41 42 43 44" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="38" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 29 30 31 32 33 34 39 40 41 42 43 44" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
