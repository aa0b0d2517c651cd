//! The export layer on a model of its own: a first-order lag x' = (F/k − x)/τ
//! (implicit Euler), as the Reference FMUs keep a Dahlquist model. It checks
//! the state machine, the argument checks, held inputs, snapshots, and the
//! failed, refused-commit and poisoned paths, through the generic bodies
//! that `export_fmu!` forwards the C symbols to.

use std::ffi::{c_char, c_void, CStr};
use std::ptr::{null, null_mut};

use fmu_export::ffi::{self, Status};
use fmu_export::instance::{self as api, Call, Mode};
use fmu_export::{Model, ModelInfo, Point, UnitDefinition, Values, Variable};

fmu_export::variables! {
    /// The test model's variables.
    enum Var {
        time = Variable::TIME,
        k = Variable::parameter("k", 2.0, Some("N/m"), "Stiffness"),
        tau = Variable::parameter("tau", 0.5, Some("s"), "Time constant"),
        F = Variable::input("F", 0.0, "N", "Force"),
        x = Variable::output("x", "m", "Displacement", &[Var::F.vr()]),
        input_age = Variable::output("input_age", "s", "The layer's input_age", &[]),
    }
}
const K: u32 = Var::k.vr();
const TAU: u32 = Var::tau.vr();
const F: u32 = Var::F.vr();
const X: u32 = Var::x.vr();
const AGE: u32 = Var::input_age.vr();
// Inputs that make the model misbehave on purpose.
const PANIC: f64 = 666.0;
const REFUSE_COMMIT: f64 = -1.0;

#[derive(Clone)]
struct Lag {
    k: f64,
    tau: f64,
    x: f64,
    trial: f64,
}

impl Model for Lag {
    const INFO: ModelInfo = ModelInfo {
        name: "Lag",
        identifier: "Lag",
        token: "{lag-test-model}",
        description: "First-order lag for the layer's own tests",
        units: &[
            UnitDefinition {
                name: "s",
                base: [0, 0, 1, 0],
                quantity: "Time",
            },
            UnitDefinition {
                name: "m",
                base: [0, 1, 0, 0],
                quantity: "Length",
            },
            UnitDefinition {
                name: "N",
                base: [1, 1, -2, 0],
                quantity: "Force",
            },
            UnitDefinition {
                name: "N/m",
                base: [1, 0, -2, 0],
                quantity: "Stiffness",
            },
        ],
        default_step: 0.1,
    };
    const VARIABLES: &'static [Variable] = Var::TABLE;
    const AFFINE_INPUTS: &'static [(u32, f64)] = &[(F, 1.0)];

    fn validate(values: &Values) -> Result<(), String> {
        match (values.f64(K), values.f64(TAU)) {
            (k, _) if k <= 0.0 => Err(format!("k = {k} must be > 0")),
            (_, tau) if tau <= 0.0 => Err(format!("tau = {tau} must be > 0")),
            _ => Ok(()),
        }
    }

    fn build(values: &Values, _resources: Option<&std::path::Path>) -> Result<Self, String> {
        Ok(Self {
            k: values.f64(K),
            tau: values.f64(TAU),
            x: 0.0,
            trial: 0.0,
        })
    }

    fn calculate(&mut self, v: &mut Values, point: Point) -> Result<(), String> {
        let f = v.f64(F);
        if f == PANIC {
            panic!("the model panics on purpose");
        }
        self.trial = match point.dt {
            None => f / self.k,
            Some(h) => (self.x + h * f / (self.k * self.tau)) / (1.0 + h / self.tau),
        };
        v.set_f64(X, self.trial);
        v.set_f64(AGE, point.input_age);
        Ok(())
    }

    fn commit(&mut self) -> Result<(), String> {
        if self.trial == REFUSE_COMMIT / self.k {
            return Err("this displacement is refused on purpose".into());
        }
        self.x = self.trial;
        Ok(())
    }

    fn save_state(&self) -> Vec<f64> {
        vec![self.x]
    }

    fn load_state(&mut self, state: &[f64]) -> Result<(), String> {
        match state {
            [x] if x.is_finite() => {
                self.x = *x;
                Ok(())
            }
            _ => Err("one finite number expected".into()),
        }
    }
}

