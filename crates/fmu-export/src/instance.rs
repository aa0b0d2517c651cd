//! The instance, its state machine and the generic bodies of the exported
//! functions. Every body runs through [`live`] (NULL and identity check
//! through a raw read of the handle's magic word) and [`run`] (the
//! state check, `catch_unwind`, and an fmi3Error with one log line on any
//! failure). The `export_fmu!` macro only forwards the C symbols here.

use std::ffi::{c_char, c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;

use crate::ffi::{self, InstanceEnvironment, LogMessageCallback, Status, ValueReference};
pub use crate::mode::Mode;
use crate::state::{snapshot_magic, Core, Snapshot};
use crate::variables::{Causality, Kind, Scalar, Value, Values};
use crate::{Model, LOG_CATEGORIES};

// Marks a live instance of the FMU `M`: a freed pointer, or one of another
// FMU, fails the check instead of being used (as far as reading one word allows).
fn magic<M: Model>() -> u64 {
    // Evaluated at compile time: hashing the token on every call cost
    // about 20 ns of each FMI call.
    const { 0x4452_4956_4542_5933 ^ crate::identity(M::INFO.token) }
}

const ALL: &[Mode] = &[
    Mode::Instantiated,
    Mode::Initialization,
    Mode::Step,
    Mode::Terminated,
];
// The calls that bring a poisoned instance back.
const RECOVERY: &[Mode] = &[
    Mode::Instantiated,
    Mode::Initialization,
    Mode::Step,
    Mode::Terminated,
    Mode::Poisoned,
];
const GETTABLE: &[Mode] = &[Mode::Initialization, Mode::Step, Mode::Terminated];
const SETTABLE: &[Mode] = &[Mode::Instantiated, Mode::Initialization, Mode::Step];

/// One FMU instance: a magic word first (`repr(C)`), so a handle can be
/// checked through a raw read before any reference to it exists; the
/// importer's context; and the [`Core`] that a state snapshot copies whole.
#[repr(C)]
pub struct Instance<M: Model> {
    magic: u64,
    env: InstanceEnvironment,
    logger: LogMessageCallback,
    logging_on: bool,
    resources: Option<PathBuf>,
    // Per value reference: the API kind code and whether it is a Float64
    // input, so the checks of a get or set of inputs and outputs need not
    // read the variable table.
    api_codes: Box<[u8]>,
    float_inputs: Box<[bool]>,
    core: Core<M>,
}

impl<M: Model> Instance<M> {
    fn new(env: InstanceEnvironment, logger: LogMessageCallback, logging_on: bool) -> Self {
        Self {
            magic: magic::<M>(),
            env,
            logger,
            logging_on,
            resources: None,
            api_codes: M::VARIABLES.iter().map(|v| v.kind.api_code()).collect(),
            float_inputs: M::VARIABLES
                .iter()
                .map(|v| v.kind == Kind::Float64 && v.causality == Causality::Input)
                .collect(),
            core: Core::new(),
        }
    }

    /// The state the instance is in.
    pub fn mode(&self) -> Mode {
        self.core.mode
    }

    fn log(&self, status: Status, message: &str) {
        let Some(cb) = self.logger else { return };
        let category = if status == ffi::ERROR {
            LOG_CATEGORIES[0].0
        } else if self.logging_on {
            LOG_CATEGORIES[1].0
        } else {
            return;
        };
        let (Ok(cat), Ok(msg)) = (
            CString::new(category),
            CString::new(message.replace('\0', " ")),
        ) else {
            return;
        };
        // SAFETY: the callback was given by the importer for this instance;
        // both strings live until it returns.
        unsafe { cb(self.env, status, cat.as_ptr(), msg.as_ptr()) };
    }

    // Builds the model if parameters changed and recalculates the outputs
    // if inputs changed, so getters always see the current solution.
    #[inline]
    fn refresh(&mut self) -> Result<(), String> {
        if self.core.rebuild {
            self.build()?;
        }
        if self.core.recalculate {
            // The model writes the outputs in place; if it fails,
            // `recalculate` stays set, so no getter in Step Mode ever sees a
            // failed step's outputs, and `failed` makes the getters after
            // fmi3Terminate refuse them too.
            self.core.failed = true;
            self.calculate()?;
            self.core.failed = false;
            self.core.recalculate = false;
            self.core.uncommitted = true;
        }
        Ok(())
    }

    // Commits the calculation behind the current outputs, once: after
    // fmi3ExitInitializationMode the first doStep has nothing new.
    fn commit(&mut self) -> Result<(), String> {
        if self.core.uncommitted {
            let model = self.core.model.as_mut().ok_or("model not built")?;
            model.commit()?;
            self.core.uncommitted = false;
        }
        Ok(())
    }

    // Out of line: the model is built once, and inlined its construction
    // made the frame of every getter and doStep large.
    #[cold]
    #[inline(never)]
    fn build(&mut self) -> Result<(), String> {
        let model = M::build(&self.core.values, self.resources.as_deref())?;
        self.core.model = Some(model);
        self.core.rebuild = false;
        self.core.recalculate = true;
        Ok(())
    }

    fn calculate(&mut self) -> Result<(), String> {
        let model = self.core.model.as_mut().ok_or("model not built")?;
        // The model may read the time it solves for.
        self.core.values.set_f64(0, self.core.time);
        self.core.values.take_non_finite();
        let point = crate::Point {
            dt: self.core.pending_dt,
            elapsed: self.core.time - self.core.start_time,
            input_age: (self.core.time - self.core.inputs_time).max(0.0),
        };
        model.calculate(&mut self.core.values, point)?;
        // Finite inputs can still overflow (say 1e300 m/s²): refuse the
        // step rather than hand out NaN or infinity. Models write outputs
        // only through set_f64, which notes the first non-finite one.
        if let Some(vr) = self.core.values.take_non_finite() {
            return Err(format!(
                "the step gives {} = {}: the inputs are out of any physical range",
                M::VARIABLES[vr as usize].name,
                self.core.values.f64(vr)
            ));
        }
        Ok(())
    }

    fn variable(&self, vr: ValueReference, kind: Kind) -> Result<&'static crate::Variable, String> {
        let v = M::VARIABLES
            .get(vr as usize)
            .ok_or_else(|| format!("unknown value reference {vr}"))?;
        if v.kind.api() != kind {
            return Err(format!(
                "value reference {vr} ({}) is {:?}, not {kind:?}",
                v.name, v.kind
            ));
        }
        Ok(v)
    }

    fn prepare_get(&mut self, vrs: &[ValueReference], kind: Kind) -> Result<(), String> {
        let code = kind.api_code();
        for &vr in vrs {
            if self.api_codes.get(vr as usize) != Some(&code) {
                self.variable(vr, kind)?;
            }
        }
        if self.core.mode != Mode::Terminated {
            self.refresh()?;
        } else if self.core.failed {
            return Err("the last calculation failed: there are no outputs to read".into());
        }
        Ok(())
    }

    // Sets all or nothing: every value is checked, and the parameters
    // validated, before the instance changes. Only a parameter change
    // copies the values (to validate them before they are kept).
    fn set<T: Copy>(
        &mut self,
        vrs: &[ValueReference],
        new: &[T],
        kind: Kind,
        wrap: impl Fn(T) -> Value,
    ) -> Result<(), String> {
        // The common case, finite Float64 inputs, is checked from the
        // per-instance table; anything else takes the full check below.
        let plain_input = |(&vr, &value): (&ValueReference, &T)| {
            self.float_inputs.get(vr as usize) == Some(&true)
                && matches!(wrap(value), Value::F64(x) if x.is_finite())
        };
        if vrs.iter().zip(new).all(plain_input) {
            for (&vr, &value) in vrs.iter().zip(new) {
                if let Value::F64(x) = wrap(value) {
                    self.core.values.set_f64(vr, x);
                }
            }
            if !vrs.is_empty() {
                self.core.recalculate = true;
                self.core.inputs_time = self.core.time;
            }
            return Ok(());
        }
        let (mut params, mut inputs) = (false, false);
        for (&vr, &value) in vrs.iter().zip(new) {
            let v = self.variable(vr, kind)?;
            match v.causality {
                Causality::Independent => return Err(format!("{} cannot be set", v.name)),
                Causality::Output => {
                    return Err(format!("{} is an output and cannot be set", v.name))
                }
                Causality::Parameter if self.core.mode == Mode::Step => {
                    return Err(format!(
                        "{} is a fixed parameter: it cannot be set in Step Mode",
                        v.name
                    ))
                }
                Causality::Parameter => params = true,
                Causality::Input => inputs = true,
            }
            match (wrap(value), v.kind) {
                (Value::F64(x), _) if !x.is_finite() => {
                    return Err(format!("{} = {x} is not finite", v.name));
                }
                (Value::I64(x), Kind::Enumeration(ty))
                    if !ty.items.iter().any(|(_, item, _)| *item == x) =>
                {
                    return Err(format!(
                        "{} = {x} is not one of its items {}",
                        v.name,
                        ty.listing()
                    ));
                }
                _ => {}
            }
        }
        let apply = |values: &mut Values| {
            for (&vr, &value) in vrs.iter().zip(new) {
                values.put(vr, wrap(value));
            }
        };
        if params {
            let mut values = self.core.values.clone();
            apply(&mut values);
            M::validate(&values)?;
            self.core.values = values;
        } else {
            apply(&mut self.core.values);
        }
        self.core.rebuild |= params;
        self.core.recalculate |= params || inputs;
        if inputs {
            self.core.inputs_time = self.core.time;
        }
        Ok(())
    }
}

