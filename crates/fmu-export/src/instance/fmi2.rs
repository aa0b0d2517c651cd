//! The FMI 2.0 calls whose shape differs from FMI 3's: instantiation with a
//! callback struct, fmi2SetupExperiment before initialisation, fmi2DoStep
//! without output flags, fmi2Integer access to the Int32, UInt64 and
//! Enumeration variables, and the status queries. Everything else FMI 2
//! shares with FMI 3 goes to the same bodies, under its FMI 2 name.

use std::ffi::c_int;

use super::lifecycle::instantiate_with;
use super::*;
use crate::ffi::fmi2::{self as c2, Boolean, CallbackFunctions, FmuType, Integer, StatusKind};

/// fmi2Instantiate: Co-Simulation only; `fmuGUID` is the instantiation token.
///
/// # Safety
/// String arguments must be NULL or NUL-terminated; `functions` NULL or a
/// valid fmi2CallbackFunctions.
pub unsafe fn instantiate<M: Model>(
    name: *const c_char,
    fmu_type: FmuType,
    guid: *const c_char,
    resource_location: *const c_char,
    functions: *const CallbackFunctions,
    logging_on: Boolean,
) -> *mut c_void {
    if functions.is_null() {
        // No logger to say why: the FMI 2 standard requires the struct.
        return std::ptr::null_mut();
    }
    // SAFETY: non-NULL and valid by this function's contract.
    let functions = unsafe { &*functions };
    let instance_name = if name.is_null() {
        CString::default()
    } else {
        // SAFETY: non-NULL, NUL-terminated by the FMI contract.
        unsafe { CStr::from_ptr(name) }.to_owned()
    };
    let logger = Logger::Fmi2 {
        env: functions.component_environment,
        callback: functions.logger,
        name: instance_name,
    };
    if fmu_type != c2::CO_SIMULATION {
        let inst = Instance::<M>::new(logger, true);
        inst.log(
            ffi::ERROR,
            "fmi2Instantiate: fmuType must be fmi2CoSimulation: this FMU is Co-Simulation only",
        );
        return std::ptr::null_mut();
    }
    // SAFETY: the strings as this function's contract says.
    unsafe {
        instantiate_with::<M>(
            "fmi2Instantiate",
            logger,
            logging_on != 0,
            name,
            guid,
            resource_location,
        )
    }
}

/// fmi2SetupExperiment: the start and stop time, before initialisation
/// (the tolerance is not used: the models are fixed-step).
///
/// # Safety
/// `ptr` as [`live`] requires.
pub unsafe fn setup_experiment<M: Model>(
    ptr: *mut c_void,
    start_time: f64,
    stop_time_defined: Boolean,
    stop_time: f64,
) -> Status {
    // SAFETY: the handle is as `live` requires, by this function's contract.
    let inst = unsafe { live::<M>(ptr) };
    run::<M>(inst, "fmi2SetupExperiment", Call::SetupExperiment, |inst| {
        inst.set_experiment(start_time, (stop_time_defined != 0).then_some(stop_time))?;
        Ok(ffi::OK)
    })
}

/// fmi2EnterInitializationMode: with fmi2SetupExperiment's times (0 and
/// none if it was not called).
///
/// # Safety
/// `ptr` as [`live`] requires.
pub unsafe fn enter_initialization_mode<M: Model>(ptr: *mut c_void) -> Status {
    // SAFETY: the handle is as `live` requires, by this function's contract.
    let inst = unsafe { live::<M>(ptr) };
    run::<M>(
        inst,
        "fmi2EnterInitializationMode",
        Call::EnterInitializationMode,
        |inst| {
            inst.core.mode = Mode::Initialization;
            Ok(ffi::OK)
        },
    )
}

/// fmi2DoStep: fmi3DoStep's body; the step always completes (never fmi2Pending).
///
/// # Safety
/// `ptr` as [`live`] requires.
pub unsafe fn do_step<M: Model>(ptr: *mut c_void, current: f64, h: f64) -> Status {
    let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
    // SAFETY: the handle by this function's contract; the flags are ours.
    unsafe {
        super::do_step::<M>(
            ptr,
            "fmi2DoStep",
            current,
            h,
            &mut event,
            &mut terminate,
            &mut early,
            &mut last,
        )
    }
}

/// The variables fmi2GetInteger and fmi2SetInteger reach: FMI 2's Integer
/// is 32 bits, so Int64 and UInt64 values are passed when they fit.
fn integer_variable<M: Model>(vr: ValueReference) -> Result<&'static crate::Variable, String> {
    let v = M::VARIABLES
        .get(vr as usize)
        .ok_or_else(|| format!("unknown value reference {vr}"))?;
    match v.kind {
        Kind::Int32 | Kind::Int64 | Kind::UInt64 | Kind::Enumeration(_) => Ok(v),
        _ => Err(format!(
            "value reference {vr} ({}) is {:?}, not an Integer or Enumeration",
            v.name, v.kind
        )),
    }
}

