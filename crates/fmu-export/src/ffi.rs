//! The C types of the FMI 3.0 API (fmi3PlatformTypes.h, fmi3FunctionTypes.h).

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
