<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Bridge" guid="{5b8e2c71-9a4d-4f63-8e1b-2d7c6a9f0e14}" description="Euler-Bernoulli bridge on point supports (one span or continuous), Rayleigh damping, a loss of EI, rigid ground before and after" generationTool="driveby fmu-export 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Bridge" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="m/N">
      <BaseUnit kg="-1" s="2"/>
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
    <SimpleType name="Acceleration">
      <Real quantity="Acceleration" unit="m/s2"/>
    </SimpleType>
    <SimpleType name="TranslationalSpringConstant">
      <Real quantity="TranslationalSpringConstant" unit="N/m"/>
    </SimpleType>
    <SimpleType name="TranslationalCompliance">
      <Real quantity="TranslationalCompliance" unit="m/N"/>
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
    <ScalarVariable name="start" valueReference="1" description="Position of the first support on the line (the approach lies before it)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="span_1" valueReference="2" description="Length of the first span" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="span_2" valueReference="3" description="Length of the second span, continuous over the support (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span_3" valueReference="4" description="Length of the third span (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span_4" valueReference="5" description="Length of the fourth span (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="EI" valueReference="6" description="Bending stiffness of the deck" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="BendingStiffness" unit="N.m2" start="25500000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="mass" valueReference="7" description="Mass per length of the deck" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="MassPerLength" unit="kg/m" start="12500.0"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_1" valueReference="8" description="Damping ratio of the first mode (Rayleigh damping through zeta_1 and zeta_2)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_2" valueReference="9" description="Damping ratio of the second mode" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="damage_start" valueReference="10" description="Start of the damaged stretch, on the line" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="damage_end" valueReference="11" description="End of the damaged stretch" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="damage_loss" valueReference="12" description="Fraction of EI lost over the damaged stretch, [0, 1)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="elements_per_span" valueReference="13" description="Beam elements per span" causality="parameter" variability="fixed" initial="exact">
      <Integer start="40"/>
    </ScalarVariable>
    <ScalarVariable name="gamma" valueReference="14" description="Newmark gamma (beta = (0.5 + gamma)^2 / 4)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="x_1" valueReference="15" description="Position of load 1 (axle 1) on the line" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_2" valueReference="16" description="Position of load 2 (axle 2) on the line" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_1" valueReference="17" description="Load 1, down positive" causality="input" variability="continuous">
      <Real declaredType="Force" unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_2" valueReference="18" description="Load 2, down positive" causality="input" variability="continuous">
      <Real declaredType="Force" unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="w_1" valueReference="19" description="Surface under load 1, up positive: the road's r_1 plus the deck's deflection (0 on the approach and the exit)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w_2" valueReference="20" description="Surface under load 2: r_2 plus the deflection" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_11" valueReference="21" description="dw_1/dF_1 of the pending step" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalCompliance" unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_12" valueReference="22" description="dw_1/dF_2 of the pending step" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalCompliance" unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_21" valueReference="23" description="dw_2/dF_1 of the pending step" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalCompliance" unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_22" valueReference="24" description="dw_2/dF_2 of the pending step" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalCompliance" unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="F_1_ref" valueReference="25" description="Load 1 that w_1, w_2 are for (the held one after a step): w(F) = w + dw_dF (F - F_ref)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_2_ref" valueReference="26" description="Load 2 that w_1, w_2 are for" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="speed" valueReference="27" description="Speed of the loads along the line: while the inputs are held after a step, the positions are predicted to have moved on at it (0: held where they were)" causality="input" variability="continuous">
      <Real declaredType="Velocity" unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_11" valueReference="28" description="Vehicle's dF_1/dy_1 (from its dF_dy_11; 0 when unconnected: F taken as it is)" causality="input" variability="continuous">
      <Real declaredType="TranslationalSpringConstant" unit="N/m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_12" valueReference="29" description="Vehicle's dF_1/dy_2" causality="input" variability="continuous">
      <Real declaredType="TranslationalSpringConstant" unit="N/m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_21" valueReference="30" description="Vehicle's dF_2/dy_1" causality="input" variability="continuous">
      <Real declaredType="TranslationalSpringConstant" unit="N/m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_22" valueReference="31" description="Vehicle's dF_2/dy_2" causality="input" variability="continuous">
      <Real declaredType="TranslationalSpringConstant" unit="N/m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="y_1_ref" valueReference="32" description="Vehicle's y_1_ref: its forces are F + dF_dy (y - y_ref)" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="y_2_ref" valueReference="33" description="Vehicle's y_2_ref" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="w_mid" valueReference="34" description="Deflection at the first span's middle, up positive" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="a_mid" valueReference="35" description="Vertical acceleration at the first span's middle" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Acceleration" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="r_1" valueReference="36" description="The road's height at x_1, on the approach, the deck and the exit alike (connect a Road's y_1; 0: a flat line): w_1 is it plus the deflection" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="r_2" valueReference="37" description="The road's height at x_2 (a Road's y_2)" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="R_1" valueReference="38" description="Reaction of the first support (at start), upward on the deck positive" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="R_2" valueReference="39" description="Reaction of the second support" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="R_3" valueReference="40" description="Reaction of the third support (0 with one span)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="R_4" valueReference="41" description="Reaction of the fourth support (0 with fewer spans)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="R_5" valueReference="42" description="Reaction of the fifth support (0 with fewer spans)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="loads" valueReference="43" description="How many loads: 2 (a half-car: x_1, x_2) or 4 (a coach's wheelsets: x_1 .. x_4, the one-exchange map 4x4)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="x_3" valueReference="44" description="Position of load 3 (loads = 4)" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_4" valueReference="45" description="Position of load 4 (loads = 4)" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_3" valueReference="46" description="Load 3, down positive (loads = 4)" causality="input" variability="continuous">
      <Real declaredType="Force" unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_4" valueReference="47" description="Load 4, down positive (loads = 4)" causality="input" variability="continuous">
      <Real declaredType="Force" unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="w_3" valueReference="48" description="Surface under load 3, as w_1 (loads = 4; 0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="w_4" valueReference="49" description="Surface under load 4, as w_1 (loads = 4; 0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_13" valueReference="50" description="dw_1/dF_3 of the pending step (loads = 4)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalCompliance" unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_14" valueReference="51" description="dw_1/dF_4 of the pending step (loads = 4)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalCompliance" unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_23" valueReference="52" description="dw_2/dF_3 of the pending step (loads = 4)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalCompliance" unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_24" valueReference="53" description="dw_2/dF_4 of the pending step (loads = 4)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalCompliance" unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_31" valueReference="54" description="dw_3/dF_1 of the pending step (loads = 4)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalCompliance" unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_32" valueReference="55" description="dw_3/dF_2 of the pending step (loads = 4)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalCompliance" unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_33" valueReference="56" description="dw_3/dF_3 of the pending step (loads = 4)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalCompliance" unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_34" valueReference="57" description="dw_3/dF_4 of the pending step (loads = 4)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalCompliance" unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_41" valueReference="58" description="dw_4/dF_1 of the pending step (loads = 4)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalCompliance" unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_42" valueReference="59" description="dw_4/dF_2 of the pending step (loads = 4)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalCompliance" unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_43" valueReference="60" description="dw_4/dF_3 of the pending step (loads = 4)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalCompliance" unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dw_dF_44" valueReference="61" description="dw_4/dF_4 of the pending step (loads = 4)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="TranslationalCompliance" unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="F_3_ref" valueReference="62" description="Load 3 that w_1 .. w_4 are for (loads = 4)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_4_ref" valueReference="63" description="Load 4 that w_1 .. w_4 are for (loads = 4)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_13" valueReference="64" description="Vehicle's dF_1/dy_3 (loads = 4)" causality="input" variability="continuous">
      <Real declaredType="TranslationalSpringConstant" unit="N/m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_14" valueReference="65" description="Vehicle's dF_1/dy_4 (loads = 4)" causality="input" variability="continuous">
      <Real declaredType="TranslationalSpringConstant" unit="N/m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_23" valueReference="66" description="Vehicle's dF_2/dy_3 (loads = 4)" causality="input" variability="continuous">
      <Real declaredType="TranslationalSpringConstant" unit="N/m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_24" valueReference="67" description="Vehicle's dF_2/dy_4 (loads = 4)" causality="input" variability="continuous">
      <Real declaredType="TranslationalSpringConstant" unit="N/m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_31" valueReference="68" description="Vehicle's dF_3/dy_1 (loads = 4)" causality="input" variability="continuous">
      <Real declaredType="TranslationalSpringConstant" unit="N/m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_32" valueReference="69" description="Vehicle's dF_3/dy_2 (loads = 4)" causality="input" variability="continuous">
      <Real declaredType="TranslationalSpringConstant" unit="N/m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_33" valueReference="70" description="Vehicle's dF_3/dy_3 (loads = 4)" causality="input" variability="continuous">
      <Real declaredType="TranslationalSpringConstant" unit="N/m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_34" valueReference="71" description="Vehicle's dF_3/dy_4 (loads = 4)" causality="input" variability="continuous">
      <Real declaredType="TranslationalSpringConstant" unit="N/m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_41" valueReference="72" description="Vehicle's dF_4/dy_1 (loads = 4)" causality="input" variability="continuous">
      <Real declaredType="TranslationalSpringConstant" unit="N/m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_42" valueReference="73" description="Vehicle's dF_4/dy_2 (loads = 4)" causality="input" variability="continuous">
      <Real declaredType="TranslationalSpringConstant" unit="N/m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_43" valueReference="74" description="Vehicle's dF_4/dy_3 (loads = 4)" causality="input" variability="continuous">
      <Real declaredType="TranslationalSpringConstant" unit="N/m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dF_dy_44" valueReference="75" description="Vehicle's dF_4/dy_4 (loads = 4)" causality="input" variability="continuous">
      <Real declaredType="TranslationalSpringConstant" unit="N/m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="y_3_ref" valueReference="76" description="Vehicle's y_3_ref (loads = 4)" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="y_4_ref" valueReference="77" description="Vehicle's y_4_ref (loads = 4)" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="r_3" valueReference="78" description="The road's height at x_3 (loads = 4)" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="r_4" valueReference="79" description="The road's height at x_4 (loads = 4)" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="20" dependencies="16 17 18 19 28 29 30 31 32 33 34 37 38 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="21" dependencies="16 17 18 19 28 29 30 31 32 33 34 37 38 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="22" dependencies="16 17 18 19 28 29 30 31 32 33 34 37 38 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="23" dependencies="16 17 18 19 28 29 30 31 32 33 34 37 38 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="24" dependencies="16 17 18 19 28 29 30 31 32 33 34 37 38 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="25" dependencies="16 17 18 19 28 29 30 31 32 33 34 37 38 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="26" dependencies="16 17 18 19 28 29 30 31 32 33 34 37 38 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="27" dependencies="16 17 18 19 28 29 30 31 32 33 34 37 38 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="35" dependencies="16 17 18 19 28 29 30 31 32 33 34 37 38 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="36" dependencies="16 17 18 19 28 29 30 31 32 33 34 37 38 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="39" dependencies="16 17 18 19 28 29 30 31 32 33 34 37 38 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="40" dependencies="16 17 18 19 28 29 30 31 32 33 34 37 38 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="41" dependencies="16 17 18 19 28 29 30 31 32 33 34 37 38 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="42" dependencies="16 17 18 19 28 29 30 31 32 33 34 37 38 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="43" dependencies="16 17 18 19 28 29 30 31 32 33 34 37 38 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="16 17 18 19 28 29 30 31 32 33 34 37 38 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="16 17 18 19 28 29 30 31 32 33 34 37 38 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="16 17 18 19 28 29 30 31 32 33 34 37 38 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="16 17 18 19 28 29 30 31 32 33 34 37 38 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="16 17 18 19 28 29 30 31 32 33 34 37 38 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="16 17 18 19 28 29 30 31 32 33 34 37 38 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="55" dependencies="16 17 18 19 28 29 30 31 32 33 34 37 38 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="56" dependencies="16 17 18 19 28 29 30 31 32 33 34 37 38 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="57" dependencies="16 17 18 19 28 29 30 31 32 33 34 37 38 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="58" dependencies="16 17 18 19 28 29 30 31 32 33 34 37 38 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="59" dependencies="16 17 18 19 28 29 30 31 32 33 34 37 38 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="16 17 18 19 28 29 30 31 32 33 34 37 38 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="61" dependencies="16 17 18 19 28 29 30 31 32 33 34 37 38 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="62" dependencies="16 17 18 19 28 29 30 31 32 33 34 37 38 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="63" dependencies="16 17 18 19 28 29 30 31 32 33 34 37 38 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="64" dependencies="16 17 18 19 28 29 30 31 32 33 34 37 38 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="20" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34 37 38 44 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="21" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34 37 38 44 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="22" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34 37 38 44 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="23" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34 37 38 44 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="24" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34 37 38 44 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="25" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34 37 38 44 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="26" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34 37 38 44 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="27" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34 37 38 44 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="35" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34 37 38 44 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="36" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34 37 38 44 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="39" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34 37 38 44 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="40" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34 37 38 44 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="41" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34 37 38 44 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="42" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34 37 38 44 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="43" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34 37 38 44 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34 37 38 44 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34 37 38 44 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34 37 38 44 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34 37 38 44 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34 37 38 44 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34 37 38 44 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="55" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34 37 38 44 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="56" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34 37 38 44 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="57" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34 37 38 44 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="58" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34 37 38 44 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="59" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34 37 38 44 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34 37 38 44 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="61" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34 37 38 44 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="62" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34 37 38 44 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="63" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34 37 38 44 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="64" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34 37 38 44 45 46 47 48 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