unsafe extern "C" fn collect(
    env: *mut c_void,
    _status: Status,
    _category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: env is the test's Log, message a NUL-terminated string that
    // lives for the call (the layer's contract with its logger).
    unsafe {
        let log = &mut *(env as *mut Log);
        log.0
            .push(CStr::from_ptr(message).to_string_lossy().into_owned());
    }
}

/// The messages an instance logged (boxed: the instance keeps its address).
struct Log(Vec<String>);

/// One instance of the test model with its log.
struct Lagged {
    inst: *mut c_void,
    log: Box<Log>,
}

impl Lagged {
    fn new() -> Self {
        let mut log = Box::new(Log(Vec::new()));
        let env = &mut *log as *mut Log as *mut c_void;
        // SAFETY: NUL-terminated strings; env outlives the instance.
        let inst = unsafe {
            api::instantiate::<Lag>(
                c"lag".as_ptr(),
                c"{lag-test-model}".as_ptr(),
                null(),
                false,
                env,
                Some(collect),
            )
        };
        assert!(!inst.is_null());
        Self { inst, log }
    }

    fn started() -> Self {
        let l = Self::new();
        assert_eq!(l.init(0.0), ffi::OK);
        // SAFETY: our live instance.
        assert_eq!(
            unsafe { api::exit_initialization_mode::<Lag>(l.inst, "exit_initialization_mode") },
            ffi::OK
        );
        l
    }

    fn init(&self, start: f64) -> Status {
        // SAFETY: our live instance.
        unsafe {
            api::enter_initialization_mode::<Lag>(
                self.inst,
                "enter_initialization_mode",
                false,
                0.0,
                start,
                true,
                10.0,
            )
        }
    }

    fn set(&self, vr: u32, x: f64) -> Status {
        // SAFETY: one value reference and one value.
        unsafe { api::set_scalars::<Lag, f64>(self.inst, "set", &vr, 1, &x, 1) }
    }

    fn get(&self, vr: u32) -> Result<f64, Status> {
        let mut out = 0.0;
        // SAFETY: one value reference and one slot.
        match unsafe { api::get_scalars::<Lag, f64>(self.inst, "get", &vr, 1, &mut out, 1) } {
            ffi::OK => Ok(out),
            s => Err(s),
        }
    }

    fn step(&self, t: f64, h: f64) -> Status {
        let (mut a, mut b, mut c, mut d) = (false, false, false, 0.0);
        // SAFETY: four writable flags.
        unsafe { api::do_step::<Lag>(self.inst, "do_step", t, h, &mut a, &mut b, &mut c, &mut d) }
    }

    fn last(&self) -> &str {
        self.log.0.last().map(String::as_str).unwrap_or("")
    }
}

impl Drop for Lagged {
    fn drop(&mut self) {
        // SAFETY: our instance, freed once.
        unsafe { api::free_instance::<Lag>(self.inst) };
    }
}

#[test]
fn the_state_machine_allows_each_call_only_in_its_modes() {
    let l = Lagged::new();
    assert_eq!(l.get(X), Err(ffi::ERROR), "no getter before initialisation");
    assert!(
        l.last().contains("not allowed in Instantiated mode"),
        "{}",
        l.last()
    );
    assert_eq!(l.step(0.0, 0.1), ffi::ERROR);
    assert_eq!(l.set(K, 4.0), ffi::OK);
    assert_eq!(l.init(0.0), ffi::OK);
    assert_eq!(l.set(F, 8.0), ffi::OK);
    assert_eq!(l.get(X), Ok(2.0), "static equilibrium F/k");
    // SAFETY: our live instance.
    assert_eq!(
        unsafe { api::exit_initialization_mode::<Lag>(l.inst, "exit_initialization_mode") },
        ffi::OK
    );
    assert_eq!(
        l.set(K, 1.0),
        ffi::ERROR,
        "parameters are fixed in Step Mode"
    );
    assert!(l.last().contains("fixed parameter"), "{}", l.last());
    assert_eq!(l.step(0.0, 0.1), ffi::OK);
    // SAFETY: our live instance.
    assert_eq!(
        unsafe { api::terminate::<Lag>(l.inst, "terminate") },
        ffi::OK
    );
    assert_eq!(l.set(F, 1.0), ffi::ERROR, "no setter after fmi3Terminate");
    assert_eq!(l.step(0.1, 0.1), ffi::ERROR);
    assert_eq!(
        l.get(X),
        Ok(2.0),
        "getters stay allowed, the committed value"
    );
    // SAFETY: our live instance.
    assert_eq!(unsafe { api::reset::<Lag>(l.inst, "reset") }, ffi::OK);
    assert_eq!(l.get(X), Err(ffi::ERROR), "back in Instantiated");
}