/// The live instance of `M` behind `ptr`, or `None`.
///
/// # Safety
/// `ptr` must be NULL or point to memory at least as large as an
/// `Instance<M>` header that is readable (by the FMI contract: a pointer
/// that our fmi3Instantiate* returned and fmi3FreeInstance has not freed).
/// The magic word, read before any reference to the instance is formed,
/// refuses NULL, the instances of our other FMUs, and freed instances whose
/// memory still holds the cleared word; it cannot make reading memory that
/// was returned to the allocator defined.
#[inline(always)]
pub unsafe fn live<'a, M: Model>(ptr: *mut c_void) -> Option<&'a mut Instance<M>> {
    if ptr.is_null() {
        return None;
    }
    let inst = ptr as *mut Instance<M>;
    // SAFETY: non-NULL and readable for a header by the contract above;
    // `magic` is the first field of the repr(C) struct, read without
    // forming a reference.
    let magic_word = unsafe { std::ptr::addr_of!((*inst).magic).read() };
    if magic_word != magic::<M>() {
        return None;
    }
    // SAFETY: the magic word says this is a live instance of `M`, which
    // only our Box::into_raw made; the importer calls it from one thread
    // at a time (FMI contract), so this is the only reference.
    Some(unsafe { &mut *inst })
}

/// Runs `body` on the instance if its mode is allowed (`None`, a handle
/// [`live`] refused, is fmi3Error without a log line: there is no logger to
/// use). Any error or panic becomes fmi3Error with one log line; a panic
/// also poisons the instance (see [`Mode::Poisoned`]).
#[inline(always)]
pub fn run<M: Model>(
    inst: Option<&mut Instance<M>>,
    function: &str,
    allowed: &[Mode],
    body: impl FnOnce(&mut Instance<M>) -> Result<Status, String>,
) -> Status {
    let Some(inst) = inst else {
        return ffi::ERROR;
    };
    if !allowed.contains(&inst.core.mode) {
        inst.log(
            ffi::ERROR,
            &format!("{function}: not allowed in {:?} mode", inst.core.mode),
        );
        return ffi::ERROR;
    }
    let result = catch_unwind(AssertUnwindSafe(|| body(inst)));
    match result {
        Ok(Ok(status)) => status,
        Ok(Err(message)) => {
            inst.log(ffi::ERROR, &format!("{function}: {message}"));
            ffi::ERROR
        }
        Err(_) => {
            inst.core.mode = Mode::Poisoned;
            inst.log(
                ffi::ERROR,
                &format!(
                    "{function}: internal error (panic); the instance is poisoned: only \
                     fmi3Reset, fmi3SetFMUState and fmi3FreeInstance are allowed"
                ),
            );
            ffi::ERROR
        }
    }
}

