// Binds every export of one FMU crate (imported as `fmu`) to fmi-sys's
// function typedefs (FMI 3 and FMI 2): a wrong signature does not compile. Included by each
// FMU crate through fmu_checks::fmu_tests!.

#[test]
fn every_export_has_the_fmi3_signature() {
    use fmi_sys::fmi3 as c;
    use fmu::fmi3_exports as e;
    let bound = [
        { let f: c::fmi3ActivateModelPartitionTYPE = Some(e::fmi3ActivateModelPartition); f.is_some() },
        { let f: c::fmi3CompletedIntegratorStepTYPE = Some(e::fmi3CompletedIntegratorStep); f.is_some() },
        { let f: c::fmi3DeserializeFMUStateTYPE = Some(e::fmi3DeserializeFMUState); f.is_some() },
        { let f: c::fmi3DoStepTYPE = Some(e::fmi3DoStep); f.is_some() },
        { let f: c::fmi3EnterConfigurationModeTYPE = Some(e::fmi3EnterConfigurationMode); f.is_some() },
        { let f: c::fmi3EnterContinuousTimeModeTYPE = Some(e::fmi3EnterContinuousTimeMode); f.is_some() },
        { let f: c::fmi3EnterEventModeTYPE = Some(e::fmi3EnterEventMode); f.is_some() },
        { let f: c::fmi3EnterInitializationModeTYPE = Some(e::fmi3EnterInitializationMode); f.is_some() },
        { let f: c::fmi3EnterStepModeTYPE = Some(e::fmi3EnterStepMode); f.is_some() },
        { let f: c::fmi3EvaluateDiscreteStatesTYPE = Some(e::fmi3EvaluateDiscreteStates); f.is_some() },
        { let f: c::fmi3ExitConfigurationModeTYPE = Some(e::fmi3ExitConfigurationMode); f.is_some() },
        { let f: c::fmi3ExitInitializationModeTYPE = Some(e::fmi3ExitInitializationMode); f.is_some() },
        { let f: c::fmi3FreeFMUStateTYPE = Some(e::fmi3FreeFMUState); f.is_some() },
        { let f: c::fmi3FreeInstanceTYPE = Some(e::fmi3FreeInstance); f.is_some() },
        { let f: c::fmi3GetAdjointDerivativeTYPE = Some(e::fmi3GetAdjointDerivative); f.is_some() },
        { let f: c::fmi3GetBinaryTYPE = Some(e::fmi3GetBinary); f.is_some() },
        { let f: c::fmi3GetBooleanTYPE = Some(e::fmi3GetBoolean); f.is_some() },
        { let f: c::fmi3GetClockTYPE = Some(e::fmi3GetClock); f.is_some() },
        { let f: c::fmi3GetContinuousStateDerivativesTYPE = Some(e::fmi3GetContinuousStateDerivatives); f.is_some() },
        { let f: c::fmi3GetContinuousStatesTYPE = Some(e::fmi3GetContinuousStates); f.is_some() },
        { let f: c::fmi3GetDirectionalDerivativeTYPE = Some(e::fmi3GetDirectionalDerivative); f.is_some() },
        { let f: c::fmi3GetEventIndicatorsTYPE = Some(e::fmi3GetEventIndicators); f.is_some() },
        { let f: c::fmi3GetFMUStateTYPE = Some(e::fmi3GetFMUState); f.is_some() },
        { let f: c::fmi3GetFloat32TYPE = Some(e::fmi3GetFloat32); f.is_some() },
        { let f: c::fmi3GetFloat64TYPE = Some(e::fmi3GetFloat64); f.is_some() },
        { let f: c::fmi3GetInt16TYPE = Some(e::fmi3GetInt16); f.is_some() },
        { let f: c::fmi3GetInt32TYPE = Some(e::fmi3GetInt32); f.is_some() },
        { let f: c::fmi3GetInt64TYPE = Some(e::fmi3GetInt64); f.is_some() },
        { let f: c::fmi3GetInt8TYPE = Some(e::fmi3GetInt8); f.is_some() },
        { let f: c::fmi3GetIntervalDecimalTYPE = Some(e::fmi3GetIntervalDecimal); f.is_some() },
        { let f: c::fmi3GetIntervalFractionTYPE = Some(e::fmi3GetIntervalFraction); f.is_some() },
        { let f: c::fmi3GetNominalsOfContinuousStatesTYPE = Some(e::fmi3GetNominalsOfContinuousStates); f.is_some() },
        { let f: c::fmi3GetNumberOfContinuousStatesTYPE = Some(e::fmi3GetNumberOfContinuousStates); f.is_some() },
        { let f: c::fmi3GetNumberOfEventIndicatorsTYPE = Some(e::fmi3GetNumberOfEventIndicators); f.is_some() },
        { let f: c::fmi3GetNumberOfVariableDependenciesTYPE = Some(e::fmi3GetNumberOfVariableDependencies); f.is_some() },
        { let f: c::fmi3GetOutputDerivativesTYPE = Some(e::fmi3GetOutputDerivatives); f.is_some() },
        { let f: c::fmi3GetShiftDecimalTYPE = Some(e::fmi3GetShiftDecimal); f.is_some() },
        { let f: c::fmi3GetShiftFractionTYPE = Some(e::fmi3GetShiftFraction); f.is_some() },
        { let f: c::fmi3GetStringTYPE = Some(e::fmi3GetString); f.is_some() },
        { let f: c::fmi3GetUInt16TYPE = Some(e::fmi3GetUInt16); f.is_some() },
        { let f: c::fmi3GetUInt32TYPE = Some(e::fmi3GetUInt32); f.is_some() },
        { let f: c::fmi3GetUInt64TYPE = Some(e::fmi3GetUInt64); f.is_some() },
        { let f: c::fmi3GetUInt8TYPE = Some(e::fmi3GetUInt8); f.is_some() },
        { let f: c::fmi3GetVariableDependenciesTYPE = Some(e::fmi3GetVariableDependencies); f.is_some() },
        { let f: c::fmi3GetVersionTYPE = Some(e::fmi3GetVersion); f.is_some() },
        { let f: c::fmi3InstantiateCoSimulationTYPE = Some(e::fmi3InstantiateCoSimulation); f.is_some() },
        { let f: c::fmi3InstantiateModelExchangeTYPE = Some(e::fmi3InstantiateModelExchange); f.is_some() },
        { let f: c::fmi3InstantiateScheduledExecutionTYPE = Some(e::fmi3InstantiateScheduledExecution); f.is_some() },
        { let f: c::fmi3ResetTYPE = Some(e::fmi3Reset); f.is_some() },
        { let f: c::fmi3SerializeFMUStateTYPE = Some(e::fmi3SerializeFMUState); f.is_some() },
        { let f: c::fmi3SerializedFMUStateSizeTYPE = Some(e::fmi3SerializedFMUStateSize); f.is_some() },
        { let f: c::fmi3SetBinaryTYPE = Some(e::fmi3SetBinary); f.is_some() },
        { let f: c::fmi3SetBooleanTYPE = Some(e::fmi3SetBoolean); f.is_some() },
        { let f: c::fmi3SetClockTYPE = Some(e::fmi3SetClock); f.is_some() },
        { let f: c::fmi3SetContinuousStatesTYPE = Some(e::fmi3SetContinuousStates); f.is_some() },
        { let f: c::fmi3SetDebugLoggingTYPE = Some(e::fmi3SetDebugLogging); f.is_some() },
        { let f: c::fmi3SetFMUStateTYPE = Some(e::fmi3SetFMUState); f.is_some() },
        { let f: c::fmi3SetFloat32TYPE = Some(e::fmi3SetFloat32); f.is_some() },
        { let f: c::fmi3SetFloat64TYPE = Some(e::fmi3SetFloat64); f.is_some() },
        { let f: c::fmi3SetInt16TYPE = Some(e::fmi3SetInt16); f.is_some() },
        { let f: c::fmi3SetInt32TYPE = Some(e::fmi3SetInt32); f.is_some() },
        { let f: c::fmi3SetInt64TYPE = Some(e::fmi3SetInt64); f.is_some() },
        { let f: c::fmi3SetInt8TYPE = Some(e::fmi3SetInt8); f.is_some() },
        { let f: c::fmi3SetIntervalDecimalTYPE = Some(e::fmi3SetIntervalDecimal); f.is_some() },
        { let f: c::fmi3SetIntervalFractionTYPE = Some(e::fmi3SetIntervalFraction); f.is_some() },
        { let f: c::fmi3SetShiftDecimalTYPE = Some(e::fmi3SetShiftDecimal); f.is_some() },
        { let f: c::fmi3SetShiftFractionTYPE = Some(e::fmi3SetShiftFraction); f.is_some() },
        { let f: c::fmi3SetStringTYPE = Some(e::fmi3SetString); f.is_some() },
        { let f: c::fmi3SetTimeTYPE = Some(e::fmi3SetTime); f.is_some() },
        { let f: c::fmi3SetUInt16TYPE = Some(e::fmi3SetUInt16); f.is_some() },
        { let f: c::fmi3SetUInt32TYPE = Some(e::fmi3SetUInt32); f.is_some() },
        { let f: c::fmi3SetUInt64TYPE = Some(e::fmi3SetUInt64); f.is_some() },
        { let f: c::fmi3SetUInt8TYPE = Some(e::fmi3SetUInt8); f.is_some() },
        { let f: c::fmi3TerminateTYPE = Some(e::fmi3Terminate); f.is_some() },
        { let f: c::fmi3UpdateDiscreteStatesTYPE = Some(e::fmi3UpdateDiscreteStates); f.is_some() },
    ];
    assert_eq!(bound.len(), 75);
    assert!(bound.iter().all(|b| *b));
}

