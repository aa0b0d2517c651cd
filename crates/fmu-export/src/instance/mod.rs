//! The instance, its state machine and the generic bodies of the exported
//! functions. Every body runs through [`live`] (NULL and identity check
//! through a raw read of the handle's magic word) and [`run`] (the
//! state check, `catch_unwind`, and an fmi3Error with one log line on any
//! failure). The `export_fmu!` macro only forwards the C symbols here.

use std::ffi::{c_char, c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;

pub use crate::calls::Call;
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

/// The importer's logger, of the FMI version the instance was made by.
#[derive(Clone)]
pub(crate) enum Logger {
    /// fmi3InstantiateCoSimulation's.
    Fmi3 {
        env: InstanceEnvironment,
        callback: LogMessageCallback,
    },
    /// fmi2Instantiate's: the callback wants the instance name back.
    Fmi2 {
        env: ffi::fmi2::ComponentEnvironment,
        callback: ffi::fmi2::CallbackLogger,
        name: CString,
    },
}

/// One FMU instance: a magic word first (`repr(C)`), so a handle can be
/// checked through a raw read before any reference to it exists; the
/// importer's context; and the [`Core`] that a state snapshot copies whole.
#[repr(C)]
pub struct Instance<M: Model> {
    magic: u64,
    logger: Logger,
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
    fn new(logger: Logger, logging_on: bool) -> Self {
        Self {
            magic: magic::<M>(),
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

    /// Whether fmi2Instantiate made it (its messages name fmi2 calls).
    fn is_fmi2(&self) -> bool {
        matches!(self.logger, Logger::Fmi2 { .. })
    }

    fn log(&self, status: Status, message: &str) {
        let category = if status == ffi::ERROR {
            LOG_CATEGORIES[0].0
        } else if self.logging_on {
            LOG_CATEGORIES[1].0
        } else {
            return;
        };
        let message = message.replace('\0', " ");
        match &self.logger {
            Logger::Fmi3 {
                env,
                callback: Some(cb),
            } => {
                let (Ok(cat), Ok(msg)) = (CString::new(category), CString::new(message)) else {
                    return;
                };
                // SAFETY: the callback was given by the importer for this
                // instance; both strings live until it returns.
                unsafe { cb(*env, status, cat.as_ptr(), msg.as_ptr()) };
            }
            Logger::Fmi2 {
                env,
                callback: Some(cb),
                name,
            } => {
                // The message is a printf format: a literal % is doubled.
                let (Ok(cat), Ok(msg)) = (
                    CString::new(category),
                    CString::new(message.replace('%', "%%")),
                ) else {
                    return;
                };
                // SAFETY: as above; the format has no conversions left, so
                // no variadic argument is read.
                unsafe { cb(*env, name.as_ptr(), status, cat.as_ptr(), msg.as_ptr()) };
            }
            _ => {}
        }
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
        self.current()
    }

    // Brings the outputs up to date for a getter (after fmi3Terminate
    // they are read as stored, unless the last calculation failed).
    fn current(&mut self) -> Result<(), String> {
        if self.core.mode != Mode::Terminated {
            self.refresh()?;
        } else if self.core.failed {
            return Err("the last calculation failed: there are no outputs to read".into());
        }
        Ok(())
    }

    // Sets all or nothing: every value is checked, and the parameters
    // validated, before the instance changes.
    fn set<T: Copy>(
        &mut self,
        vrs: &[ValueReference],
        new: &[T],
        kind: Kind,
        wrap: impl Fn(T) -> Value,
    ) -> Result<(), String> {
        // The common case, finite Float64 inputs, is checked from the
        // per-instance table; anything else takes the full check.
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
        for &vr in vrs {
            self.variable(vr, kind)?;
        }
        self.set_values(vrs, new.iter().map(|&x| wrap(x)).collect())
    }

    // The full check and store of `set`, for value references already
    // known to be of the call's type. Only a parameter change copies the
    // values (to validate them before they are kept).
    fn set_values(&mut self, vrs: &[ValueReference], new: Vec<Value>) -> Result<(), String> {
        let (mut params, mut inputs) = (false, false);
        for (&vr, value) in vrs.iter().zip(&new) {
            let v = &M::VARIABLES[vr as usize];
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
            match (value, v.kind) {
                (Value::F64(x), _) if !x.is_finite() => {
                    return Err(format!("{} = {x} is not finite", v.name));
                }
                (Value::I64(x), Kind::Enumeration(ty))
                    if !ty.items.iter().any(|(_, item, _)| item == x) =>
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
            for (&vr, value) in vrs.iter().zip(new) {
                values.put(vr, value);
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

mod access;
mod derivatives;
mod entry;
pub mod fmi2;
mod fmu_state;
mod lifecycle;

pub use access::{get_scalars, get_strings, no_variables_of_type, set_scalars, set_strings};
pub use derivatives::directional_derivative;
use entry::{counts, is_null, slice, slice_mut};
pub use entry::{live, run};
pub use fmu_state::{
    deserialize, free_fmu_state, get_fmu_state, serialize, serialized_size, set_fmu_state,
};
pub use lifecycle::{
    do_step, enter_initialization_mode, exit_initialization_mode, free_instance, instantiate,
    reset, set_debug_logging, terminate, unsupported,
};