/// Borrows a C array; NULL is allowed only for an empty one.
///
/// # Safety
/// `ptr` must point to `n` valid elements, as the FMI contract requires.
#[inline]
unsafe fn slice<'a, T>(ptr: *const T, n: usize, what: &str) -> Result<&'a [T], String> {
    if n == 0 {
        return Ok(&[]);
    }
    if ptr.is_null() {
        return Err(is_null(what));
    }
    // SAFETY: non-NULL and, by the caller's contract, n elements long.
    Ok(unsafe { std::slice::from_raw_parts(ptr, n) })
}

/// Borrows a mutable C array; NULL is allowed only for an empty one.
///
/// # Safety
/// `ptr` must point to `n` writable elements.
#[inline]
unsafe fn slice_mut<'a, T>(ptr: *mut T, n: usize, what: &str) -> Result<&'a mut [T], String> {
    if n == 0 {
        return Ok(&mut []);
    }
    if ptr.is_null() {
        return Err(is_null(what));
    }
    // SAFETY: non-NULL and, by the caller's contract, n writable elements.
    Ok(unsafe { std::slice::from_raw_parts_mut(ptr, n) })
}

// The error messages are built out of line: inlined, their formatting
// made every call's frame larger and slower.
#[cold]
#[inline(never)]
fn is_null(what: &str) -> String {
    format!("{what} is NULL")
}

