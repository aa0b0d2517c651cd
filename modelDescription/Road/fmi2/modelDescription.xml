<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Road" guid="{c41a7e2d-6f93-4b1c-8e07-3d5b9a2f6c03}" description="ISO 8608 random road profile (random-phase cosines, tyre-patch moving average) or a measured CSV profile" generationTool="driveby fmu-export 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Road" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
    </Unit>
    <Unit name="1/m">
      <BaseUnit m="-1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Time">
      <Real quantity="Time" unit="s"/>
    </SimpleType>
    <SimpleType name="Length">
      <Real quantity="Length" unit="m"/>
    </SimpleType>
    <SimpleType name="Velocity">
      <Real quantity="Velocity" unit="m/s"/>
    </SimpleType>
    <SimpleType name="DisplacementSpectralDensity">
      <Real quantity="DisplacementSpectralDensity" unit="m3"/>
    </SimpleType>
    <SimpleType name="SpatialFrequency">
      <Real quantity="SpatialFrequency" unit="1/m"/>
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
    <ScalarVariable name="Gd_n0" valueReference="1" description="Displacement PSD at n_0 (class A: 8e-6)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="DisplacementSpectralDensity" unit="m3" start="8e-6"/>
    </ScalarVariable>
    <ScalarVariable name="n_0" valueReference="2" description="Reference spatial frequency" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="SpatialFrequency" unit="1/m" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="waviness" valueReference="3" description="PSD exponent w" causality="parameter" variability="fixed" initial="exact">
      <Real start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="n_min" valueReference="4" description="Lowest spatial frequency" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="SpatialFrequency" unit="1/m" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="n_max" valueReference="5" description="Highest spatial frequency" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="SpatialFrequency" unit="1/m" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="seed" valueReference="6" description="Seed of the random phases" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="smoothing_length" valueReference="7" description="Tyre-patch moving average length" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" start="0.24"/>
    </ScalarVariable>
    <ScalarVariable name="length" valueReference="8" description="Profile length: it spans [0, length]" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" start="110.0"/>
    </ScalarVariable>
    <ScalarVariable name="profile_file" valueReference="9" description="CSV file (x, y) replacing the generated profile" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="x_1" valueReference="10" description="Position of axle 1" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_2" valueReference="11" description="Position of axle 2" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="y_1" valueReference="12" description="Profile under axle 1, up positive" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_2" valueReference="13" description="Profile under axle 2, up positive" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="speed" valueReference="14" description="Speed of the axles along the road: while the inputs are held after a step, the positions are predicted to have moved on at it (0: held where they were)" causality="input" variability="continuous">
      <Real declaredType="Velocity" unit="m/s" start="0.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="13" dependencies="11 15" dependenciesKind="dependent dependent"/>
      <Unknown index="14" dependencies="12 15" dependenciesKind="dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="13" dependencies="2 3 4 5 6 7 8 9 10 11 15" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="14" dependencies="2 3 4 5 6 7 8 9 10 12 15" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
