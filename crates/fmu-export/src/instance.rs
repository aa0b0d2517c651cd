//! The instance, its state machine and the generic bodies of the exported
//! functions. Every body runs through [`enter`]: NULL and identity check,
//! state check, `catch_unwind`, and an fmi3Error with one log line on any
//! failure. The `export_fmu!` macro only forwards the C symbols here.

use std::ffi::{c_char, c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;

use crate::ffi::{self, InstanceEnvironment, LogMessageCallback, Status, ValueReference};
use crate::state::{snapshot_magic, Snapshot};
use crate::variables::{Causality, Kind, Scalar, Value, Values};
use crate::{Model, LOG_CATEGORIES};

// Marks a live instance of the FMU `M`: a freed pointer, or one of another
// FMU, fails the check instead of being used (as far as reading one word allows).
fn magic<M: Model>() -> u64 {
    // Evaluated at compile time: hashing the token on every call cost
    // about 20 ns of each FMI call.
    const { 0x4452_4956_4542_5933 ^ crate::identity(M::INFO.token) }
}

/// The FMI 3 Co-Simulation states this layer implements.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// After fmi3InstantiateCoSimulation.
    Instantiated,
    /// Between Enter and ExitInitializationMode.
    Initialization,
    /// Step Mode.
    Step,
    /// After fmi3Terminate.
    Terminated,
}

const ALL: &[Mode] = &[
    Mode::Instantiated,
    Mode::Initialization,
    Mode::Step,
    Mode::Terminated,
];
const GETTABLE: &[Mode] = &[Mode::Initialization, Mode::Step, Mode::Terminated];
const SETTABLE: &[Mode] = &[Mode::Instantiated, Mode::Initialization, Mode::Step];

/// One FMU instance.
pub struct Instance<M: Model> {
    magic: u64,
    env: InstanceEnvironment,
    logger: LogMessageCallback,
    logging_on: bool,
    resources: Option<PathBuf>,
    mode: Mode,
    values: Values,
    model: Option<M>,
    // Parameters changed since the model was built / inputs since the
    // outputs were calculated.
    rebuild: bool,
    recalculate: bool,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    // Size of the step that ends at `time`; None before the first step.
    pending_dt: Option<f64>,
    // The time at which the master last set an input: before `time`, the
    // inputs are held from an earlier point (after a doStep).
    inputs_time: f64,
    // The last calculation failed: the stored outputs are not a solution
    // (getters after fmi3Terminate, which read them as stored, refuse).
    failed: bool,
    // Per value reference: the API kind code and whether it is a Float64
    // input, so the checks of a get or set of inputs and outputs need not
    // read the variable table.
    api_codes: Box<[u8]>,
    float_inputs: Box<[bool]>,
}

impl<M: Model> Instance<M> {
    fn new(env: InstanceEnvironment, logger: LogMessageCallback, logging_on: bool) -> Self {
        Self {
            magic: magic::<M>(),
            env,
            logger,
            logging_on,
            resources: None,
            mode: Mode::Instantiated,
            values: Values::from_table(M::VARIABLES),
            model: None,
            rebuild: true,
            recalculate: true,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            pending_dt: None,
            inputs_time: 0.0,
            failed: false,
            api_codes: M::VARIABLES.iter().map(|v| v.kind.api_code()).collect(),
            float_inputs: M::VARIABLES
                .iter()
                .map(|v| v.kind == Kind::Float64 && v.causality == Causality::Input)
                .collect(),
        }
    }

    /// The state the instance is in.
    pub fn mode(&self) -> Mode {
        self.mode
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
        if self.rebuild {
            self.build()?;
        }
        if self.recalculate {
            // The model writes the outputs in place; if it fails,
            // `recalculate` stays set, so no getter in Step Mode ever sees a
            // failed step's outputs, and `failed` makes the getters after
            // fmi3Terminate refuse them too.
            self.failed = true;
            self.calculate()?;
            self.failed = false;
            self.recalculate = false;
        }
        Ok(())
    }

    // Out of line: the model is built once, and inlined its construction
    // made the frame of every getter and doStep large.
    #[cold]
    #[inline(never)]
    fn build(&mut self) -> Result<(), String> {
        let model = M::build(&self.values, self.resources.as_deref())?;
        self.model = Some(model);
        self.rebuild = false;
        self.recalculate = true;
        Ok(())
    }