#[test]
fn every_argument_is_checked_and_a_refused_call_changes_nothing() {
    let l = Lagged::started();
    let before = l.get(X).unwrap();
    let vr = F;
    let x = 1.0;
    let mut out = [0.0; 2];
    // SAFETY: the pointers are valid for the counts given, or NULL.
    unsafe {
        assert_eq!(
            api::set_scalars::<Lag, f64>(l.inst, "set", null(), 1, &x, 1),
            ffi::ERROR
        );
        assert!(l.last().contains("valueReferences is NULL"), "{}", l.last());
        assert_eq!(
            api::set_scalars::<Lag, f64>(l.inst, "set", &vr, 1, &x, 2),
            ffi::ERROR
        );
        assert!(l.last().contains("does not match"), "{}", l.last());
        assert_eq!(
            api::get_scalars::<Lag, f64>(l.inst, "get", &99, 1, out.as_mut_ptr(), 1),
            ffi::ERROR
        );
        assert!(
            l.last().contains("unknown value reference 99"),
            "{}",
            l.last()
        );
        assert_eq!(
            api::get_scalars::<Lag, i32>(l.inst, "get", &X, 1, null_mut(), 1),
            ffi::ERROR
        );
        let mut i = 0i32;
        assert_eq!(
            api::get_scalars::<Lag, i32>(l.inst, "get", &X, 1, &mut i, 1),
            ffi::ERROR
        );
        assert!(l.last().contains("not Int32"), "{}", l.last());
        assert_eq!(
            api::set_scalars::<Lag, f64>(l.inst, "set", &X, 1, &x, 1),
            ffi::ERROR
        );
        assert!(l.last().contains("is an output"), "{}", l.last());
    }
    assert_eq!(l.set(F, f64::NAN), ffi::ERROR);
    assert!(l.last().contains("not finite"), "{}", l.last());
    assert_eq!(l.step(0.0, 0.0), ffi::ERROR);
    assert!(l.last().contains("must be finite and > 0"), "{}", l.last());
    assert_eq!(l.step(0.5, 0.1), ffi::ERROR);
    assert!(l.last().contains("is not the current time"), "{}", l.last());
    assert_eq!(l.step(0.0, 11.0), ffi::ERROR);
    assert!(l.last().contains("passes the stop time"), "{}", l.last());
    assert_eq!(l.get(X), Ok(before), "nothing changed");
    // A NULL or foreign handle is refused without touching anything.
    // SAFETY: NULL, and a pointer to a live object that is not an instance.
    unsafe {
        assert_eq!(api::terminate::<Lag>(null_mut(), "terminate"), ffi::ERROR);
        let mut not_an_instance = [0u64; 64];
        let p = not_an_instance.as_mut_ptr() as *mut c_void;
        assert_eq!(api::terminate::<Lag>(p, "terminate"), ffi::ERROR);
        api::free_instance::<Lag>(p);
    }
}

#[test]
fn a_bad_parameter_is_refused_at_the_setter() {
    let l = Lagged::new();
    assert_eq!(l.set(K, -1.0), ffi::ERROR);
    assert!(l.last().contains("k = -1 must be > 0"), "{}", l.last());
    assert_eq!(l.init(0.0), ffi::OK);
    assert_eq!(l.set(F, 2.0), ffi::OK);
    assert_eq!(l.get(X), Ok(1.0), "k kept its start value 2");
}

