<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Track" guid="{9d3e1f47-2c6b-4e8a-b0d5-7a4c2e9f1b02}" description="Beam-on-elastic-foundation railway track: UIC60 rail (Euler-Bernoulli, consistent mass), a spring and damper at every sleeper, damage zone" generationTool="driveby fmu-export 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Track" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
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
    <Unit name="kg/m">
      <BaseUnit kg="1" m="-1"/>
    </Unit>
    <Unit name="N.m2">
      <BaseUnit kg="1" m="3" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Time">
      <Real quantity="Time" unit="s"/>
    </SimpleType>
    <SimpleType name="Length">
      <Real quantity="Length" unit="m"/>
    </SimpleType>
    <SimpleType name="Force">
      <Real quantity="Force" unit="N"/>
    </SimpleType>
    <SimpleType name="Velocity">
      <Real quantity="Velocity" unit="m/s"/>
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
    <SimpleType name="MassPerLength">
      <Real quantity="MassPerLength" unit="kg/m"/>
    </SimpleType>
    <SimpleType name="BendingStiffness">
      <Real quantity="BendingStiffness" unit="N.m2"/>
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
    <ScalarVariable name="length" valueReference="1" description="Rail span [0, length] where loads may stand" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" start="140.0"/>
    </ScalarVariable>
    <ScalarVariable name="sleeper_spacing" valueReference="2" description="Sleeper spacing" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" start="0.6"/>
    </ScalarVariable>
    <ScalarVariable name="EI" valueReference="3" description="Rail bending stiffness (UIC60)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="BendingStiffness" unit="N.m2" start="6415500.0"/>
    </ScalarVariable>
    <ScalarVariable name="rail_mass" valueReference="4" description="Rail mass per length (UIC60)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="MassPerLength" unit="kg/m" start="60.21"/>
    </ScalarVariable>
    <ScalarVariable name="k_support" valueReference="5" description="Support stiffness per sleeper" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="TranslationalSpringConstant" unit="N/m" start="70000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="c_support" valueReference="6" description="Support damping per sleeper" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="TranslationalDampingConstant" unit="N.s/m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="damage_start" valueReference="7" description="Start of the damage zone" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" start="60.0"/>
    </ScalarVariable>
    <ScalarVariable name="damage_end" valueReference="8" description="End of the damage zone" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" start="65.0"/>
    </ScalarVariable>
    <ScalarVariable name="damage_loss" valueReference="9" description="Fraction of support stiffness lost in the zone, [0, 1)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gamma" valueReference="10" description="Newmark gamma (beta = (0.5 + gamma)^2 / 4)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="elements_per_spacing" valueReference="11" description="Beam elements per sleeper spacing" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="window_half_length" valueReference="12" description="Model only this far either side of the loads (0: the whole rail; 30 is exact to 1e-9 m with support damping; needs gamma &gt; 0.5)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_1" valueReference="13" description="Position of load 1 (axle 1) on the line" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_2" valueReference="14" description="Position of load 2 (axle 2) on the line" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_1" valueReference="15" description="Load 1, down positive" causality="input" variability="continuous">
      <Real declaredType="Force" unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_2" valueReference="16" description="Load 2, down positive" causality="input" variability="continuous">
      <Real declaredType="Force" unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="w_1" valueReference="17" description="Rail top at x_1, up positive: its displacement plus its geometry r_1 (the loaded profile the wheel rides)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w_2" valueReference="18" description="Rail top at x_2: displacement plus r_2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_11" valueReference="19" description="dw_1/dF_1 of the pending step" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalCompliance" unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_12" valueReference="20" description="dw_1/dF_2 of the pending step" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalCompliance" unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_21" valueReference="21" description="dw_2/dF_1 of the pending step" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalCompliance" unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_22" valueReference="22" description="dw_2/dF_2 of the pending step" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalCompliance" unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="F_1_ref" valueReference="23" description="Load 1 that w_1, w_2 are for (the held one after a step): w(F) = w + dw_dF (F - F_ref)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_2_ref" valueReference="24" description="Load 2 that w_1, w_2 are for" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="speed" valueReference="25" description="Speed of the loads along the line: while the inputs are held after a step, the positions are predicted to have moved on at it (0: held where they were)" causality="input" variability="continuous">
      <Real declaredType="Velocity" unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_11" valueReference="26" description="Vehicle's dF_1/dy_1 (from its dF_dy_11; 0 when unconnected: F taken as it is)" causality="input" variability="continuous">
      <Real declaredType="TranslationalSpringConstant" unit="N/m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_12" valueReference="27" description="Vehicle's dF_1/dy_2" causality="input" variability="continuous">
      <Real declaredType="TranslationalSpringConstant" unit="N/m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_21" valueReference="28" description="Vehicle's dF_2/dy_1" causality="input" variability="continuous">
      <Real declaredType="TranslationalSpringConstant" unit="N/m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_22" valueReference="29" description="Vehicle's dF_2/dy_2" causality="input" variability="continuous">
      <Real declaredType="TranslationalSpringConstant" unit="N/m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="y_1_ref" valueReference="30" description="Vehicle's y_1_ref: its forces are F + dF_dy (y - y_ref)" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="y_2_ref" valueReference="31" description="Vehicle's y_2_ref" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="geometry_class" valueReference="32" description="The rail's unloaded vertical geometry: 0 flat, 1-6 an FRA class's spectrum (6 the best), wavelengths 1-70 m" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="geometry_seed" valueReference="33" description="Seed of the geometry's phases" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="r_1" valueReference="34" description="The rail's geometry at x_1 (0 when flat)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r_2" valueReference="35" description="The rail's geometry at x_2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="geometry_file" valueReference="36" description="CSV file (x, y) of a measured rail geometry, up positive; replaces geometry_class" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="loads" valueReference="37" description="How many loads: 2 (a half-car: x_1, x_2) or 4 (a coach's wheelsets: x_1 .. x_4, the one-exchange map 4x4)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="x_3" valueReference="38" description="Position of load 3 (loads = 4)" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_4" valueReference="39" description="Position of load 4 (loads = 4)" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_3" valueReference="40" description="Load 3, down positive (loads = 4)" causality="input" variability="continuous">
      <Real declaredType="Force" unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_4" valueReference="41" description="Load 4, down positive (loads = 4)" causality="input" variability="continuous">
      <Real declaredType="Force" unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="w_3" valueReference="42" description="Surface under load 3, as w_1 (loads = 4; 0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w_4" valueReference="43" description="Surface under load 4, as w_1 (loads = 4; 0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_13" valueReference="44" description="dw_1/dF_3 of the pending step (loads = 4)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalCompliance" unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_14" valueReference="45" description="dw_1/dF_4 of the pending step (loads = 4)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalCompliance" unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_23" valueReference="46" description="dw_2/dF_3 of the pending step (loads = 4)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalCompliance" unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_24" valueReference="47" description="dw_2/dF_4 of the pending step (loads = 4)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalCompliance" unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_31" valueReference="48" description="dw_3/dF_1 of the pending step (loads = 4)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalCompliance" unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_32" valueReference="49" description="dw_3/dF_2 of the pending step (loads = 4)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalCompliance" unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_33" valueReference="50" description="dw_3/dF_3 of the pending step (loads = 4)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalCompliance" unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_34" valueReference="51" description="dw_3/dF_4 of the pending step (loads = 4)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalCompliance" unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_41" valueReference="52" description="dw_4/dF_1 of the pending step (loads = 4)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalCompliance" unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_42" valueReference="53" description="dw_4/dF_2 of the pending step (loads = 4)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalCompliance" unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_43" valueReference="54" description="dw_4/dF_3 of the pending step (loads = 4)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalCompliance" unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_44" valueReference="55" description="dw_4/dF_4 of the pending step (loads = 4)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalCompliance" unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="F_3_ref" valueReference="56" description="Load 3 that w_1 .. w_4 are for (loads = 4)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_4_ref" valueReference="57" description="Load 4 that w_1 .. w_4 are for (loads = 4)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_13" valueReference="58" description="Vehicle's dF_1/dy_3 (loads = 4)" causality="input" variability="continuous">
      <Real declaredType="TranslationalSpringConstant" unit="N/m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_14" valueReference="59" description="Vehicle's dF_1/dy_4 (loads = 4)" causality="input" variability="continuous">
      <Real declaredType="TranslationalSpringConstant" unit="N/m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_23" valueReference="60" description="Vehicle's dF_2/dy_3 (loads = 4)" causality="input" variability="continuous">
      <Real declaredType="TranslationalSpringConstant" unit="N/m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_24" valueReference="61" description="Vehicle's dF_2/dy_4 (loads = 4)" causality="input" variability="continuous">
      <Real declaredType="TranslationalSpringConstant" unit="N/m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_31" valueReference="62" description="Vehicle's dF_3/dy_1 (loads = 4)" causality="input" variability="continuous">
      <Real declaredType="TranslationalSpringConstant" unit="N/m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_32" valueReference="63" description="Vehicle's dF_3/dy_2 (loads = 4)" causality="input" variability="continuous">
      <Real declaredType="TranslationalSpringConstant" unit="N/m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_33" valueReference="64" description="Vehicle's dF_3/dy_3 (loads = 4)" causality="input" variability="continuous">
      <Real declaredType="TranslationalSpringConstant" unit="N/m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_34" valueReference="65" description="Vehicle's dF_3/dy_4 (loads = 4)" causality="input" variability="continuous">
      <Real declaredType="TranslationalSpringConstant" unit="N/m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_41" valueReference="66" description="Vehicle's dF_4/dy_1 (loads = 4)" causality="input" variability="continuous">
      <Real declaredType="TranslationalSpringConstant" unit="N/m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_42" valueReference="67" description="Vehicle's dF_4/dy_2 (loads = 4)" causality="input" variability="continuous">
      <Real declaredType="TranslationalSpringConstant" unit="N/m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_43" valueReference="68" description="Vehicle's dF_4/dy_3 (loads = 4)" causality="input" variability="continuous">
      <Real declaredType="TranslationalSpringConstant" unit="N/m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_44" valueReference="69" description="Vehicle's dF_4/dy_4 (loads = 4)" causality="input" variability="continuous">
      <Real declaredType="TranslationalSpringConstant" unit="N/m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="y_3_ref" valueReference="70" description="Vehicle's y_3_ref (loads = 4)" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="y_4_ref" valueReference="71" description="Vehicle's y_4_ref (loads = 4)" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="r_3" valueReference="72" description="The rail's geometry at x_3 (loads = 4)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r_4" valueReference="73" description="The rail's geometry at x_4 (loads = 4)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="18" dependencies="14 15 16 17 26 27 28 29 30 31 32 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="19" dependencies="14 15 16 17 26 27 28 29 30 31 32 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="20" dependencies="14 15 16 17 26 27 28 29 30 31 32 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="21" dependencies="14 15 16 17 26 27 28 29 30 31 32 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="22" dependencies="14 15 16 17 26 27 28 29 30 31 32 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="23" dependencies="14 15 16 17 26 27 28 29 30 31 32 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="24" dependencies="14 15 16 17 26 27 28 29 30 31 32 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="25" dependencies="14 15 16 17 26 27 28 29 30 31 32 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="35" dependencies="14 15 26" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="36" dependencies="14 15 26" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="43" dependencies="14 15 16 17 26 27 28 29 30 31 32 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="44" dependencies="14 15 16 17 26 27 28 29 30 31 32 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="45" dependencies="14 15 16 17 26 27 28 29 30 31 32 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="14 15 16 17 26 27 28 29 30 31 32 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="14 15 16 17 26 27 28 29 30 31 32 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="14 15 16 17 26 27 28 29 30 31 32 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="14 15 16 17 26 27 28 29 30 31 32 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="14 15 16 17 26 27 28 29 30 31 32 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="14 15 16 17 26 27 28 29 30 31 32 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="14 15 16 17 26 27 28 29 30 31 32 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="14 15 16 17 26 27 28 29 30 31 32 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="14 15 16 17 26 27 28 29 30 31 32 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="55" dependencies="14 15 16 17 26 27 28 29 30 31 32 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="56" dependencies="14 15 16 17 26 27 28 29 30 31 32 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="57" dependencies="14 15 16 17 26 27 28 29 30 31 32 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="58" dependencies="14 15 16 17 26 27 28 29 30 31 32 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="73" dependencies="14 15 26" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="74" dependencies="14 15 26" dependenciesKind="dependent dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="18" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="19" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="20" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="21" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="22" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="23" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="24" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="25" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="35" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 26 33 34 37 38" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="36" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 26 33 34 37 38" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="43" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="44" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="45" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="55" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="56" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="57" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="58" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 26 27 28 29 30 31 32 33 34 37 38 39 40 41 42 59 60 61 62 63 64 65 66 67 68 69 70 71 72" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="73" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 26 33 34 37 38" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="74" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 26 33 34 37 38" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