    fn calculate(&mut self) -> Result<(), String> {
        let model = self.model.as_mut().ok_or("model not built")?;
        // The model may read the time it solves for.
        self.values.set_f64(0, self.time);
        self.values.take_non_finite();
        let point = crate::Point {
            dt: self.pending_dt,
            elapsed: self.time - self.start_time,
            input_age: (self.time - self.inputs_time).max(0.0),
        };
        model.calculate(&mut self.values, point)?;
        // Finite inputs can still overflow (say 1e300 m/s²): refuse the
        // step rather than hand out NaN or infinity. Models write outputs
        // only through set_f64, which notes the first non-finite one.
        if let Some(vr) = self.values.take_non_finite() {
            return Err(format!(
                "the step gives {} = {}: the inputs are out of any physical range",
                M::VARIABLES[vr as usize].name,
                self.values.f64(vr)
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
        if self.mode != Mode::Terminated {
            self.refresh()?;
        } else if self.failed {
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
                    self.values.set_f64(vr, x);
                }
            }
            if !vrs.is_empty() {
                self.recalculate = true;
                self.inputs_time = self.time;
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
                Causality::Parameter if self.mode == Mode::Step => {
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
            let mut values = self.values.clone();
            apply(&mut values);
            M::validate(&values)?;
            self.values = values;
        } else {
            apply(&mut self.values);
        }
        self.rebuild |= params;
        self.recalculate |= params || inputs;
        if inputs {
            self.inputs_time = self.time;
        }
        Ok(())
    }
}

/// Runs `body` on the live instance behind `ptr` if its mode is allowed.
/// Any error or panic becomes fmi3Error with one log line.
#[inline(always)]
pub fn enter<M: Model>(
    ptr: *mut c_void,
    function: &str,
    allowed: &[Mode],
    body: impl FnOnce(&mut Instance<M>) -> Result<Status, String>,
) -> Status {
    if ptr.is_null() {
        return ffi::ERROR;
    }
    let inst = ptr as *mut Instance<M>;
    // SAFETY: a non-NULL fmi3Instance is, by the FMI contract, a pointer
    // returned by our fmi3Instantiate* and not yet freed; the magic word
    // rejects freed instances and foreign pointers that still map memory.
    let inst = unsafe { &mut *inst };
    if inst.magic != magic::<M>() {
        return ffi::ERROR;
    }
    if !allowed.contains(&inst.mode) {
        inst.log(
            ffi::ERROR,
            &format!("{function}: not allowed in {:?} mode", inst.mode),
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
            inst.log(ffi::ERROR, &format!("{function}: internal error (panic)"));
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
pub fn free_instance<M: Model>(ptr: *mut c_void) {
    if ptr.is_null() {
        return;
    }
    let inst = ptr as *mut Instance<M>;
    // SAFETY: see `enter`; after the magic check the pointer is ours and
    // came from Box::into_raw, so Box::from_raw takes it back once.
    unsafe {
        if (*inst).magic != magic::<M>() {
            return;
        }
        (*inst).magic = 0;
        drop(Box::from_raw(inst));
    }
}

/// Logs and refuses a call this FMU does not support.
pub fn unsupported<M: Model>(ptr: *mut c_void, function: &str, why: &str) -> Status {
    enter::<M>(ptr, function, ALL, |_| Err(why.to_string()))
}

/// fmi3SetDebugLogging.
///
/// # Safety
/// `categories` must hold `n` NUL-terminated strings.
pub unsafe fn set_debug_logging<M: Model>(
    ptr: *mut c_void,
    on: bool,
    n: usize,
    categories: *const *const c_char,
) -> Status {
    enter::<M>(ptr, "fmi3SetDebugLogging", ALL, |inst| {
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
pub fn enter_initialization_mode<M: Model>(
    ptr: *mut c_void,
    _tolerance_defined: bool,
    _tolerance: f64,
    start_time: f64,
    stop_time_defined: bool,
    stop_time: f64,
) -> Status {
    enter::<M>(
        ptr,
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
            inst.time = start_time;
            inst.start_time = start_time;
            inst.stop_time = stop_time_defined.then_some(stop_time);
            inst.pending_dt = None;
            inst.inputs_time = start_time;
            inst.mode = Mode::Initialization;
            Ok(ffi::OK)
        },
    )
}

/// fmi3ExitInitializationMode: the static equilibrium becomes the committed state.
pub fn exit_initialization_mode<M: Model>(ptr: *mut c_void) -> Status {
    enter::<M>(
        ptr,
        "fmi3ExitInitializationMode",
        &[Mode::Initialization],
        |inst| {
            inst.refresh()?;
            inst.model.as_mut().ok_or("model not built")?.commit();
            inst.mode = Mode::Step;
            Ok(ffi::OK)
        },
    )
}

/// fmi3Terminate.
pub fn terminate<M: Model>(ptr: *mut c_void) -> Status {
    enter::<M>(
        ptr,
        "fmi3Terminate",
        &[Mode::Initialization, Mode::Step],
        |inst| {
            inst.mode = Mode::Terminated;
            Ok(ffi::OK)
        },
    )
}

/// fmi3Reset: back to Instantiated with every start value.
pub fn reset<M: Model>(ptr: *mut c_void) -> Status {
    enter::<M>(ptr, "fmi3Reset", ALL, |inst| {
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
    enter::<M>(ptr, "fmi3DoStep", &[Mode::Step], |inst| {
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
        let tol = 1e-9 * inst.time.abs().max(1.0);
        if !(current.is_finite() && (current - inst.time).abs() <= tol) {
            return Err(format!(
                "currentCommunicationPoint = {current} is not the current time {}",
                inst.time
            ));
        }
        if !(h.is_finite() && h > 0.0) {
            return Err(format!(
                "communicationStepSize = {h} must be finite and > 0"
            ));
        }
        if let Some(stop) = inst.stop_time {
            if current + h > stop + 1e-9 * stop.abs().max(1.0) {
                return Err(format!(
                    "step to {} passes the stop time {stop}",
                    current + h
                ));
            }
        }
        inst.refresh()?;
        inst.model.as_mut().ok_or("model not built")?.commit();
        inst.time = current + h;
        inst.pending_dt = Some(h);
        inst.recalculate = true;
        // SAFETY: all four checked non-NULL above; the importer owns them.
        unsafe {
            *event_handling_needed = false;
            *terminate_simulation = false;
            *early_return = false;
            *last_successful_time = inst.time;
        }
        Ok(ffi::OK)
    })
}

/// fmi3GetFloat64, fmi3GetInt32, fmi3GetInt64, fmi3GetUInt64 in one body.
///
/// # Safety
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
    enter::<M>(ptr, function, GETTABLE, |inst| {
        counts(nvr, nv)?;
        // SAFETY: lengths by the FMI contract.
        let vrs = unsafe { slice(vrs, nvr, "valueReferences")? };
        // SAFETY: as above.
        let out = unsafe { slice_mut(out, nv, "values")? };
        inst.prepare_get(vrs, T::KIND)?;
        for (o, &vr) in out.iter_mut().zip(vrs) {
            *o = T::read(&inst.values, vr).ok_or("stored value of another type")?;
        }
        Ok(ffi::OK)
    })
}

/// fmi3SetFloat64, fmi3SetInt32, fmi3SetInt64, fmi3SetUInt64 in one body.
///
/// # Safety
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
    enter::<M>(ptr, function, SETTABLE, |inst| {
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
    enter::<M>(ptr, "fmi3GetDirectionalDerivative", modes, |inst| {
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
        if self.rebuild {
            self.build()?;
        }
        // Both evaluations as if the master had just set the knowns; the
        // instance's own values and trial come back by recalculation.
        let kept = self.values.clone();
        let inputs_time = self.inputs_time;
        self.inputs_time = self.time;
        let result = (|| {
            self.calculate()?;
            let base: Vec<f64> = unknowns.iter().map(|&vr| self.values.f64(vr)).collect();
            for (&vr, &s) in knowns.iter().zip(seed) {
                self.values.set_f64(vr, kept.f64(vr) + scale * s);
            }
            self.calculate()?;
            for ((o, &vr), b) in out.iter_mut().zip(unknowns).zip(&base) {
                *o = (self.values.f64(vr) - b) / scale;
                if !o.is_finite() {
                    return Err(format!(
                        "the sensitivity of {} overflows for this seed",
                        M::VARIABLES[vr as usize].name
                    ));
                }
            }
            Ok(())
        })();
        self.values = kept;
        self.inputs_time = inputs_time;
        self.recalculate = true;
        result
    }
}

/// fmi3GetString. The pointers stay valid until the next call on the instance.
///
/// # Safety
/// `vrs` and `out` must hold `nvr` and `nv` elements.
pub unsafe fn get_strings<M: Model>(
    ptr: *mut c_void,
    vrs: *const ValueReference,
    nvr: usize,
    out: *mut *const c_char,
    nv: usize,
) -> Status {
    enter::<M>(ptr, "fmi3GetString", GETTABLE, |inst| {
        counts(nvr, nv)?;
        // SAFETY: lengths by the FMI contract.
        let vrs = unsafe { slice(vrs, nvr, "valueReferences")? };
        // SAFETY: as above.
        let out = unsafe { slice_mut(out, nv, "values")? };
        inst.prepare_get(vrs, Kind::String)?;
        for (o, &vr) in out.iter_mut().zip(vrs) {
            *o = inst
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
/// `vrs` and `values` must hold `nvr` and `nv` elements, each string NUL-terminated.
pub unsafe fn set_strings<M: Model>(
    ptr: *mut c_void,
    vrs: *const ValueReference,
    nvr: usize,
    values: *const *const c_char,
    nv: usize,
) -> Status {
    enter::<M>(ptr, "fmi3SetString", SETTABLE, |inst| {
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
pub fn no_variables_of_type<M: Model>(
    ptr: *mut c_void,
    function: &str,
    nvr: usize,
    getter: bool,
) -> Status {
    let modes = if getter { GETTABLE } else { SETTABLE };
    enter::<M>(ptr, function, modes, |_| {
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
            mode: self.mode,
            values: self.values.clone(),
            model: self.model.clone(),
            rebuild: self.rebuild,
            recalculate: self.recalculate,
            time: self.time,
            start_time: self.start_time,
            stop_time: self.stop_time,
            pending_dt: self.pending_dt,
            inputs_time: self.inputs_time,
            failed: self.failed,
        }
    }

    fn restore(&mut self, s: &Snapshot<M>) {
        self.mode = s.mode;
        self.values = s.values.clone();
        self.model = s.model.clone();
        self.rebuild = s.rebuild;
        self.recalculate = s.recalculate;
        self.time = s.time;
        self.start_time = s.start_time;
        self.stop_time = s.stop_time;
        self.pending_dt = s.pending_dt;
        self.inputs_time = s.inputs_time;
        self.failed = s.failed;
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
    // SAFETY: see the function's contract.
    let s = unsafe { &*(state as *const Snapshot<M>) };
    if s.magic != snapshot_magic::<M>() {
        return Err("FMUState is not a state of this FMU (or was freed)".into());
    }
    Ok(s)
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
/// `state` must be NULL or writable.
pub unsafe fn get_fmu_state<M: Model>(ptr: *mut c_void, state: *mut *mut c_void) -> Status {
    enter::<M>(ptr, "fmi3GetFMUState", ALL, |inst| {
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
/// `state` must be a live handle of this FMU or NULL.
pub unsafe fn set_fmu_state<M: Model>(ptr: *mut c_void, state: *mut c_void) -> Status {
    enter::<M>(ptr, "fmi3SetFMUState", ALL, |inst| {
        // SAFETY: see snapshot_ref.
        let s = unsafe { snapshot_ref::<M>(state)? };
        inst.restore(s);
        Ok(ffi::OK)
    })
}

/// fmi3FreeFMUState: frees `*state` and sets it to NULL (NULL is a no-op).
///
/// # Safety
/// `state` must be NULL or writable.
pub unsafe fn free_fmu_state<M: Model>(ptr: *mut c_void, state: *mut *mut c_void) -> Status {
    enter::<M>(ptr, "fmi3FreeFMUState", ALL, |_| {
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
/// `state` a live handle of this FMU; `size` writable.
pub unsafe fn serialized_size<M: Model>(
    ptr: *mut c_void,
    state: *mut c_void,
    size: *mut usize,
) -> Status {
    enter::<M>(ptr, "fmi3SerializedFMUStateSize", ALL, |_| {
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
/// `state` a live handle of this FMU; `bytes` writable for `size` bytes.
pub unsafe fn serialize<M: Model>(
    ptr: *mut c_void,
    state: *mut c_void,
    bytes: *mut u8,
    size: usize,
) -> Status {
    enter::<M>(ptr, "fmi3SerializeFMUState", ALL, |_| {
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
/// `bytes` readable for `size` bytes; `state` NULL or writable.
pub unsafe fn deserialize<M: Model>(
    ptr: *mut c_void,
    bytes: *const u8,
    size: usize,
    state: *mut *mut c_void,
) -> Status {
    enter::<M>(ptr, "fmi3DeserializeFMUState", ALL, |inst| {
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