#[test]
fn the_model_knows_when_its_inputs_are_held() {
    let l = Lagged::started();
    assert_eq!(l.set(F, 1.0), ffi::OK);
    assert_eq!(l.get(AGE), Ok(0.0));
    assert_eq!(l.step(0.0, 0.25), ffi::OK);
    assert_eq!(l.get(AGE), Ok(0.25), "after a step, before a set");
    assert_eq!(l.step(0.25, 0.25), ffi::OK);
    assert_eq!(l.get(AGE), Ok(0.5), "still the inputs of t = 0");
    assert_eq!(l.set(F, 1.0), ffi::OK);
    assert_eq!(l.get(AGE), Ok(0.0));
}

#[test]
fn a_snapshot_restores_everything_including_a_failed_calculation() {
    let l = Lagged::started();
    assert_eq!(l.set(F, 1.0), ffi::OK);
    assert_eq!(l.step(0.0, 0.1), ffi::OK);
    let mut state: *mut c_void = null_mut();
    // SAFETY: our instance and a writable handle slot.
    assert_eq!(
        unsafe { api::get_fmu_state::<Lag>(l.inst, "get_fmu_state", &mut state) },
        ffi::OK
    );
    let x = l.get(X).unwrap();
    assert_eq!(l.set(F, 5.0), ffi::OK);
    assert_eq!(l.step(0.1, 0.1), ffi::OK);
    // SAFETY: a live state of this FMU.
    assert_eq!(
        unsafe { api::set_fmu_state::<Lag>(l.inst, "set_fmu_state", state) },
        ffi::OK
    );
    assert_eq!(l.get(X), Ok(x), "bit-identical after the restore");
    // A failed calculation (an output that overflows) restores as failed:
    // the getters refuse, in another instance too, after serialisation.
    assert_eq!(l.set(F, 1e308), ffi::OK);
    // SAFETY: our live instance.
    unsafe {
        assert_eq!(api::terminate::<Lag>(l.inst, "terminate"), ffi::OK);
    }
    let fresh = Lagged::started();
    assert_eq!(fresh.set(F, 1e308), ffi::OK);
    // h F / (k tau) overflows in the step of 5 s that the getter solves.
    assert_eq!(fresh.step(0.0, 5.0), ffi::OK);
    assert_eq!(fresh.get(X), Err(ffi::ERROR));
    assert!(
        fresh.last().contains("out of any physical range"),
        "{}",
        fresh.last()
    );
    // SAFETY: our instance and a writable handle slot.
    unsafe {
        assert_eq!(
            api::get_fmu_state::<Lag>(fresh.inst, "get_fmu_state", &mut state),
            ffi::OK
        );
        let mut size = 0;
        assert_eq!(
            api::serialized_size::<Lag>(fresh.inst, "serialized_size", state, &mut size),
            ffi::OK
        );
        let mut bytes = vec![0u8; size];
        assert_eq!(
            api::serialize::<Lag>(fresh.inst, "serialize", state, bytes.as_mut_ptr(), size),
            ffi::OK
        );
        let other = Lagged::started();
        let mut copy: *mut c_void = null_mut();
        assert_eq!(
            api::deserialize::<Lag>(other.inst, "deserialize", bytes.as_ptr(), size, &mut copy),
            ffi::OK
        );
        assert_eq!(
            api::set_fmu_state::<Lag>(other.inst, "set_fmu_state", copy),
            ffi::OK
        );
        assert_eq!(api::terminate::<Lag>(other.inst, "terminate"), ffi::OK);
        assert_eq!(
            other.get(X),
            Err(ffi::ERROR),
            "no output of a failed calculation"
        );
        assert!(
            other.last().contains("last calculation failed"),
            "{}",
            other.last()
        );
        assert_eq!(
            api::free_fmu_state::<Lag>(other.inst, "free_fmu_state", &mut copy),
            ffi::OK
        );
        assert_eq!(
            api::free_fmu_state::<Lag>(fresh.inst, "free_fmu_state", &mut state),
            ffi::OK
        );
        assert!(state.is_null());
    }
}

