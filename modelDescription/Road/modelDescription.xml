<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Road" instantiationToken="{c41a7e2d-6f93-4b1c-8e07-3d5b9a2f6c03}" description="ISO 8608 random road profile (random-phase cosines, tyre-patch moving average) or a measured CSV profile" generationTool="driveby fmu-export 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="Road" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUState="true" canSerializeFMUState="true" canBeInstantiatedOnlyOncePerProcess="false" hasEventMode="false" providesIntermediateUpdate="false" providesDirectionalDerivatives="false"/>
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
    <Float64Type name="Time" quantity="Time" unit="s"/>
    <Float64Type name="Length" quantity="Length" unit="m"/>
    <Float64Type name="Velocity" quantity="Velocity" unit="m/s"/>
    <Float64Type name="DisplacementSpectralDensity" quantity="DisplacementSpectralDensity" unit="m3"/>
    <Float64Type name="SpatialFrequency" quantity="SpatialFrequency" unit="1/m"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Calls that return fmi3Error, with the reason"/>
    <Category name="logStatusWarning" description="Calls that return fmi3Warning"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" declaredType="Time"/>
    <Float64 name="Gd_n0" valueReference="1" description="Displacement PSD at n_0 (class A: 8e-6)" causality="parameter" variability="fixed" declaredType="DisplacementSpectralDensity" start="8e-6"/>
    <Float64 name="n_0" valueReference="2" description="Reference spatial frequency" causality="parameter" variability="fixed" declaredType="SpatialFrequency" start="0.1"/>
    <Float64 name="waviness" valueReference="3" description="PSD exponent w" causality="parameter" variability="fixed" start="2.0"/>
    <Float64 name="n_min" valueReference="4" description="Lowest spatial frequency" causality="parameter" variability="fixed" declaredType="SpatialFrequency" start="0.01"/>
    <Float64 name="n_max" valueReference="5" description="Highest spatial frequency" causality="parameter" variability="fixed" declaredType="SpatialFrequency" start="10.0"/>
    <UInt64 name="seed" valueReference="6" description="Seed of the random phases" causality="parameter" variability="fixed" start="1"/>
    <Float64 name="smoothing_length" valueReference="7" description="Tyre-patch moving average length" causality="parameter" variability="fixed" declaredType="Length" start="0.24"/>
    <Float64 name="length" valueReference="8" description="Profile length: it spans [0, length]" causality="parameter" variability="fixed" declaredType="Length" start="110.0"/>
    <String name="profile_file" valueReference="9" description="CSV file (x, y) replacing the generated profile" causality="parameter" variability="fixed">
      <Start value=""/>
    </String>
    <Float64 name="x_1" valueReference="10" description="Position of axle 1" causality="input" variability="continuous" declaredType="Length" start="0.0"/>
    <Float64 name="x_2" valueReference="11" description="Position of axle 2" causality="input" variability="continuous" declaredType="Length" start="0.0"/>
    <Float64 name="y_1" valueReference="12" description="Profile under axle 1, up positive" causality="output" variability="continuous" declaredType="Length"/>
    <Float64 name="y_2" valueReference="13" description="Profile under axle 2, up positive" causality="output" variability="continuous" declaredType="Length"/>
    <Float64 name="speed" valueReference="14" description="Speed of the axles along the road: while the inputs are held after a step, the positions are predicted to have moved on at it (0: held where they were)" causality="input" variability="continuous" declaredType="Velocity" start="0.0"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="12" dependencies="10 14" dependenciesKind="dependent dependent"/>
    <Output valueReference="13" dependencies="11 14" dependenciesKind="dependent dependent"/>
    <InitialUnknown valueReference="12" dependencies="1 2 3 4 5 6 7 8 9 10 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="13" dependencies="1 2 3 4 5 6 7 8 9 11 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
  </ModelStructure>
</fmiModelDescription>
