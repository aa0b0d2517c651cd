//! The C types of the FMI 3.0 API (fmi3PlatformTypes.h, fmi3FunctionTypes.h),
//! and in [`fmi2`] those of FMI 2.0.

use std::ffi::{c_char, c_uint, c_void};

/// fmi3Status (a C enum: unsigned int, as bindgen and gcc see it).
pub type Status = c_uint;
/// fmi3OK.
pub const OK: Status = 0;
/// fmi3Warning.
pub const WARNING: Status = 1;
/// fmi3Error.
pub const ERROR: Status = 3;

/// fmi3Instance.
pub type Instance = *mut c_void;
/// fmi3InstanceEnvironment.
pub type InstanceEnvironment = *mut c_void;
/// fmi3FMUState.
pub type FmuState = *mut c_void;
/// fmi3ValueReference.
pub type ValueReference = u32;
/// fmi3String.
pub type FmiString = *const c_char;
/// fmi3Binary.
pub type Binary = *const u8;
/// fmi3DependencyKind (a C enum).
pub type DependencyKind = c_uint;
/// fmi3IntervalQualifier (a C enum).
pub type IntervalQualifier = c_uint;

/// fmi3LogMessageCallback.
pub type LogMessageCallback = Option<
    unsafe extern "C" fn(
        env: InstanceEnvironment,
        status: Status,
        category: FmiString,
        message: FmiString,
    ),
>;

/// fmi3IntermediateUpdateCallback.
pub type IntermediateUpdateCallback = Option<
    unsafe extern "C" fn(
        env: InstanceEnvironment,
        intermediate_update_time: f64,
        intermediate_variable_set_requested: bool,
        intermediate_variable_get_allowed: bool,
        intermediate_step_finished: bool,
        can_return_early: bool,
        early_return_requested: *mut bool,
        early_return_time: *mut f64,
    ),
>;

/// fmi3ClockUpdateCallback.
pub type ClockUpdateCallback = Option<unsafe extern "C" fn(env: InstanceEnvironment)>;

/// fmi3LockPreemptionCallback and fmi3UnlockPreemptionCallback.
pub type PreemptionCallback = Option<unsafe extern "C" fn()>;

/// The C types of the FMI 2.0 API (fmi2TypesPlatform.h, fmi2FunctionTypes.h)
/// that differ from FMI 3's: fmi2Status has the same codes as fmi3Status,
/// fmi2ValueReference is the same u32, fmi2Real is f64.
pub mod fmi2 {
    use std::ffi::{c_char, c_int, c_uint, c_void};

    /// fmi2Boolean: a C `int` (fmi2True = 1), not a C `bool`.
    pub type Boolean = c_int;
    /// fmi2Integer.
    pub type Integer = c_int;
    /// fmi2Component.
    pub type Component = *mut c_void;
    /// fmi2ComponentEnvironment.
    pub type ComponentEnvironment = *mut c_void;
    /// fmi2Type (a C enum): fmi2ModelExchange 0, fmi2CoSimulation 1.
    pub type FmuType = c_uint;
    /// fmi2CoSimulation.
    pub const CO_SIMULATION: FmuType = 1;
    /// fmi2StatusKind (a C enum).
    pub type StatusKind = c_uint;
    /// fmi2LastSuccessfulTime.
    pub const LAST_SUCCESSFUL_TIME: StatusKind = 2;
    /// fmi2Terminated.
    pub const TERMINATED: StatusKind = 3;
    /// fmi2Byte.
    pub type Byte = c_char;

    /// fmi2CallbackLogger: `message` is a printf format, so the layer
    /// passes its text with every `%` doubled and no further arguments.
    pub type CallbackLogger = Option<
        unsafe extern "C" fn(
            env: ComponentEnvironment,
            instance_name: *const c_char,
            status: super::Status,
            category: *const c_char,
            message: *const c_char,
            ...
        ),
    >;

    /// fmi2CallbackFunctions (8-byte packing, as the header's
    /// `#pragma pack(push, 8)` gives on every platform we map).
    #[repr(C)]
    pub struct CallbackFunctions {
        /// logger.
        pub logger: CallbackLogger,
        /// allocateMemory (unused: canNotUseMemoryManagementFunctions).
        pub allocate_memory: Option<unsafe extern "C" fn(nobj: usize, size: usize) -> *mut c_void>,
        /// freeMemory (unused).
        pub free_memory: Option<unsafe extern "C" fn(obj: *mut c_void)>,
        /// stepFinished (unused: doStep never returns fmi2Pending).
        pub step_finished:
            Option<unsafe extern "C" fn(env: ComponentEnvironment, status: super::Status)>,
        /// componentEnvironment, passed back to the logger.
        pub component_environment: ComponentEnvironment,
    }

    /// fmi2EventInfo (Model Exchange only; its functions are refused).
    #[repr(C)]
    pub struct EventInfo {
        /// newDiscreteStatesNeeded.
        pub new_discrete_states_needed: Boolean,
        /// terminateSimulation.
        pub terminate_simulation: Boolean,
        /// nominalsOfContinuousStatesChanged.
        pub nominals_changed: Boolean,
        /// valuesOfContinuousStatesChanged.
        pub values_changed: Boolean,
        /// nextEventTimeDefined.
        pub next_event_time_defined: Boolean,
        /// nextEventTime.
        pub next_event_time: f64,
    }
}