#[test]
fn a_refused_commit_fails_the_step_and_time_stays() {
    let l = Lagged::started();
    // The static state for F = -1 is the one the model refuses to commit.
    // SAFETY: our live instance, reset to set F in Initialization Mode.
    unsafe { assert_eq!(api::reset::<Lag>(l.inst, "reset"), ffi::OK) };
    assert_eq!(l.init(0.0), ffi::OK);
    assert_eq!(l.set(F, REFUSE_COMMIT), ffi::OK);
    // SAFETY: our live instance.
    assert_eq!(
        unsafe { api::exit_initialization_mode::<Lag>(l.inst, "exit_initialization_mode") },
        ffi::ERROR
    );
    assert!(l.last().contains("refused on purpose"), "{}", l.last());
    assert_eq!(l.set(F, 0.0), ffi::OK);
    // SAFETY: our live instance.
    assert_eq!(
        unsafe { api::exit_initialization_mode::<Lag>(l.inst, "exit_initialization_mode") },
        ffi::OK
    );
    assert_eq!(l.step(0.0, 0.1), ffi::OK);
    assert_eq!(l.step(0.1, 0.1), ffi::OK, "the layer went on from t = 0.1");
}

#[test]
fn a_panic_poisons_the_instance_until_reset_or_restore() {
    let l = Lagged::started();
    let mut state: *mut c_void = null_mut();
    // SAFETY: our instance and a writable handle slot.
    assert_eq!(
        unsafe { api::get_fmu_state::<Lag>(l.inst, "get_fmu_state", &mut state) },
        ffi::OK
    );
    assert_eq!(l.set(F, PANIC), ffi::OK);
    assert_eq!(l.get(X), Err(ffi::ERROR));
    assert!(l.last().contains("poisoned"), "{}", l.last());
    assert_eq!(l.set(F, 1.0), ffi::ERROR, "nothing but recovery");
    assert!(
        l.last().contains("not allowed in Poisoned mode"),
        "{}",
        l.last()
    );
    assert_eq!(l.step(0.0, 0.1), ffi::ERROR);
    // SAFETY: a live state of this FMU.
    assert_eq!(
        unsafe { api::set_fmu_state::<Lag>(l.inst, "set_fmu_state", state) },
        ffi::OK
    );
    assert_eq!(l.set(F, 1.0), ffi::OK);
    assert_eq!(l.step(0.0, 0.1), ffi::OK, "restored, it steps again");
    assert_eq!(l.set(F, PANIC), ffi::OK);
    assert_eq!(l.get(X), Err(ffi::ERROR));
    // SAFETY: our live instance; the state handle is freed once.
    unsafe {
        assert_eq!(api::reset::<Lag>(l.inst, "reset"), ffi::OK);
        assert_eq!(
            api::free_fmu_state::<Lag>(l.inst, "free_fmu_state", &mut state),
            ffi::OK
        );
    }
    assert_eq!(l.init(0.0), ffi::OK, "reset, it starts again");
}

#[test]
fn directional_derivatives_of_the_affine_step() {
    let l = Lagged::started();
    assert_eq!(l.set(F, 3.0), ffi::OK);
    assert_eq!(l.step(0.0, 0.1), ffi::OK);
    let x_held = l.get(X).unwrap();
    let mut sens = 0.0;
    // SAFETY: one unknown, one known, one seed, one slot.
    let status = unsafe {
        api::directional_derivative::<Lag>(
            l.inst,
            "directional_derivative",
            &X,
            1,
            &F,
            1,
            &2.0,
            1,
            &mut sens,
            1,
        )
    };
    assert_eq!(status, ffi::OK);
    // dx/dF of one implicit Euler step of 0.1 s: (h / (k τ)) / (1 + h/τ).
    let expected = 2.0 * (0.1 / (2.0 * 0.5)) / (1.0 + 0.1 / 0.5);
    assert!((sens - expected).abs() <= 1e-15, "{sens} vs {expected}");
    assert_eq!(
        l.get(X),
        Ok(x_held),
        "the instance's own outputs are untouched"
    );
    // SAFETY: as above.
    let status = unsafe {
        api::directional_derivative::<Lag>(
            l.inst,
            "directional_derivative",
            &X,
            1,
            &K,
            1,
            &1.0,
            1,
            &mut sens,
            1,
        )
    };
    assert_eq!(status, ffi::ERROR, "k is not an affine input");
    assert!(l.last().contains("derivatives for (F)"), "{}", l.last());
}

