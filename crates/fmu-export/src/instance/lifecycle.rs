//! The calls that move an instance through its life: instantiate, free,
//! initialise, step, terminate, reset; and the refusal of what this layer
//! does not support.

use super::*;

/// fmi3InstantiateCoSimulation.
///
/// # Safety
/// String arguments must be NULL or NUL-terminated.
pub unsafe fn instantiate<M: Model>(
    name: *const c_char,
    token: *const c_char,
    resource_path: *const c_char,
    logging_on: bool,
    env: InstanceEnvironment,
    logger: LogMessageCallback,
) -> *mut c_void {
    let logger = Logger::Fmi3 {
        env,
        callback: logger,
    };
    // SAFETY: the strings as this function's contract says.
    unsafe {
        instantiate_with::<M>(
            "fmi3InstantiateCoSimulation",
            logger,
            logging_on,
            name,
            token,
            resource_path,
        )
    }
}

/// The body of fmi3InstantiateCoSimulation and fmi2Instantiate: checks the
/// name and the token (or GUID), keeps the resources folder.
///
/// # Safety
/// String arguments must be NULL or NUL-terminated.
pub(super) unsafe fn instantiate_with<M: Model>(
    function: &str,
    logger: Logger,
    logging_on: bool,
    name: *const c_char,
    token: *const c_char,
    resource_location: *const c_char,
) -> *mut c_void {
    let made = catch_unwind(AssertUnwindSafe(|| {
        let mut inst = Instance::<M>::new(logger, logging_on);
        let fail = |inst: &Instance<M>, msg: &str| {
            inst.log(ffi::ERROR, &format!("{function}: {msg}"));
            std::ptr::null_mut()
        };
        if name.is_null() {
            return fail(&inst, "instanceName is NULL");
        }
        if token.is_null() {
            return fail(&inst, "instantiationToken is NULL");
        }
        // SAFETY: non-NULL, NUL-terminated by the FMI contract.
        let token = unsafe { CStr::from_ptr(token) };
        if token.to_bytes() != M::INFO.token.as_bytes() {
            return fail(
                &inst,
                &format!(
                    "instantiationToken {:?} is not this FMU's {:?}",
                    token.to_string_lossy(),
                    M::INFO.token
                ),
            );
        }
        if !resource_location.is_null() {
            // SAFETY: non-NULL, NUL-terminated by the FMI contract.
            let location = unsafe { CStr::from_ptr(resource_location) }.to_string_lossy();
            match resource_folder(&location) {
                Ok(path) => inst.resources = Some(path),
                Err(e) => return fail(&inst, &e),
            }
        }
        Box::into_raw(Box::new(inst)) as *mut c_void
    }));
    made.unwrap_or(std::ptr::null_mut())
}

/// The resources folder from FMI 3's resourcePath (a path) or FMI 2's
/// fmuResourceLocation (a `file:` URI, RFC 8089, percent-encoded).
pub(super) fn resource_folder(location: &str) -> Result<PathBuf, String> {
    let Some(rest) = location.strip_prefix("file:") else {
        return Ok(PathBuf::from(location));
    };
    // file:///p, file://localhost/p and file:/p all name /p.
    let path = match rest.strip_prefix("//") {
        Some(authority) => {
            let slash = authority.find('/').unwrap_or(authority.len());
            let host = &authority[..slash];
            if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
                return Err(format!(
                    "fmuResourceLocation {location:?} names another host ({host})"
                ));
            }
            &authority[slash..]
        }
        None => rest,
    };
    let bytes = path.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = path
                .get(i + 1..i + 3)
                .and_then(|h| u8::from_str_radix(h, 16).ok())
                .ok_or_else(|| format!("fmuResourceLocation {location:?}: bad %-escape"))?;
            out.push(hex);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    let mut path = String::from_utf8(out)
        .map_err(|_| format!("fmuResourceLocation {location:?} is not UTF-8"))?;
    // file:///C:/dir is C:/dir on Windows.
    if path.len() > 2 && path.as_bytes()[2] == b':' && path.starts_with('/') {
        path.remove(0);
    }
    Ok(PathBuf::from(path))
}