// FMI 2: the same binding for every export but the two whose arguments are
// structs (fmi2Instantiate, fmi2NewDiscreteStates): the crate's own struct
// types are distinct from bindgen's, so for those two the signature is
// checked with each side's struct, and the structs field by field (same
// offsets, same size and alignment).
#[test]
fn every_export_has_the_fmi2_signature() {
    use fmi_sys::fmi2 as c;
    use fmu::fmi2_exports as e;
    use fmu_export::ffi::fmi2 as ours;
    use std::mem::{align_of, offset_of, size_of};
    let bound = [
        { let f: c::fmi2GetTypesPlatformTYPE = Some(e::fmi2GetTypesPlatform); f.is_some() },
        { let f: c::fmi2GetVersionTYPE = Some(e::fmi2GetVersion); f.is_some() },
        { let f: c::fmi2SetDebugLoggingTYPE = Some(e::fmi2SetDebugLogging); f.is_some() },
        { let f: c::fmi2FreeInstanceTYPE = Some(e::fmi2FreeInstance); f.is_some() },
        { let f: c::fmi2SetupExperimentTYPE = Some(e::fmi2SetupExperiment); f.is_some() },
        { let f: c::fmi2EnterInitializationModeTYPE = Some(e::fmi2EnterInitializationMode); f.is_some() },
        { let f: c::fmi2ExitInitializationModeTYPE = Some(e::fmi2ExitInitializationMode); f.is_some() },
        { let f: c::fmi2TerminateTYPE = Some(e::fmi2Terminate); f.is_some() },
        { let f: c::fmi2ResetTYPE = Some(e::fmi2Reset); f.is_some() },
        { let f: c::fmi2GetRealTYPE = Some(e::fmi2GetReal); f.is_some() },
        { let f: c::fmi2GetIntegerTYPE = Some(e::fmi2GetInteger); f.is_some() },
        { let f: c::fmi2GetBooleanTYPE = Some(e::fmi2GetBoolean); f.is_some() },
        { let f: c::fmi2GetStringTYPE = Some(e::fmi2GetString); f.is_some() },
        { let f: c::fmi2SetRealTYPE = Some(e::fmi2SetReal); f.is_some() },
        { let f: c::fmi2SetIntegerTYPE = Some(e::fmi2SetInteger); f.is_some() },
        { let f: c::fmi2SetBooleanTYPE = Some(e::fmi2SetBoolean); f.is_some() },
        { let f: c::fmi2SetStringTYPE = Some(e::fmi2SetString); f.is_some() },
        { let f: c::fmi2GetFMUstateTYPE = Some(e::fmi2GetFMUstate); f.is_some() },
        { let f: c::fmi2SetFMUstateTYPE = Some(e::fmi2SetFMUstate); f.is_some() },
        { let f: c::fmi2FreeFMUstateTYPE = Some(e::fmi2FreeFMUstate); f.is_some() },
        { let f: c::fmi2SerializedFMUstateSizeTYPE = Some(e::fmi2SerializedFMUstateSize); f.is_some() },
        { let f: c::fmi2SerializeFMUstateTYPE = Some(e::fmi2SerializeFMUstate); f.is_some() },
        { let f: c::fmi2DeSerializeFMUstateTYPE = Some(e::fmi2DeSerializeFMUstate); f.is_some() },
        { let f: c::fmi2GetDirectionalDerivativeTYPE = Some(e::fmi2GetDirectionalDerivative); f.is_some() },
        { let f: c::fmi2EnterEventModeTYPE = Some(e::fmi2EnterEventMode); f.is_some() },
        { let f: c::fmi2EnterContinuousTimeModeTYPE = Some(e::fmi2EnterContinuousTimeMode); f.is_some() },
        { let f: c::fmi2CompletedIntegratorStepTYPE = Some(e::fmi2CompletedIntegratorStep); f.is_some() },
        { let f: c::fmi2SetTimeTYPE = Some(e::fmi2SetTime); f.is_some() },
        { let f: c::fmi2SetContinuousStatesTYPE = Some(e::fmi2SetContinuousStates); f.is_some() },
        { let f: c::fmi2GetDerivativesTYPE = Some(e::fmi2GetDerivatives); f.is_some() },
        { let f: c::fmi2GetEventIndicatorsTYPE = Some(e::fmi2GetEventIndicators); f.is_some() },
        { let f: c::fmi2GetContinuousStatesTYPE = Some(e::fmi2GetContinuousStates); f.is_some() },
        { let f: c::fmi2GetNominalsOfContinuousStatesTYPE = Some(e::fmi2GetNominalsOfContinuousStates); f.is_some() },
        { let f: c::fmi2SetRealInputDerivativesTYPE = Some(e::fmi2SetRealInputDerivatives); f.is_some() },
        { let f: c::fmi2GetRealOutputDerivativesTYPE = Some(e::fmi2GetRealOutputDerivatives); f.is_some() },
        { let f: c::fmi2DoStepTYPE = Some(e::fmi2DoStep); f.is_some() },
        { let f: c::fmi2CancelStepTYPE = Some(e::fmi2CancelStep); f.is_some() },
        { let f: c::fmi2GetStatusTYPE = Some(e::fmi2GetStatus); f.is_some() },
        { let f: c::fmi2GetRealStatusTYPE = Some(e::fmi2GetRealStatus); f.is_some() },
        { let f: c::fmi2GetIntegerStatusTYPE = Some(e::fmi2GetIntegerStatus); f.is_some() },
        { let f: c::fmi2GetBooleanStatusTYPE = Some(e::fmi2GetBooleanStatus); f.is_some() },
        { let f: c::fmi2GetStringStatusTYPE = Some(e::fmi2GetStringStatus); f.is_some() },
    ];
    assert!(bound.iter().all(|&b| b));

    // The logger callback type is the same type.
    let logger: ours::CallbackLogger = None;
    let _: c::fmi2CallbackLogger = logger;
    macro_rules! same_layout {
        ($a:ty, $b:ty, $(($fa:ident, $fb:ident)),+) => {
            assert_eq!((size_of::<$a>(), align_of::<$a>()), (size_of::<$b>(), align_of::<$b>()));
            $(assert_eq!(offset_of!($a, $fa), offset_of!($b, $fb), stringify!($fb));)+
        };
    }
    same_layout!(ours::CallbackFunctions, c::fmi2CallbackFunctions,
        (logger, logger), (allocate_memory, allocateMemory), (free_memory, freeMemory),
        (step_finished, stepFinished), (component_environment, componentEnvironment));
    same_layout!(ours::EventInfo, c::fmi2EventInfo,
        (new_discrete_states_needed, newDiscreteStatesNeeded),
        (terminate_simulation, terminateSimulation),
        (nominals_changed, nominalsOfContinuousStatesChanged),
        (values_changed, valuesOfContinuousStatesChanged),
        (next_event_time_defined, nextEventTimeDefined), (next_event_time, nextEventTime));
    // Each of the two: our export has the signature S with our struct,
    // fmi-sys's typedef is S with its struct, and the structs agree above.
    macro_rules! same_but_struct {
        ($ours:expr, $typedef:ty, ($($arg:ty),*) -> $ret:ty, $a:ty, $b:ty) => {{
            let _: unsafe extern "C" fn($($arg,)* $a) -> $ret = $ours;
            let _: $typedef = None::<unsafe extern "C" fn($($arg,)* $b) -> $ret>;
        }};
    }
    let _: unsafe extern "C" fn(
        c::fmi2String, c::fmi2Type, c::fmi2String, c::fmi2String,
        *const ours::CallbackFunctions, c::fmi2Boolean, c::fmi2Boolean,
    ) -> c::fmi2Component = e::fmi2Instantiate;
    let _: c::fmi2InstantiateTYPE = None::<unsafe extern "C" fn(
        c::fmi2String, c::fmi2Type, c::fmi2String, c::fmi2String,
        *const c::fmi2CallbackFunctions, c::fmi2Boolean, c::fmi2Boolean,
    ) -> c::fmi2Component>;
    same_but_struct!(e::fmi2NewDiscreteStates, c::fmi2NewDiscreteStatesTYPE,
        (c::fmi2Component) -> c::fmi2Status, *mut ours::EventInfo, *mut c::fmi2EventInfo);
    assert_eq!(bound.len() + 2, 44);
}