// The FMI 2 bodies on the same model (no logger: a variadic callback cannot
// be written in stable Rust; the fmpy tests check FMI 2 logging).
fn fmi2_instance(fmu_type: u32, guid: &CStr) -> *mut c_void {
    let functions = ffi::fmi2::CallbackFunctions {
        logger: None,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: null_mut(),
    };
    // SAFETY: NUL-terminated strings, a valid struct for the call.
    unsafe {
        api::fmi2::instantiate::<Lag>(
            c"lag2".as_ptr(),
            fmu_type,
            guid.as_ptr(),
            c"file:///tmp/lag%20resources".as_ptr(),
            &functions,
            0,
        )
    }
}

#[test]
fn fmi2_calls_reach_the_same_model_and_state_machine() {
    // Refused: Model Exchange, another GUID, no callback struct.
    assert!(fmi2_instance(0, c"{lag-test-model}").is_null());
    assert!(fmi2_instance(1, c"{another}").is_null());
    // SAFETY: NULL functions is refused before anything is read.
    let no_functions = unsafe {
        api::fmi2::instantiate::<Lag>(
            c"x".as_ptr(),
            1,
            c"{lag-test-model}".as_ptr(),
            null(),
            null(),
            0,
        )
    };
    assert!(no_functions.is_null());

    let two = fmi2_instance(ffi::fmi2::CO_SIMULATION, c"{lag-test-model}");
    assert!(!two.is_null());
    let three = Lagged::new();
    // SAFETY: `two` is our live instance until freed at the end; every
    // pointer passed is to a local of the length given.
    unsafe {
        assert_eq!(
            api::fmi2::setup_experiment::<Lag>(two, 1.0, 1, 2.0),
            ffi::OK
        );
        assert_eq!(api::fmi2::enter_initialization_mode::<Lag>(two), ffi::OK);
        assert_eq!(
            api::fmi2::setup_experiment::<Lag>(two, 0.0, 0, 0.0),
            ffi::ERROR
        );
        assert_eq!(three.init(1.0), ffi::OK);
        let f = 3.0;
        assert_eq!(
            api::set_scalars::<Lag, f64>(two, "fmi2SetReal", &F, 1, &f, 1),
            ffi::OK
        );
        assert_eq!(three.set(F, f), ffi::OK);
        assert_eq!(api::exit_initialization_mode::<Lag>(two, "x"), ffi::OK);
        assert_eq!(
            api::exit_initialization_mode::<Lag>(three.inst, "x"),
            ffi::OK
        );
        // Past the stop time of fmi2SetupExperiment: refused.
        assert_eq!(api::fmi2::do_step::<Lag>(two, 1.0, 1.5), ffi::ERROR);
        for k in 0..10 {
            let t = 1.0 + 0.1 * f64::from(k);
            assert_eq!(api::fmi2::do_step::<Lag>(two, t, 0.1), ffi::OK);
            assert_eq!(three.step(t, 0.1), ffi::OK);
            let mut x2 = 0.0;
            assert_eq!(
                api::get_scalars::<Lag, f64>(two, "fmi2GetReal", &X, 1, &mut x2, 1),
                ffi::OK
            );
            assert_eq!(x2.to_bits(), three.get(X).unwrap().to_bits());
        }
        let mut t = 0.0;
        assert_eq!(
            api::fmi2::get_real_status::<Lag>(two, ffi::fmi2::LAST_SUCCESSFUL_TIME, &mut t),
            ffi::OK
        );
        assert!((t - 2.0).abs() < 1e-12);
        assert_eq!(
            api::fmi2::get_real_status::<Lag>(two, 0, &mut t),
            ffi::ERROR
        );
        let mut terminated = 1;
        assert_eq!(
            api::fmi2::get_boolean_status::<Lag>(two, ffi::fmi2::TERMINATED, &mut terminated),
            ffi::OK
        );
        assert_eq!(terminated, 0);
        // The model has no Integer: fmi2GetInteger and fmi2SetInteger refuse
        // a Real's value reference, and an empty call succeeds.
        let mut i = 0;
        assert_eq!(
            api::fmi2::get_integers::<Lag>(two, &X, 1, &mut i),
            ffi::ERROR
        );
        assert_eq!(api::fmi2::set_integers::<Lag>(two, &K, 1, &1), ffi::ERROR);
        assert_eq!(
            api::fmi2::get_integers::<Lag>(two, null(), 0, null_mut()),
            ffi::OK
        );
        assert_eq!(api::terminate::<Lag>(two, "fmi2Terminate"), ffi::OK);
        api::free_instance::<Lag>(two);
    }
}