/// fmi2GetInteger: the Int32, UInt64 and Enumeration variables.
///
/// # Safety
/// `ptr` as [`live`] requires; `vrs` and `out` hold `nvr` elements.
pub unsafe fn get_integers<M: Model>(
    ptr: *mut c_void,
    vrs: *const ValueReference,
    nvr: usize,
    out: *mut Integer,
) -> Status {
    // SAFETY: the handle is as `live` requires, by this function's contract.
    let inst = unsafe { live::<M>(ptr) };
    run::<M>(inst, "fmi2GetInteger", Call::GetValues, |inst| {
        // SAFETY: lengths by the FMI contract.
        let vrs = unsafe { slice(vrs, nvr, "vr")? };
        // SAFETY: as above.
        let out = unsafe { slice_mut(out, nvr, "value")? };
        for &vr in vrs {
            integer_variable::<M>(vr)?;
        }
        inst.current()?;
        for (o, &vr) in out.iter_mut().zip(vrs) {
            let wide = match inst.core.values.value(vr) {
                Some(Value::I32(x)) => i64::from(x),
                Some(Value::I64(x)) => x,
                Some(Value::U64(x)) => i64::try_from(x).unwrap_or(i64::MAX),
                _ => return Err("stored value of another type".into()),
            };
            *o = c_int::try_from(wide).map_err(|_| {
                format!(
                    "{} = {wide} does not fit an fmi2Integer",
                    M::VARIABLES[vr as usize].name
                )
            })?;
        }
        Ok(ffi::OK)
    })
}

/// fmi2SetInteger: the Int32, UInt64 (from 0) and Enumeration variables.
///
/// # Safety
/// `ptr` as [`live`] requires; `vrs` and `values` hold `nvr` elements.
pub unsafe fn set_integers<M: Model>(
    ptr: *mut c_void,
    vrs: *const ValueReference,
    nvr: usize,
    values: *const Integer,
) -> Status {
    // SAFETY: the handle is as `live` requires, by this function's contract.
    let inst = unsafe { live::<M>(ptr) };
    run::<M>(inst, "fmi2SetInteger", Call::SetValues, |inst| {
        // SAFETY: lengths by the FMI contract.
        let vrs = unsafe { slice(vrs, nvr, "vr")? };
        // SAFETY: as above.
        let values = unsafe { slice(values, nvr, "value")? };
        let mut new = Vec::with_capacity(nvr);
        for (&vr, &x) in vrs.iter().zip(values) {
            let v = integer_variable::<M>(vr)?;
            new.push(match v.kind {
                Kind::Int32 => Value::I32(x),
                Kind::UInt64 => Value::U64(
                    u64::try_from(x).map_err(|_| format!("{} = {x} is negative", v.name))?,
                ),
                _ => Value::I64(i64::from(x)),
            });
        }
        inst.set_values(vrs, new)?;
        Ok(ffi::OK)
    })
}

/// fmi2GetRealStatus: fmi2LastSuccessfulTime is the current time (every
/// step completes); the other kinds are refused.
///
/// # Safety
/// `ptr` as [`live`] requires; `value` writable or NULL.
pub unsafe fn get_real_status<M: Model>(
    ptr: *mut c_void,
    kind: StatusKind,
    value: *mut f64,
) -> Status {
    // SAFETY: the handle is as `live` requires, by this function's contract.
    let inst = unsafe { live::<M>(ptr) };
    run::<M>(inst, "fmi2GetRealStatus", Call::GetStatus, |inst| {
        if kind != c2::LAST_SUCCESSFUL_TIME {
            return Err(format!(
                "status kind {kind} has no Real value (only fmi2LastSuccessfulTime)"
            ));
        }
        if value.is_null() {
            return Err(is_null("value"));
        }
        // SAFETY: non-NULL, writable by contract.
        unsafe { *value = inst.core.time };
        Ok(ffi::OK)
    })
}

/// fmi2GetBooleanStatus: fmi2Terminated is always false (the FMU never
/// asks to end the simulation); the other kinds are refused.
///
/// # Safety
/// `ptr` as [`live`] requires; `value` writable or NULL.
pub unsafe fn get_boolean_status<M: Model>(
    ptr: *mut c_void,
    kind: StatusKind,
    value: *mut Boolean,
) -> Status {
    // SAFETY: the handle is as `live` requires, by this function's contract.
    let inst = unsafe { live::<M>(ptr) };
    run::<M>(inst, "fmi2GetBooleanStatus", Call::GetStatus, |_| {
        if kind != c2::TERMINATED {
            return Err(format!(
                "status kind {kind} has no Boolean value (only fmi2Terminated)"
            ));
        }
        if value.is_null() {
            return Err(is_null("value"));
        }
        // SAFETY: non-NULL, writable by contract.
        unsafe { *value = 0 };
        Ok(ffi::OK)
    })
}