/// fmi3FreeInstance: NULL is a no-op.
///
/// # Safety
/// `ptr` as [`live`] requires.
pub unsafe fn free_instance<M: Model>(ptr: *mut c_void) {
    if ptr.is_null() {
        return;
    }
    let inst = ptr as *mut Instance<M>;
    // SAFETY: see `live`: the magic word is read raw, first.
    let magic_word = unsafe { std::ptr::addr_of!((*inst).magic).read() };
    if magic_word != magic::<M>() {
        return;
    }
    // SAFETY: a live instance of ours, made by Box::into_raw: cleared, so a
    // second free of the same pointer is refused while its memory lasts,
    // and taken back once.
    unsafe {
        std::ptr::addr_of_mut!((*inst).magic).write(0);
        drop(Box::from_raw(inst));
    }
}

/// Logs and refuses a call this FMU does not support.
///
/// # Safety
/// `ptr` as [`live`] requires.
pub unsafe fn unsupported<M: Model>(ptr: *mut c_void, function: &str, why: &str) -> Status {
    // SAFETY: the handle is as `live` requires, by this function's contract.
    let inst = unsafe { live::<M>(ptr) };
    run::<M>(inst, function, Call::Unsupported, |_| Err(why.to_string()))
}

/// fmi3SetDebugLogging.
///
/// # Safety
/// `ptr` as [`live`] requires.
/// `categories` must hold `n` NUL-terminated strings.
pub unsafe fn set_debug_logging<M: Model>(
    ptr: *mut c_void,
    function: &str,
    on: bool,
    n: usize,
    categories: *const *const c_char,
) -> Status {
    // SAFETY: the handle is as `live` requires, by this function's contract.
    let inst = unsafe { live::<M>(ptr) };
    run::<M>(inst, function, Call::SetDebugLogging, |inst| {
        // SAFETY: n entries by the FMI contract.
        let cats = unsafe { slice(categories, n, "categories")? };
        for &c in cats {
            if c.is_null() {
                return Err("a category is NULL".into());
            }
            // SAFETY: non-NULL, NUL-terminated.
            let c = unsafe { CStr::from_ptr(c) }.to_string_lossy();
            if !LOG_CATEGORIES.iter().any(|(name, _)| *name == c) {
                return Err(format!("unknown log category {c:?}"));
            }
        }
        inst.logging_on = on;
        Ok(ffi::OK)
    })
}

/// fmi3EnterInitializationMode.
///
/// # Safety
/// `ptr` as [`live`] requires.
pub unsafe fn enter_initialization_mode<M: Model>(
    ptr: *mut c_void,
    function: &str,
    _tolerance_defined: bool,
    _tolerance: f64,
    start_time: f64,
    stop_time_defined: bool,
    stop_time: f64,
) -> Status {
    // SAFETY: the handle is as `live` requires, by this function's contract.
    let inst = unsafe { live::<M>(ptr) };
    run::<M>(inst, function, Call::EnterInitializationMode, |inst| {
        inst.set_experiment(start_time, stop_time_defined.then_some(stop_time))?;
        inst.core.mode = Mode::Initialization;
        Ok(ffi::OK)
    })
}

impl<M: Model> Instance<M> {
    /// The start and stop time (fmi3EnterInitializationMode's, or
    /// fmi2SetupExperiment's): checked, then kept.
    pub(super) fn set_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), String> {
        if !start.is_finite() {
            return Err(format!("startTime = {start} is not finite"));
        }
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return Err(format!("stopTime = {stop} is not finite and >= startTime"));
            }
        }
        self.core.time = start;
        self.core.start_time = start;
        self.core.stop_time = stop;
        self.core.pending_dt = None;
        self.core.inputs_time = start;
        Ok(())
    }
}

/// fmi3ExitInitializationMode: the static equilibrium becomes the committed state.
///
/// # Safety
/// `ptr` as [`live`] requires.
pub unsafe fn exit_initialization_mode<M: Model>(ptr: *mut c_void, function: &str) -> Status {
    // SAFETY: the handle is as `live` requires, by this function's contract.
    let inst = unsafe { live::<M>(ptr) };
    run::<M>(inst, function, Call::ExitInitializationMode, |inst| {
        inst.refresh()?;
        inst.commit()?;
        inst.core.mode = Mode::Step;
        Ok(ffi::OK)
    })
}

/// fmi3Terminate.
///
/// # Safety
/// `ptr` as [`live`] requires.
pub unsafe fn terminate<M: Model>(ptr: *mut c_void, function: &str) -> Status {
    // SAFETY: the handle is as `live` requires, by this function's contract.
    let inst = unsafe { live::<M>(ptr) };
    run::<M>(inst, function, Call::Terminate, |inst| {
        inst.core.mode = Mode::Terminated;
        Ok(ffi::OK)
    })
}