/// The FMI 3.0 Co-Simulation state machine, written from the standard's
/// state tables (as the Reference FMUs' `MASK_` block has them), for the
/// four states this layer implements: whether `call` may run in `mode`.
/// FMI 2's functions of the same role follow the same rows.
fn standard_allows(call: Call, mode: Mode) -> bool {
    use Mode::*;
    let any = matches!(mode, Instantiated | Initialization | Step | Terminated);
    match call {
        Call::SetupExperiment | Call::EnterInitializationMode => mode == Instantiated,
        Call::ExitInitializationMode => mode == Initialization,
        Call::DoStep => mode == Step,
        Call::Terminate => mode == Step,
        Call::GetValues | Call::SetValues => any,
        Call::GetDirectionalDerivative => matches!(mode, Initialization | Step | Terminated),
        Call::SetDebugLogging
        | Call::Reset
        | Call::GetStatus
        | Call::GetFmuState
        | Call::SetFmuState
        | Call::FreeFmuState
        | Call::SerializedFmuStateSize
        | Call::SerializeFmuState
        | Call::DeserializeFmuState
        | Call::Unsupported => any,
    }
}

/// Where the layer's table knowingly differs from the standard's, and why.
const DEVIATIONS: &[(Call, Mode, &str)] = &[
    (
        Call::Terminate,
        Mode::Initialization,
        "allowed: an importer that gives up in Initialization Mode terminates before it frees",
    ),
    (
        Call::GetValues,
        Mode::Instantiated,
        "refused: the model is built at EnterInitializationMode, there is nothing to read before",
    ),
    (
        Call::SetValues,
        Mode::Terminated,
        "refused: no step follows fmi3Terminate",
    ),
    (
        Call::GetDirectionalDerivative,
        Mode::Terminated,
        "refused: no step follows to linearise",
    ),
];

const STATES: [Mode; 4] = [
    Mode::Instantiated,
    Mode::Initialization,
    Mode::Step,
    Mode::Terminated,
];

#[test]
fn the_call_table_is_the_standards_state_machine_but_for_its_listed_deviations() {
    for call in Call::ALL {
        for mode in STATES {
            let ours = call.allowed().contains(&mode);
            let listed = DEVIATIONS.iter().any(|&(c, m, _)| (c, m) == (call, mode));
            assert_eq!(
                ours != standard_allows(call, mode),
                listed,
                "{call:?} in {mode:?}: ours {ours}, the standard's {}",
                standard_allows(call, mode)
            );
        }
        // A poisoned instance (FMI's Error state) takes only the calls
        // that bring it back.
        let recovers = matches!(call, Call::Reset | Call::SetFmuState | Call::FreeFmuState);
        assert_eq!(
            call.allowed().contains(&Mode::Poisoned),
            recovers,
            "{call:?}"
        );
    }
}

/// A live instance brought into `mode`.
fn in_mode(mode: Mode) -> Lagged {
    let l = Lagged::new();
    if mode != Mode::Instantiated {
        assert_eq!(l.init(0.0), ffi::OK);
    }
    // SAFETY (both): our live instance.
    if matches!(mode, Mode::Step | Mode::Terminated) {
        assert_eq!(
            unsafe { api::exit_initialization_mode::<Lag>(l.inst, "exit") },
            ffi::OK
        );
    }
    if mode == Mode::Terminated {
        assert_eq!(
            unsafe { api::terminate::<Lag>(l.inst, "terminate") },
            ffi::OK
        );
    }
    // SAFETY: our live instance, read while no other reference to it exists.
    assert_eq!(unsafe { api::live::<Lag>(l.inst) }.unwrap().mode(), mode);
    l
}