#[inline]
fn counts(nvr: usize, nv: usize) -> Result<(), String> {
    #[cold]
    #[inline(never)]
    fn mismatch(nvr: usize, nv: usize) -> String {
        format!(
            "nValues = {nv} does not match nValueReferences = {nvr} (all variables are scalars)"
        )
    }
    if nvr == nv {
        Ok(())
    } else {
        Err(mismatch(nvr, nv))
    }
}

/// fmi3InstantiateCoSimulation.
///
/// # Safety
/// String arguments must be NULL or NUL-terminated.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate<M: Model>(
    name: *const c_char,
    token: *const c_char,
    resource_path: *const c_char,
    logging_on: bool,
    env: InstanceEnvironment,
    logger: LogMessageCallback,
) -> *mut c_void {
    let made = catch_unwind(AssertUnwindSafe(|| {
        let inst = Instance::<M>::new(env, logger, logging_on);
        let fail = |msg: &str| {
            inst.log(ffi::ERROR, &format!("fmi3InstantiateCoSimulation: {msg}"));
            std::ptr::null_mut()
        };
        if name.is_null() {
            return fail("instanceName is NULL");
        }
        if token.is_null() {
            return fail("instantiationToken is NULL");
        }
        // SAFETY: non-NULL, NUL-terminated by the FMI contract.
        let token = unsafe { CStr::from_ptr(token) };
        if token.to_bytes() != M::INFO.token.as_bytes() {
            return fail(&format!(
                "instantiationToken {:?} is not this FMU's {:?}",
                token.to_string_lossy(),
                M::INFO.token
            ));
        }
        let mut inst = inst;
        if !resource_path.is_null() {
            // SAFETY: non-NULL, NUL-terminated by the FMI contract.
            let path = unsafe { CStr::from_ptr(resource_path) }.to_string_lossy();
            let path = path.strip_prefix("file://").unwrap_or(&path).to_string();
            inst.resources = Some(PathBuf::from(path));
        }
        Box::into_raw(Box::new(inst)) as *mut c_void
    }));
    made.unwrap_or(std::ptr::null_mut())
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
    run::<M>(inst, function, ALL, |_| Err(why.to_string()))
}