/// fmi3Reset: back to Instantiated with every start value.
///
/// # Safety
/// `ptr` as [`live`] requires.
pub unsafe fn reset<M: Model>(ptr: *mut c_void, function: &str) -> Status {
    // SAFETY: the handle is as `live` requires, by this function's contract.
    let inst = unsafe { live::<M>(ptr) };
    run::<M>(inst, function, Call::Reset, |inst| {
        let fresh = Instance::<M>::new(inst.logger.clone(), inst.logging_on);
        let resources = inst.resources.take();
        *inst = fresh;
        inst.resources = resources;
        Ok(ffi::OK)
    })
}

/// fmi3DoStep.
///
/// # Safety
/// `ptr` as [`live`] requires.
/// The four output pointers must be NULL or writable.
#[allow(clippy::too_many_arguments)]
pub unsafe fn do_step<M: Model>(
    ptr: *mut c_void,
    function: &str,
    current: f64,
    h: f64,
    event_handling_needed: *mut bool,
    terminate_simulation: *mut bool,
    early_return: *mut bool,
    last_successful_time: *mut f64,
) -> Status {
    // SAFETY: the handle is as `live` requires, by this function's contract.
    let inst = unsafe { live::<M>(ptr) };
    run::<M>(inst, function, Call::DoStep, |inst| {
        let nulls = [
            event_handling_needed.is_null(),
            terminate_simulation.is_null(),
            early_return.is_null(),
            last_successful_time.is_null(),
        ];
        if let Some(i) = nulls.iter().position(|&null| null) {
            let names = [
                "eventHandlingNeeded",
                "terminateSimulation",
                "earlyReturn",
                "lastSuccessfulTime",
            ];
            return Err(is_null(names[i]));
        }
        let tol = 1e-9 * inst.core.time.abs().max(1.0);
        if !(current.is_finite() && (current - inst.core.time).abs() <= tol) {
            return Err(format!(
                "currentCommunicationPoint = {current} is not the current time {}",
                inst.core.time
            ));
        }
        if !(h.is_finite() && h > 0.0) {
            return Err(format!(
                "communicationStepSize = {h} must be finite and > 0"
            ));
        }
        if let Some(stop) = inst.core.stop_time {
            if current + h > stop + 1e-9 * stop.abs().max(1.0) {
                return Err(format!(
                    "step to {} passes the stop time {stop}",
                    current + h
                ));
            }
        }
        inst.refresh()?;
        inst.commit()?;
        inst.core.time = current + h;
        inst.core.pending_dt = Some(model_step::<M>(h));
        inst.core.recalculate = true;
        // SAFETY: all four checked non-NULL above; the importer owns them.
        unsafe {
            *event_handling_needed = false;
            *terminate_simulation = false;
            *early_return = false;
            *last_successful_time = inst.core.time;
        }
        Ok(ffi::OK)
    })
}

/// The step the model takes for a communication step `h`: the default
/// step where `h` is within 8 ulps of it. Masters that count time as
/// k Δ pass h = (k + 1) Δ − k Δ, which varies in its last bits; the
/// direct inverse would amplify that (1.6e-8 m over 5 s against 1.8e-9 m
/// at a constant step), and the model's constants would be made anew each
/// step. The master's time is kept as it is.
fn model_step<M: Model>(h: f64) -> f64 {
    let step = M::INFO.default_step;
    if (h - step).abs() <= 8.0 * f64::EPSILON * step {
        step
    } else {
        h
    }
}

#[cfg(test)]
mod tests {
    use super::resource_folder;
    use std::path::PathBuf;

    #[test]
    fn resource_locations_become_folders() {
        let cases = [
            ("/tmp/fmu/resources", "/tmp/fmu/resources"),
            ("file:///tmp/fmu/resources", "/tmp/fmu/resources"),
            (
                "file://localhost/tmp/a%20b%25c/resources",
                "/tmp/a b%c/resources",
            ),
            ("file:/tmp/x", "/tmp/x"),
            ("file:///C:/Users/x/resources", "C:/Users/x/resources"),
            ("file:///tmp/%C3%A9t%C3%A9", "/tmp/été"),
        ];
        for (uri, path) in cases {
            assert_eq!(resource_folder(uri), Ok(PathBuf::from(path)), "{uri}");
        }
        for bad in [
            "file://server/share",
            "file:///tmp/%zz",
            "file:///tmp/%4",
            "file:///%ff",
        ] {
            assert!(resource_folder(bad).is_err(), "{bad}");
        }
    }
}