/// Calls `call`'s function (one of its role) with valid arguments;
/// `donor` is a started instance whose states it may take.
fn invoke(call: Call, l: &Lagged, donor: &Lagged) -> Status {
    let inst = l.inst;
    let mut state: *mut c_void = null_mut();
    // SAFETY: the donor is live; its state stays ours until freed below.
    assert_eq!(
        unsafe { api::get_fmu_state::<Lag>(donor.inst, "donor", &mut state) },
        ffi::OK
    );
    let mut size = 0usize;
    // SAFETY: a live handle and a state of it.
    assert_eq!(
        unsafe { api::serialized_size::<Lag>(donor.inst, "donor", state, &mut size) },
        ffi::OK
    );
    let mut bytes = vec![0u8; size];
    // SAFETY: `size` writable bytes.
    assert_eq!(
        unsafe { api::serialize::<Lag>(donor.inst, "donor", state, bytes.as_mut_ptr(), size) },
        ffi::OK
    );
    let (unknown, known, seed, mut sens) = (X, F, 1.0, 0.0);
    let mut got: *mut c_void = null_mut();
    let mut value = 0.0;
    // SAFETY (every arm): `inst` is live; each pointer is valid for the
    // count beside it; a state made here is freed right after.
    let status = unsafe {
        match call {
            Call::SetDebugLogging => api::set_debug_logging::<Lag>(inst, "f", true, 0, null()),
            Call::SetupExperiment => api::fmi2::setup_experiment::<Lag>(inst, 0.0, 0, 0.0),
            Call::EnterInitializationMode => l.init(0.0),
            Call::ExitInitializationMode => api::exit_initialization_mode::<Lag>(inst, "f"),
            Call::DoStep => l.step(0.0, 0.1),
            Call::Terminate => api::terminate::<Lag>(inst, "f"),
            Call::Reset => api::reset::<Lag>(inst, "f"),
            Call::GetValues => l.get(X).err().unwrap_or(ffi::OK),
            Call::SetValues => l.set(F, 1.0),
            Call::GetDirectionalDerivative => api::directional_derivative::<Lag>(
                inst, "f", &unknown, 1, &known, 1, &seed, 1, &mut sens, 1,
            ),
            Call::GetStatus => {
                api::fmi2::get_real_status::<Lag>(inst, ffi::fmi2::LAST_SUCCESSFUL_TIME, &mut value)
            }
            Call::GetFmuState => {
                let s = api::get_fmu_state::<Lag>(inst, "f", &mut got);
                if !got.is_null() {
                    api::free_fmu_state::<Lag>(inst, "f", &mut got);
                }
                s
            }
            Call::SetFmuState => api::set_fmu_state::<Lag>(inst, "f", state),
            Call::FreeFmuState => api::free_fmu_state::<Lag>(inst, "f", &mut got),
            Call::SerializedFmuStateSize => {
                api::serialized_size::<Lag>(inst, "f", state, &mut size)
            }
            Call::SerializeFmuState => {
                api::serialize::<Lag>(inst, "f", state, bytes.as_mut_ptr(), bytes.len())
            }
            Call::DeserializeFmuState => {
                let s = api::deserialize::<Lag>(inst, "f", bytes.as_ptr(), bytes.len(), &mut got);
                if !got.is_null() {
                    api::free_fmu_state::<Lag>(inst, "f", &mut got);
                }
                s
            }
            Call::Unsupported => api::unsupported::<Lag>(inst, "f", "not supported here"),
        }
    };
    // SAFETY: the donor's own state, freed once.
    unsafe { api::free_fmu_state::<Lag>(donor.inst, "donor", &mut state) };
    status
}

#[test]
fn every_call_in_every_state_is_refused_exactly_where_the_table_says() {
    let donor = Lagged::started();
    for mode in STATES {
        for call in Call::ALL {
            let l = in_mode(mode);
            let before = l.log.0.len();
            let status = invoke(call, &l, &donor);
            let refused_for_state = l.log.0[before..]
                .iter()
                .any(|m| m.contains(&format!("not allowed in {mode:?} mode")));
            assert_eq!(
                refused_for_state,
                !call.allowed().contains(&mode),
                "{call:?} in {mode:?}: {:?}",
                &l.log.0[before..]
            );
            if refused_for_state {
                assert_eq!(status, ffi::ERROR, "{call:?} in {mode:?}");
            } else if call != Call::Unsupported {
                assert_eq!(
                    status,
                    ffi::OK,
                    "{call:?} in {mode:?}: {:?}",
                    &l.log.0[before..]
                );
            }
        }
    }
}