/// fmi3SetDebugLogging.
///
/// # Safety
/// `ptr` as [`live`] requires.
/// `categories` must hold `n` NUL-terminated strings.
pub unsafe fn set_debug_logging<M: Model>(
    ptr: *mut c_void,
    on: bool,
    n: usize,
    categories: *const *const c_char,
) -> Status {
    // SAFETY: the handle is as `live` requires, by this function's contract.
    let inst = unsafe { live::<M>(ptr) };
    run::<M>(inst, "fmi3SetDebugLogging", ALL, |inst| {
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
    _tolerance_defined: bool,
    _tolerance: f64,
    start_time: f64,
    stop_time_defined: bool,
    stop_time: f64,
) -> Status {
    // SAFETY: the handle is as `live` requires, by this function's contract.
    let inst = unsafe { live::<M>(ptr) };
    run::<M>(
        inst,
        "fmi3EnterInitializationMode",
        &[Mode::Instantiated],
        |inst| {
            if !start_time.is_finite() {
                return Err(format!("startTime = {start_time} is not finite"));
            }
            if stop_time_defined && !(stop_time.is_finite() && stop_time >= start_time) {
                return Err(format!(
                    "stopTime = {stop_time} is not finite and >= startTime"
                ));
            }
            inst.core.time = start_time;
            inst.core.start_time = start_time;
            inst.core.stop_time = stop_time_defined.then_some(stop_time);
            inst.core.pending_dt = None;
            inst.core.inputs_time = start_time;
            inst.core.mode = Mode::Initialization;
            Ok(ffi::OK)
        },
    )
}

/// fmi3ExitInitializationMode: the static equilibrium becomes the committed state.
///
/// # Safety
/// `ptr` as [`live`] requires.
pub unsafe fn exit_initialization_mode<M: Model>(ptr: *mut c_void) -> Status {
    // SAFETY: the handle is as `live` requires, by this function's contract.
    let inst = unsafe { live::<M>(ptr) };
    run::<M>(
        inst,
        "fmi3ExitInitializationMode",
        &[Mode::Initialization],
        |inst| {
            inst.refresh()?;
            inst.commit()?;
            inst.core.mode = Mode::Step;
            Ok(ffi::OK)
        },
    )
}

/// fmi3Terminate.
///
/// # Safety
/// `ptr` as [`live`] requires.
pub unsafe fn terminate<M: Model>(ptr: *mut c_void) -> Status {
    // SAFETY: the handle is as `live` requires, by this function's contract.
    let inst = unsafe { live::<M>(ptr) };
    run::<M>(
        inst,
        "fmi3Terminate",
        &[Mode::Initialization, Mode::Step],
        |inst| {
            inst.core.mode = Mode::Terminated;
            Ok(ffi::OK)
        },
    )
}

/// fmi3Reset: back to Instantiated with every start value.
///
/// # Safety
/// `ptr` as [`live`] requires.
pub unsafe fn reset<M: Model>(ptr: *mut c_void) -> Status {
    // SAFETY: the handle is as `live` requires, by this function's contract.
    let inst = unsafe { live::<M>(ptr) };
    run::<M>(inst, "fmi3Reset", RECOVERY, |inst| {
        let fresh = Instance::<M>::new(inst.env, inst.logger, inst.logging_on);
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
    current: f64,
    h: f64,
    event_handling_needed: *mut bool,
    terminate_simulation: *mut bool,
    early_return: *mut bool,
    last_successful_time: *mut f64,
) -> Status {
    // SAFETY: the handle is as `live` requires, by this function's contract.
    let inst = unsafe { live::<M>(ptr) };
    run::<M>(inst, "fmi3DoStep", &[Mode::Step], |inst| {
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
        inst.core.pending_dt = Some(h);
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

/// fmi3GetFloat64, fmi3GetInt32, fmi3GetInt64, fmi3GetUInt64 in one body.
///
/// # Safety
/// `ptr` as [`live`] requires.
/// `vrs` and `out` must hold `nvr` and `nv` elements.
#[allow(clippy::too_many_arguments)]
pub unsafe fn get_scalars<M: Model, T: Scalar>(
    ptr: *mut c_void,
    function: &str,
    vrs: *const ValueReference,
    nvr: usize,
    out: *mut T,
    nv: usize,
) -> Status {
    // SAFETY: the handle is as `live` requires, by this function's contract.
    let inst = unsafe { live::<M>(ptr) };
    run::<M>(inst, function, GETTABLE, |inst| {
        counts(nvr, nv)?;
        // SAFETY: lengths by the FMI contract.
        let vrs = unsafe { slice(vrs, nvr, "valueReferences")? };
        // SAFETY: as above.
        let out = unsafe { slice_mut(out, nv, "values")? };
        inst.prepare_get(vrs, T::KIND)?;
        for (o, &vr) in out.iter_mut().zip(vrs) {
            *o = T::read(&inst.core.values, vr).ok_or("stored value of another type")?;
        }
        Ok(ffi::OK)
    })
}

/// fmi3SetFloat64, fmi3SetInt32, fmi3SetInt64, fmi3SetUInt64 in one body.
///
/// # Safety
/// `ptr` as [`live`] requires.
/// `vrs` and `values` must hold `nvr` and `nv` elements.
#[allow(clippy::too_many_arguments)]
pub unsafe fn set_scalars<M: Model, T: Scalar>(
    ptr: *mut c_void,
    function: &str,
    vrs: *const ValueReference,
    nvr: usize,
    values: *const T,
    nv: usize,
) -> Status {
    // SAFETY: the handle is as `live` requires, by this function's contract.
    let inst = unsafe { live::<M>(ptr) };
    run::<M>(inst, function, SETTABLE, |inst| {
        counts(nvr, nv)?;
        // SAFETY: lengths by the FMI contract.
        let vrs = unsafe { slice(vrs, nvr, "valueReferences")? };
        // SAFETY: as above.
        let values = unsafe { slice(values, nv, "values")? };
        inst.set(vrs, values, T::KIND, T::wrap)?;
        Ok(ffi::OK)
    })
}

/// fmi3GetDirectionalDerivative: sensitivity = ∂unknowns/∂knowns · seed
/// for the current step, as the outputs would be once the knowns are set
/// (so also right after a step, while the inputs are held). Knowns must be
/// among [`Model::AFFINE_INPUTS`], unknowns Float64 outputs.
///
/// # Safety
/// `ptr` as [`live`] requires.
/// Each array must hold as many elements as its count says.
#[allow(clippy::too_many_arguments)]
pub unsafe fn directional_derivative<M: Model>(
    ptr: *mut c_void,
    unknowns: *const ValueReference,
    nu: usize,
    knowns: *const ValueReference,
    nk: usize,
    seed: *const f64,
    ns: usize,
    sensitivity: *mut f64,
    nsens: usize,
) -> Status {
    let modes = &[Mode::Initialization, Mode::Step];
    // SAFETY: the handle is as `live` requires, by this function's contract.
    let inst = unsafe { live::<M>(ptr) };
    run::<M>(inst, "fmi3GetDirectionalDerivative", modes, |inst| {
        if ns != nk || nsens != nu {
            return Err(format!(
                "nSeed = {ns} must equal nKnowns = {nk} and nSensitivity = {nsens} nUnknowns = {nu}"
            ));
        }
        // SAFETY: lengths by the FMI contract.
        let unknowns = unsafe { slice(unknowns, nu, "unknowns")? };
        // SAFETY: as above.
        let knowns = unsafe { slice(knowns, nk, "knowns")? };
        // SAFETY: as above.
        let seed = unsafe { slice(seed, ns, "seed")? };
        // SAFETY: as above.
        let out = unsafe { slice_mut(sensitivity, nsens, "sensitivity")? };
        inst.directional_derivative(unknowns, knowns, seed, out)?;
        Ok(ffi::OK)
    })
}

impl<M: Model> Instance<M> {
    fn directional_derivative(
        &mut self,
        unknowns: &[ValueReference],
        knowns: &[ValueReference],
        seed: &[f64],
        out: &mut [f64],
    ) -> Result<(), String> {
        let mut scale = f64::INFINITY;
        for (&vr, &s) in knowns.iter().zip(seed) {
            let &(_, nominal) =
                M::AFFINE_INPUTS
                    .iter()
                    .find(|(input, _)| *input == vr)
                    .ok_or_else(|| {
                        let names: Vec<_> = M::AFFINE_INPUTS
                            .iter()
                            .map(|(v, _)| M::VARIABLES[*v as usize].name)
                            .collect();
                        format!(
                        "value reference {vr} is not a known this FMU gives derivatives for ({})",
                        if names.is_empty() { "none".to_string() } else { names.join(", ") }
                    )
                    })?;
            if !s.is_finite() {
                return Err(format!("seed {s} is not finite"));
            }
            if s != 0.0 {
                scale = scale.min(nominal / s.abs());
            }
        }
        for &vr in unknowns {
            let v = self.variable(vr, Kind::Float64)?;
            if v.causality != Causality::Output {
                return Err(format!("{} is not an output", v.name));
            }
        }
        if scale == f64::INFINITY {
            out.fill(0.0);
            return Ok(());
        }
        if self.core.rebuild {
            self.build()?;
        }
        // Both evaluations as if the master had just set the knowns; the
        // instance's own values and trial come back by recalculation.
        let kept = self.core.values.clone();
        let inputs_time = self.core.inputs_time;
        self.core.inputs_time = self.core.time;
        let result = (|| {
            self.calculate()?;
            let base: Vec<f64> = unknowns
                .iter()
                .map(|&vr| self.core.values.f64(vr))
                .collect();
            for (&vr, &s) in knowns.iter().zip(seed) {
                self.core.values.set_f64(vr, kept.f64(vr) + scale * s);
            }
            self.calculate()?;
            for ((o, &vr), b) in out.iter_mut().zip(unknowns).zip(&base) {
                *o = (self.core.values.f64(vr) - b) / scale;
                if !o.is_finite() {
                    return Err(format!(
                        "the sensitivity of {} overflows for this seed",
                        M::VARIABLES[vr as usize].name
                    ));
                }
            }
            Ok(())
        })();
        self.core.values = kept;
        self.core.inputs_time = inputs_time;
        self.core.recalculate = true;
        result
    }
}

/// fmi3GetString. The pointers stay valid until the next call on the instance.
///
/// # Safety
/// `ptr` as [`live`] requires.
/// `vrs` and `out` must hold `nvr` and `nv` elements.
pub unsafe fn get_strings<M: Model>(
    ptr: *mut c_void,
    vrs: *const ValueReference,
    nvr: usize,
    out: *mut *const c_char,
    nv: usize,
) -> Status {
    // SAFETY: the handle is as `live` requires, by this function's contract.
    let inst = unsafe { live::<M>(ptr) };
    run::<M>(inst, "fmi3GetString", GETTABLE, |inst| {
        counts(nvr, nv)?;
        // SAFETY: lengths by the FMI contract.
        let vrs = unsafe { slice(vrs, nvr, "valueReferences")? };
        // SAFETY: as above.
        let out = unsafe { slice_mut(out, nv, "values")? };
        inst.prepare_get(vrs, Kind::String)?;
        for (o, &vr) in out.iter_mut().zip(vrs) {
            *o = inst
                .core
                .values
                .c_str(vr)
                .ok_or("stored value of another type")?
                .as_ptr();
        }
        Ok(ffi::OK)
    })
}

/// fmi3SetString.
///
/// # Safety
/// `ptr` as [`live`] requires.
/// `vrs` and `values` must hold `nvr` and `nv` elements, each string NUL-terminated.
pub unsafe fn set_strings<M: Model>(
    ptr: *mut c_void,
    vrs: *const ValueReference,
    nvr: usize,
    values: *const *const c_char,
    nv: usize,
) -> Status {
    // SAFETY: the handle is as `live` requires, by this function's contract.
    let inst = unsafe { live::<M>(ptr) };
    run::<M>(inst, "fmi3SetString", SETTABLE, |inst| {
        counts(nvr, nv)?;
        // SAFETY: lengths by the FMI contract.
        let vrs = unsafe { slice(vrs, nvr, "valueReferences")? };
        // SAFETY: as above.
        let values = unsafe { slice(values, nv, "values")? };
        if values.iter().any(|s| s.is_null()) {
            return Err("a string value is NULL".into());
        }
        // SAFETY: each non-NULL and NUL-terminated by the FMI contract.
        inst.set(vrs, values, Kind::String, |s| {
            Value::Str(unsafe { CStr::from_ptr(s) }.to_owned())
        })?;
        Ok(ffi::OK)
    })
}

/// Getters and setters of types this FMU has no variable of: an empty
/// call succeeds, any value reference is refused.
///
/// # Safety
/// `ptr` as [`live`] requires.
pub unsafe fn no_variables_of_type<M: Model>(
    ptr: *mut c_void,
    function: &str,
    nvr: usize,
    getter: bool,
) -> Status {
    let modes = if getter { GETTABLE } else { SETTABLE };
    // SAFETY: the handle is as `live` requires, by this function's contract.
    let inst = unsafe { live::<M>(ptr) };
    run::<M>(inst, function, modes, |_| {
        if nvr == 0 {
            Ok(ffi::OK)
        } else {
            Err("this FMU has no variable of this type".into())
        }
    })
}

impl<M: Model> Instance<M> {
    fn snapshot(&self) -> Snapshot<M> {
        Snapshot {
            magic: snapshot_magic::<M>(),
            core: self.core.clone(),
        }
    }

    fn restore(&mut self, s: &Snapshot<M>) {
        self.core = s.core.clone();
    }
}

/// Borrows the snapshot behind an fmi3FMUState handle.
///
/// # Safety
/// A non-NULL handle must come from this FMU's fmi3GetFMUState or
/// fmi3DeserializeFMUState and not be freed (FMI contract); the magic word
/// rejects freed and foreign handles that still map memory.
unsafe fn snapshot_ref<'a, M: Model>(state: *mut c_void) -> Result<&'a Snapshot<M>, String> {
    if state.is_null() {
        return Err("FMUState is NULL".into());
    }
    let s = state as *const Snapshot<M>;
    // SAFETY: see the function's contract; `magic` is the first field of
    // the repr(C) struct, read raw before any reference exists.
    let magic_word = unsafe { std::ptr::addr_of!((*s).magic).read() };
    if magic_word != snapshot_magic::<M>() {
        return Err("FMUState is not a state of this FMU (or was freed)".into());
    }
    // SAFETY: the magic word says it is a live snapshot of `M`.
    Ok(unsafe { &*s })
}

/// Stores `snapshot` in `*slot`, reusing the snapshot already there.
///
/// # Safety
/// `slot` must be writable; `*slot` NULL or a live handle of this FMU.
unsafe fn store<M: Model>(slot: *mut *mut c_void, snapshot: Snapshot<M>) -> Result<(), String> {
    // SAFETY: slot checked non-NULL by the callers, writable by contract.
    let current = unsafe { *slot };
    if current.is_null() {
        // SAFETY: as above.
        unsafe { *slot = Box::into_raw(Box::new(snapshot)) as *mut c_void };
    } else {
        // SAFETY: a live handle of ours (checked by snapshot_ref).
        unsafe { snapshot_ref::<M>(current)? };
        // SAFETY: checked live above; overwritten in place as FMI allows.
        unsafe { *(current as *mut Snapshot<M>) = snapshot };
    }
    Ok(())
}

/// fmi3GetFMUState: a new state, or the one in `*state` overwritten.
///
/// # Safety
/// `ptr` as [`live`] requires.
/// `state` must be NULL or writable.
pub unsafe fn get_fmu_state<M: Model>(ptr: *mut c_void, state: *mut *mut c_void) -> Status {
    // SAFETY: the handle is as `live` requires, by this function's contract.
    let inst = unsafe { live::<M>(ptr) };
    run::<M>(inst, "fmi3GetFMUState", ALL, |inst| {
        if state.is_null() {
            return Err("FMUState is NULL".into());
        }
        // SAFETY: non-NULL, writable by contract.
        unsafe { store::<M>(state, inst.snapshot())? };
        Ok(ffi::OK)
    })
}

/// fmi3SetFMUState: the instance continues exactly from the state.
///
/// # Safety
/// `ptr` as [`live`] requires.
/// `state` must be a live handle of this FMU or NULL.
pub unsafe fn set_fmu_state<M: Model>(ptr: *mut c_void, state: *mut c_void) -> Status {
    // SAFETY: the handle is as `live` requires, by this function's contract.
    let inst = unsafe { live::<M>(ptr) };
    run::<M>(inst, "fmi3SetFMUState", RECOVERY, |inst| {
        // SAFETY: see snapshot_ref.
        let s = unsafe { snapshot_ref::<M>(state)? };
        inst.restore(s);
        Ok(ffi::OK)
    })
}

/// fmi3FreeFMUState: frees `*state` and sets it to NULL (NULL is a no-op).
///
/// # Safety
/// `ptr` as [`live`] requires.
/// `state` must be NULL or writable.
pub unsafe fn free_fmu_state<M: Model>(ptr: *mut c_void, state: *mut *mut c_void) -> Status {
    // SAFETY: the handle is as `live` requires, by this function's contract.
    let inst = unsafe { live::<M>(ptr) };
    run::<M>(inst, "fmi3FreeFMUState", RECOVERY, |_| {
        if state.is_null() {
            return Err("FMUState is NULL".into());
        }
        // SAFETY: non-NULL, writable by contract.
        let current = unsafe { *state };
        if current.is_null() {
            return Ok(ffi::OK);
        }
        // SAFETY: checked live; it came from Box::into_raw in `store`.
        unsafe {
            snapshot_ref::<M>(current)?;
            let mut boxed = Box::from_raw(current as *mut Snapshot<M>);
            boxed.magic = 0;
            drop(boxed);
            *state = std::ptr::null_mut();
        }
        Ok(ffi::OK)
    })
}

/// fmi3SerializedFMUStateSize.
///
/// # Safety
/// `ptr` as [`live`] requires.
/// `state` a live handle of this FMU; `size` writable.
pub unsafe fn serialized_size<M: Model>(
    ptr: *mut c_void,
    state: *mut c_void,
    size: *mut usize,
) -> Status {
    // SAFETY: the handle is as `live` requires, by this function's contract.
    let inst = unsafe { live::<M>(ptr) };
    run::<M>(inst, "fmi3SerializedFMUStateSize", ALL, |_| {
        if size.is_null() {
            return Err("size is NULL".into());
        }
        // SAFETY: see snapshot_ref.
        let s = unsafe { snapshot_ref::<M>(state)? };
        // SAFETY: non-NULL, writable by contract.
        unsafe { *size = s.to_bytes().len() };
        Ok(ffi::OK)
    })
}

/// fmi3SerializeFMUState.
///
/// # Safety
/// `ptr` as [`live`] requires.
/// `state` a live handle of this FMU; `bytes` writable for `size` bytes.
pub unsafe fn serialize<M: Model>(
    ptr: *mut c_void,
    state: *mut c_void,
    bytes: *mut u8,
    size: usize,
) -> Status {
    // SAFETY: the handle is as `live` requires, by this function's contract.
    let inst = unsafe { live::<M>(ptr) };
    run::<M>(inst, "fmi3SerializeFMUState", ALL, |_| {
        // SAFETY: see snapshot_ref.
        let s = unsafe { snapshot_ref::<M>(state)? };
        let data = s.to_bytes();
        if size < data.len() {
            return Err(format!(
                "size = {size} is smaller than the serialized state ({} bytes, see fmi3SerializedFMUStateSize)",
                data.len()
            ));
        }
        // SAFETY: size bytes writable by contract, checked non-NULL by slice_mut.
        let out = unsafe { slice_mut(bytes, data.len(), "serializedState")? };
        out.copy_from_slice(&data);
        Ok(ffi::OK)
    })
}

/// fmi3DeserializeFMUState: a new (or overwritten) state from bytes.
///
/// # Safety
/// `ptr` as [`live`] requires.
/// `bytes` readable for `size` bytes; `state` NULL or writable.
pub unsafe fn deserialize<M: Model>(
    ptr: *mut c_void,
    bytes: *const u8,
    size: usize,
    state: *mut *mut c_void,
) -> Status {
    // SAFETY: the handle is as `live` requires, by this function's contract.
    let inst = unsafe { live::<M>(ptr) };
    run::<M>(inst, "fmi3DeserializeFMUState", ALL, |inst| {
        if state.is_null() {
            return Err("FMUState is NULL".into());
        }
        // SAFETY: size bytes readable by contract.
        let data = unsafe { slice(bytes, size, "serializedState")? };
        let snapshot = Snapshot::<M>::from_bytes(data, inst.resources.as_deref())?;
        // SAFETY: non-NULL, writable by contract.
        unsafe { store::<M>(state, snapshot)? };
        Ok(ffi::OK)
    })
}
