//! The project's FMI 3.0 and FMI 2.0 Co-Simulation export layer, in the role of the
//! Reference FMUs' shared `fmi3Functions.c`: one state machine, one set of
//! argument checks, one logger, one model-description writer. An FMU crate
//! gives a [`Model`] (its variable table and the calls into the core) and
//! invokes [`export_fmu!`], which emits all 75 `fmi3*` symbols and the 44
//! `fmi2*` ones, so one library serves an FMI 3 and an FMI 2 FMU.
//!
//! Communication-point semantics, the same for every FMU: the outputs read
//! at t_k after the inputs at t_k were set are the solution of the step from
//! the committed state at t_(k−1) with those inputs (direct feedthrough);
//! setting inputs again at t_k solves that step again; `fmi3DoStep(t_k, h)`
//! commits the state at t_k and moves to t_k + h. In Initialization Mode
//! (and at the start time in Step Mode) the outputs are the static
//! equilibrium for the current inputs.

#![warn(missing_docs)]

pub mod ffi;
pub mod instance;
pub mod mode;
pub mod state;
pub mod variables;
pub mod xml;

pub use instance::Instance;
pub use variables::{
    Causality, EnumerationType, Kind, Scalar, Start, Value, Values, Variability, Variable,
};

/// Declares an FMU's variables once, in value-reference order: an enum
/// whose discriminants are the value references (`Var::y_1.vr()`), and the
/// table `Var::TABLE` for [`Model::VARIABLES`]. Each entry's name must be
/// its identifier, which the compiler checks, so a value reference can be
/// neither typed by hand nor out of step with the table. The first entry
/// is `time = Variable::TIME`.
///
/// ```
/// use fmu_export::{variables, Variable};
/// variables! {
///     /// The variables of a spring.
///     pub enum Var {
///         time = Variable::TIME,
///         k = Variable::parameter("k", 1.0, Some("N/m"), "Stiffness"),
///         F = Variable::input("F", 0.0, "N", "Force"),
///         x = Variable::output("x", "m", "Displacement", &[Var::F.vr()]),
///     }
/// }
/// assert_eq!(Var::x.vr(), 3);
/// assert_eq!(Var::TABLE[Var::F.vr() as usize].name, "F");
/// ```
#[macro_export]
macro_rules! variables {
    ($(#[$meta:meta])* $vis:vis enum $name:ident { $($var:ident = $decl:expr),+ $(,)? }) => {
        $(#[$meta])*
        #[allow(non_camel_case_types, dead_code)]
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        #[repr(u32)]
        $vis enum $name {
            $(
                #[doc = concat!("`", stringify!($var), "`")]
                $var
            ),+
        }

        impl $name {
            /// The variable table: entry i has value reference i.
            pub const TABLE: &'static [$crate::Variable] = &[$($decl),+];

            /// The value reference.
            pub const fn vr(self) -> u32 {
                self as u32
            }
        }

        const _: () = $crate::check_names($name::TABLE, &[$(stringify!($var)),+]);
    };
}

/// Writes Float64 outputs by name: `set_outputs!(values, Var::a => x,
/// Var::b => y, …)`. The variables must follow each other in the table in
/// the order given, which is checked at compile time, so one bounds check
/// writes them all and a reordered table cannot send a value to another
/// variable.
///
/// ```
/// use fmu_export::{set_outputs, variables, Values, Variable};
/// variables! {
///     pub enum Var {
///         time = Variable::TIME,
///         a = Variable::output("a", "m", "A", &[]),
///         b = Variable::output("b", "m", "B", &[]),
///     }
/// }
/// let mut v = Values::from_table(Var::TABLE);
/// set_outputs!(v, Var::a => 1.0, Var::b => 2.0);
/// assert_eq!((v.f64(Var::a.vr()), v.f64(Var::b.vr())), (1.0, 2.0));
/// ```
///
/// Out of the table's order, it does not compile:
///
/// ```compile_fail
/// use fmu_export::{set_outputs, variables, Values, Variable};
/// variables! {
///     pub enum Var {
///         time = Variable::TIME,
///         a = Variable::output("a", "m", "A", &[]),
///         b = Variable::output("b", "m", "B", &[]),
///     }
/// }
/// let mut v = Values::from_table(Var::TABLE);
/// set_outputs!(v, Var::b => 1.0, Var::a => 2.0);
/// ```
///
/// Nor does it write a variable that is not a Float64 output:
///
/// ```compile_fail
/// use fmu_export::{set_outputs, variables, Values, Variable};
/// variables! {
///     pub enum Var {
///         time = Variable::TIME,
///         k = Variable::parameter("k", 1.0, Some("N/m"), "Stiffness"),
///     }
/// }
/// let mut v = Values::from_table(Var::TABLE);
/// set_outputs!(v, Var::k => 2.0);
/// ```
#[macro_export]
macro_rules! set_outputs {
    ($values:expr, $($table:ident :: $var:ident => $x:expr),+ $(,)?) => {{
        const VRS: &[u32] = &[$($table::$var.vr()),+];
        const _: () = $crate::check_block(VRS);
        const _: () = $crate::check_outputs(&[$(&$table::TABLE[$table::$var.vr() as usize]),+]);
        $values.set_f64s(VRS[0], &[$($x),+]);
    }};
}

/// Compile-time check of [`set_outputs!`]: each variable is a Float64
/// output (a parameter or an input is the importer's to set).
pub const fn check_outputs(vars: &[&Variable]) {
    let mut i = 0;
    while i < vars.len() {
        assert!(
            matches!(vars[i].causality, variables::Causality::Output)
                && matches!(vars[i].kind, variables::Kind::Float64),
            "set_outputs! writes Float64 outputs only"
        );
        i += 1;
    }
}

/// Compile-time check of a block of value references: each the one after
/// the one before (see [`set_outputs!`]; also for a block read in one go).
pub const fn check_block(vrs: &[u32]) {
    let mut i = 1;
    while i < vrs.len() {
        assert!(
            vrs[i] == vrs[i - 1] + 1,
            "a block's variables do not follow each other in the table"
        );
        i += 1;
    }
}

#[doc(hidden)]
/// Compile-time check of [`variables!`]: entry i of the table is named as
/// identifier i.
pub const fn check_names(table: &[Variable], names: &[&str]) {
    assert!(table.len() == names.len());
    let mut i = 0;
    while i < table.len() {
        let (a, b) = (table[i].name.as_bytes(), names[i].as_bytes());
        let mut same = a.len() == b.len();
        let mut j = 0;
        while same && j < a.len() {
            same = a[j] == b[j];
            j += 1;
        }
        assert!(
            same,
            "a variable's name differs from its identifier in variables!"
        );
        i += 1;
    }
}

/// What an FMU is, for its model description and the instantiation check.
#[derive(Debug, Clone, Copy)]
pub struct ModelInfo {
    /// modelName.
    pub name: &'static str,
    /// modelIdentifier: the shared library's file stem.
    pub identifier: &'static str,
    /// instantiationToken; fmi3Instantiate* refuses any other.
    pub token: &'static str,
    /// description.
    pub description: &'static str,
    /// The units its variables use, each with the Float64Type that carries it.
    pub units: &'static [UnitDefinition],
    /// DefaultExperiment's stepSize, s.
    pub default_step: f64,
}

/// A terminal (FMI 3 terminalsAndIcons.xml): variables that a tool
/// connects to another FMU's terminal of the same kind in one step, member
/// by member name.
#[derive(Debug, Clone, Copy)]
pub struct Terminal {
    /// The terminal's name.
    pub name: &'static str,
    /// terminalKind: terminals of one kind connect.
    pub kind: &'static str,
    /// A line on what it carries.
    pub description: &'static str,
    /// Its members.
    pub members: &'static [TerminalMember],
}

/// One member of a [`Terminal`]: a member name shared across the FMUs of
/// the kind, and the value reference of this FMU's variable.
#[derive(Debug, Clone, Copy)]
pub struct TerminalMember {
    /// memberName: the other terminal's member of this name is its peer.
    pub member: &'static str,
    /// The variable's value reference.
    pub vr: u32,
}

/// One unit of an FMU: its name, SI base-unit exponents and the quantity
/// of the Float64Type that variables with this unit name in `declaredType`.
#[derive(Debug, Clone, Copy)]
pub struct UnitDefinition {
    /// The unit's name, as variables give it (`"m/s2"`).
    pub name: &'static str,
    /// Exponents of kg, m, s, rad.
    pub base: [i32; 4],
    /// The quantity, also the name of its Float64Type (`"Acceleration"`).
    pub quantity: &'static str,
}

/// A 64-bit FNV-1a hash of an FMU's instantiation token: mixed into the
/// magic words of instances and state handles so that a pointer of one of
/// our FMUs handed to another is refused instead of misread.
pub const fn identity(token: &str) -> u64 {
    let b = token.as_bytes();
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut i = 0;
    while i < b.len() {
        h = (h ^ b[i] as u64).wrapping_mul(0x0000_0100_0000_01b3);
        i += 1;
    }
    h
}

/// Where a calculation stands in time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Point {
    /// `None`: the static equilibrium (initialisation, and Step Mode
    /// before the first step); `Some(h)`: the step of size h from the
    /// committed state.
    pub dt: Option<f64>,
    /// Time since the start time that the outputs belong to.
    pub elapsed: f64,
    /// How long ago the inputs were set: 0 once the master has set an input
    /// at this point, the time since that point while they are held.
    pub input_age: f64,
}

impl Point {
    /// The inputs are those of an earlier point (after fmi3DoStep, before
    /// the master set any).
    pub fn inputs_held(&self) -> bool {
        self.input_age > 0.0
    }
}

/// The log categories every FMU declares; the layer logs only these.
pub const LOG_CATEGORIES: [(&str, &str); 2] = [
    (
        "logStatusError",
        "Calls that return fmi3Error, with the reason",
    ),
    ("logStatusWarning", "Calls that return fmi3Warning"),
];

/// One FMU's model: its table and its equations, nothing of FMI.
pub trait Model: Sized + Clone + Send + 'static {
    /// Identity of the FMU.
    const INFO: ModelInfo;
    /// The variable table; entry i has value reference i (0 is `time`).
    const VARIABLES: &'static [Variable];

    /// The inputs that every output is affine in within a step, each with
    /// a scale of its typical change: fmi3GetDirectionalDerivative is
    /// provided with respect to these (and declared if there are any). An
    /// affine map's difference quotient is exact whatever the step, so the
    /// layer takes it over the scale, where rounding costs least.
    const AFFINE_INPUTS: &'static [(u32, f64)] = &[];

    /// Its terminals (none by default): written to terminalsAndIcons.xml.
    const TERMINALS: &'static [Terminal] = &[];

    /// Checks the parameter values without building anything, so a bad
    /// setter call can be refused at once. The message names the variable.
    fn validate(values: &Values) -> Result<(), String>;

    /// Builds the model from the parameter values, at rest.
    /// `resources` is the FMU's resources folder when the importer gave one.
    fn build(values: &Values, resources: Option<&std::path::Path>) -> Result<Self, String>;

    /// Solves for the outputs with the current inputs and writes them into
    /// `values` (`values.f64(0)` is the time they belong to). The committed
    /// state does not change. `point.input_age > 0` means the inputs are
    /// held from an earlier point (after fmi3DoStep, before the master set
    /// any): the model then writes what its communication-point rule says
    /// for held inputs (sample-and-hold, or predicted inputs), and must
    /// still leave a trial that [`Model::commit`] can take, as a doStep
    /// with held inputs commits it. On entry `values` holds the outputs of
    /// the last calculation, which after a doStep is the committed one.
    fn calculate(&mut self, values: &mut Values, point: Point) -> Result<(), String>;

    /// Accepts the last calculation as the committed state; an error
    /// (the core refused it) fails the doStep and leaves the state as it was.
    fn commit(&mut self) -> Result<(), String>;

    /// The committed dynamic state as numbers (the parameters are not part
    /// of it: `build` recreates everything else from the values).
    fn save_state(&self) -> Vec<f64>;

    /// Restores what [`Model::save_state`] gave into a freshly built model;
    /// a slice of the wrong length or with non-finite numbers is an error.
    fn load_state(&mut self, state: &[f64]) -> Result<(), String>;
}

#[doc(hidden)]
#[macro_export]
macro_rules! __unsupported {
    ($m:ty, $name:ident ( $($arg:ident : $ty:ty),* ) $why:expr) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(instance: Instance, $($arg: $ty),*) -> Status {
            $(let _ = $arg;)*
            // SAFETY: the importer passes a handle of ours or NULL (FMI contract).
            unsafe { $crate::instance::unsupported::<$m>(instance, stringify!($name), $why) }
        }
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __scalar_get_set {
    ($m:ty, $get:ident, $set:ident, $t:ty) => {
        #[no_mangle]
        pub unsafe extern "C" fn $get(
            instance: Instance,
            vrs: *const ValueReference,
            nvr: usize,
            values: *mut $t,
            nv: usize,
        ) -> Status {
            // SAFETY: array lengths by the FMI contract.
            unsafe {
                $crate::instance::get_scalars::<$m, $t>(
                    instance,
                    stringify!($get),
                    vrs,
                    nvr,
                    values,
                    nv,
                )
            }
        }

        #[no_mangle]
        pub unsafe extern "C" fn $set(
            instance: Instance,
            vrs: *const ValueReference,
            nvr: usize,
            values: *const $t,
            nv: usize,
        ) -> Status {
            // SAFETY: array lengths by the FMI contract.
            unsafe {
                $crate::instance::set_scalars::<$m, $t>(
                    instance,
                    stringify!($set),
                    vrs,
                    nvr,
                    values,
                    nv,
                )
            }
        }
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __untyped_get {
    ($m:ty, $name:ident, $t:ty) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            instance: Instance,
            _vrs: *const ValueReference,
            nvr: usize,
            _values: *mut $t,
            _nv: usize,
        ) -> Status {
            // SAFETY: the importer passes a handle of ours or NULL (FMI contract).
            unsafe {
                $crate::instance::no_variables_of_type::<$m>(instance, stringify!($name), nvr, true)
            }
        }
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __untyped_set {
    ($m:ty, $name:ident, $t:ty) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            instance: Instance,
            _vrs: *const ValueReference,
            nvr: usize,
            _values: *const $t,
            _nv: usize,
        ) -> Status {
            // SAFETY: the importer passes a handle of ours or NULL (FMI contract).
            unsafe {
                $crate::instance::no_variables_of_type::<$m>(
                    instance,
                    stringify!($name),
                    nvr,
                    false,
                )
            }
        }
    };
}

/// Emits the 75 `fmi3*` C symbols of FMI 3.0 and the 44 `fmi2*` of FMI 2.0 for the model type `$m`,
/// each forwarding to the generic bodies in [`instance`].
#[macro_export]
macro_rules! export_fmu {
    ($m:ident) => {
        /// The 75 exported `fmi3*` functions.
        pub mod fmi3_exports {
            #![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
            use std::ffi::{c_char, c_void};
            use $crate::ffi::*;
            use $crate::instance as api;
            type M = super::$m;
            /// The model these functions export (for tests and fuzz targets).
            pub type Model = super::$m;

            const NO_EVENTS: &str = "event mode is not supported by this FMU";
            const NO_ME: &str = "this FMU is Co-Simulation only";
            const NO_CLOCKS: &str = "this FMU has no clocks";

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetVersion() -> *const c_char {
                c"3.0".as_ptr()
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetDebugLogging(
                instance: Instance, on: bool, n: usize, categories: *const FmiString,
            ) -> Status {
                // SAFETY: the importer passes n category strings (FMI contract).
                unsafe { api::set_debug_logging::<M>(instance, "fmi3SetDebugLogging", on, n, categories) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
                name: FmiString, token: FmiString, resource_path: FmiString, _visible: bool,
                logging_on: bool, _event_mode_used: bool, _early_return_allowed: bool,
                _required: *const ValueReference, _n_required: usize,
                env: InstanceEnvironment, logger: LogMessageCallback,
                _intermediate: IntermediateUpdateCallback,
            ) -> Instance {
                // SAFETY: strings are NULL or NUL-terminated (FMI contract).
                unsafe { api::instantiate::<M>(name, token, resource_path, logging_on, env, logger) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateModelExchange(
                _name: FmiString, _token: FmiString, _resource_path: FmiString, _visible: bool,
                _logging_on: bool, env: InstanceEnvironment, logger: LogMessageCallback,
            ) -> Instance {
                if let Some(cb) = logger {
                    // SAFETY: the importer's callback with static C strings.
                    unsafe { cb(env, ERROR, c"logStatusError".as_ptr(), c"fmi3InstantiateModelExchange: this FMU is Co-Simulation only".as_ptr()) };
                }
                std::ptr::null_mut()
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
                _name: FmiString, _token: FmiString, _resource_path: FmiString, _visible: bool,
                _logging_on: bool, env: InstanceEnvironment, logger: LogMessageCallback,
                _clock_update: ClockUpdateCallback, _lock: PreemptionCallback,
                _unlock: PreemptionCallback,
            ) -> Instance {
                if let Some(cb) = logger {
                    // SAFETY: the importer's callback with static C strings.
                    unsafe { cb(env, ERROR, c"logStatusError".as_ptr(), c"fmi3InstantiateScheduledExecution: this FMU is Co-Simulation only".as_ptr()) };
                }
                std::ptr::null_mut()
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeInstance(instance: Instance) {
                // SAFETY: the importer passes a handle of ours or NULL (FMI contract).
                unsafe { api::free_instance::<M>(instance) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterInitializationMode(
                instance: Instance, tolerance_defined: bool, tolerance: f64, start_time: f64,
                stop_time_defined: bool, stop_time: f64,
            ) -> Status {
                // SAFETY: the importer passes a handle of ours or NULL (FMI contract).
                unsafe { api::enter_initialization_mode::<M>(instance, "fmi3EnterInitializationMode", tolerance_defined, tolerance, start_time, stop_time_defined, stop_time,) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: Instance) -> Status {
                // SAFETY: the importer passes a handle of ours or NULL (FMI contract).
                unsafe { api::exit_initialization_mode::<M>(instance, "fmi3ExitInitializationMode") }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3Terminate(instance: Instance) -> Status {
                // SAFETY: the importer passes a handle of ours or NULL (FMI contract).
                unsafe { api::terminate::<M>(instance, "fmi3Terminate") }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3Reset(instance: Instance) -> Status {
                // SAFETY: the importer passes a handle of ours or NULL (FMI contract).
                unsafe { api::reset::<M>(instance, "fmi3Reset") }
            }

            $crate::__scalar_get_set!(M, fmi3GetFloat64, fmi3SetFloat64, f64);
            $crate::__scalar_get_set!(M, fmi3GetInt32, fmi3SetInt32, i32);
            $crate::__scalar_get_set!(M, fmi3GetInt64, fmi3SetInt64, i64);
            $crate::__scalar_get_set!(M, fmi3GetUInt64, fmi3SetUInt64, u64);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetString(
                instance: Instance, vrs: *const ValueReference, nvr: usize, values: *mut FmiString, nv: usize,
            ) -> Status {
                // SAFETY: array lengths by the FMI contract.
                unsafe { api::get_strings::<M>(instance, "fmi3GetString", vrs, nvr, values, nv) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetString(
                instance: Instance, vrs: *const ValueReference, nvr: usize, values: *const FmiString, nv: usize,
            ) -> Status {
                // SAFETY: array lengths by the FMI contract.
                unsafe { api::set_strings::<M>(instance, "fmi3SetString", vrs, nvr, values, nv) }
            }

            $crate::__untyped_get!(M, fmi3GetFloat32, f32);
            $crate::__untyped_get!(M, fmi3GetInt8, i8);
            $crate::__untyped_get!(M, fmi3GetUInt8, u8);
            $crate::__untyped_get!(M, fmi3GetInt16, i16);
            $crate::__untyped_get!(M, fmi3GetUInt16, u16);
            $crate::__untyped_get!(M, fmi3GetUInt32, u32);
            $crate::__untyped_get!(M, fmi3GetBoolean, bool);
            $crate::__untyped_set!(M, fmi3SetFloat32, f32);
            $crate::__untyped_set!(M, fmi3SetInt8, i8);
            $crate::__untyped_set!(M, fmi3SetUInt8, u8);
            $crate::__untyped_set!(M, fmi3SetInt16, i16);
            $crate::__untyped_set!(M, fmi3SetUInt16, u16);
            $crate::__untyped_set!(M, fmi3SetUInt32, u32);
            $crate::__untyped_set!(M, fmi3SetBoolean, bool);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetBinary(
                instance: Instance, _vrs: *const ValueReference, nvr: usize, _sizes: *mut usize,
                _values: *mut Binary, _nv: usize,
            ) -> Status {
                // SAFETY: the importer passes a handle of ours or NULL (FMI contract).
                unsafe { api::no_variables_of_type::<M>(instance, "fmi3GetBinary", nvr, true) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetBinary(
                instance: Instance, _vrs: *const ValueReference, nvr: usize, _sizes: *const usize,
                _values: *const Binary, _nv: usize,
            ) -> Status {
                // SAFETY: the importer passes a handle of ours or NULL (FMI contract).
                unsafe { api::no_variables_of_type::<M>(instance, "fmi3SetBinary", nvr, false) }
            }

            $crate::__unsupported!(M, fmi3GetClock(vrs: *const ValueReference, nvr: usize, values: *mut bool) NO_CLOCKS);
            $crate::__unsupported!(M, fmi3SetClock(vrs: *const ValueReference, nvr: usize, values: *const bool) NO_CLOCKS);
            $crate::__unsupported!(M, fmi3GetNumberOfVariableDependencies(vr: ValueReference, n: *mut usize)
                "variable dependencies are given in the model description's ModelStructure");
            $crate::__unsupported!(M, fmi3GetVariableDependencies(dependent: ValueReference, ed: *mut usize,
                independents: *mut ValueReference, ei: *mut usize, kinds: *mut DependencyKind, n: usize)
                "variable dependencies are given in the model description's ModelStructure");
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFMUState(instance: Instance, state: *mut FmuState) -> Status {
                // SAFETY: the importer's pointers (FMI contract), checked inside.
                unsafe { api::get_fmu_state::<M>(instance, "fmi3GetFMUState", state) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFMUState(instance: Instance, state: FmuState) -> Status {
                // SAFETY: as above.
                unsafe { api::set_fmu_state::<M>(instance, "fmi3SetFMUState", state) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeFMUState(instance: Instance, state: *mut FmuState) -> Status {
                // SAFETY: as above.
                unsafe { api::free_fmu_state::<M>(instance, "fmi3FreeFMUState", state) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
                instance: Instance, state: FmuState, size: *mut usize,
            ) -> Status {
                // SAFETY: as above.
                unsafe { api::serialized_size::<M>(instance, "fmi3SerializedFMUStateSize", state, size) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializeFMUState(
                instance: Instance, state: FmuState, bytes: *mut u8, size: usize,
            ) -> Status {
                // SAFETY: as above.
                unsafe { api::serialize::<M>(instance, "fmi3SerializeFMUState", state, bytes, size) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3DeserializeFMUState(
                instance: Instance, bytes: *const u8, size: usize, state: *mut FmuState,
            ) -> Status {
                // SAFETY: as above.
                unsafe { api::deserialize::<M>(instance, "fmi3DeserializeFMUState", bytes, size, state) }
            }

            #[no_mangle]
            #[allow(clippy::too_many_arguments)]
            pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
                instance: Instance, unknowns: *const ValueReference, nu: usize,
                knowns: *const ValueReference, nk: usize, seed: *const f64, ns: usize,
                sensitivity: *mut f64, nsens: usize,
            ) -> Status {
                // SAFETY: array lengths by the FMI contract.
                unsafe {
                    api::directional_derivative::<M>(
                        instance, "fmi3GetDirectionalDerivative", unknowns, nu, knowns, nk, seed, ns, sensitivity, nsens,
                    )
                }
            }
            $crate::__unsupported!(M, fmi3GetAdjointDerivative(u: *const ValueReference, nu: usize,
                k: *const ValueReference, nk: usize, seed: *const f64, ns: usize, sens: *mut f64, nsens: usize)
                "adjoint derivatives are not provided");
            $crate::__unsupported!(M, fmi3EnterConfigurationMode() "this FMU has no structural parameters");
            $crate::__unsupported!(M, fmi3ExitConfigurationMode() "this FMU has no structural parameters");
            $crate::__unsupported!(M, fmi3GetIntervalDecimal(vrs: *const ValueReference, nvr: usize, i: *mut f64, q: *mut IntervalQualifier) NO_CLOCKS);
            $crate::__unsupported!(M, fmi3GetIntervalFraction(vrs: *const ValueReference, nvr: usize, c: *mut u64, r: *mut u64, q: *mut IntervalQualifier) NO_CLOCKS);
            $crate::__unsupported!(M, fmi3GetShiftDecimal(vrs: *const ValueReference, nvr: usize, s: *mut f64) NO_CLOCKS);
            $crate::__unsupported!(M, fmi3GetShiftFraction(vrs: *const ValueReference, nvr: usize, c: *mut u64, r: *mut u64) NO_CLOCKS);
            $crate::__unsupported!(M, fmi3SetIntervalDecimal(vrs: *const ValueReference, nvr: usize, i: *const f64) NO_CLOCKS);
            $crate::__unsupported!(M, fmi3SetIntervalFraction(vrs: *const ValueReference, nvr: usize, c: *const u64, r: *const u64) NO_CLOCKS);
            $crate::__unsupported!(M, fmi3SetShiftDecimal(vrs: *const ValueReference, nvr: usize, s: *const f64) NO_CLOCKS);
            $crate::__unsupported!(M, fmi3SetShiftFraction(vrs: *const ValueReference, nvr: usize, c: *const u64, r: *const u64) NO_CLOCKS);
            $crate::__unsupported!(M, fmi3EnterEventMode() NO_EVENTS);
            $crate::__unsupported!(M, fmi3EvaluateDiscreteStates() NO_EVENTS);
            $crate::__unsupported!(M, fmi3UpdateDiscreteStates(a: *mut bool, b: *mut bool, c: *mut bool, d: *mut bool,
                e: *mut bool, t: *mut f64) NO_EVENTS);
            $crate::__unsupported!(M, fmi3EnterStepMode() "Step Mode is entered by fmi3ExitInitializationMode (no event mode)");
            $crate::__unsupported!(M, fmi3GetOutputDerivatives(vrs: *const ValueReference, nvr: usize, orders: *const i32,
                values: *mut f64, nv: usize) "output derivatives are not provided (maxOutputDerivativeOrder = 0)");
            $crate::__unsupported!(M, fmi3ActivateModelPartition(clock: ValueReference, t: f64) NO_CLOCKS);
            $crate::__unsupported!(M, fmi3EnterContinuousTimeMode() NO_ME);
            $crate::__unsupported!(M, fmi3CompletedIntegratorStep(no_set: bool, enter: *mut bool, term: *mut bool) NO_ME);
            $crate::__unsupported!(M, fmi3SetTime(t: f64) NO_ME);
            $crate::__unsupported!(M, fmi3SetContinuousStates(x: *const f64, n: usize) NO_ME);
            $crate::__unsupported!(M, fmi3GetContinuousStateDerivatives(dx: *mut f64, n: usize) NO_ME);
            $crate::__unsupported!(M, fmi3GetEventIndicators(z: *mut f64, n: usize) NO_ME);
            $crate::__unsupported!(M, fmi3GetContinuousStates(x: *mut f64, n: usize) NO_ME);
            $crate::__unsupported!(M, fmi3GetNominalsOfContinuousStates(x: *mut f64, n: usize) NO_ME);
            $crate::__unsupported!(M, fmi3GetNumberOfEventIndicators(n: *mut usize) NO_ME);
            $crate::__unsupported!(M, fmi3GetNumberOfContinuousStates(n: *mut usize) NO_ME);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3DoStep(
                instance: Instance, current: f64, h: f64, _no_set_prior: bool,
                event_handling_needed: *mut bool, terminate_simulation: *mut bool,
                early_return: *mut bool, last_successful_time: *mut f64,
            ) -> Status {
                // SAFETY: the output pointers come from the importer (FMI contract).
                unsafe {
                    api::do_step::<M>(instance, "fmi3DoStep", current, h, event_handling_needed,
                        terminate_simulation, early_return, last_successful_time)
                }
            }

            // Keeps the unused-import lint quiet where a model has no such type.
            #[allow(dead_code)]
            fn _types(_: *mut c_void) {}
        }

        $crate::__export_fmi2!($m);
    };
}

/// The 44 `fmi2*` symbols of FMI 2.0 (Co-Simulation; the Model Exchange
/// ones refuse), from the same bodies as the FMI 3 ones: one library
/// serves both the FMI 2 and the FMI 3 FMU.
#[doc(hidden)]
#[macro_export]
macro_rules! __export_fmi2 {
    ($m:ident) => {
        /// The 44 exported `fmi2*` functions.
        pub mod fmi2_exports {
            #![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
            use std::ffi::c_char;
            use $crate::ffi::fmi2::*;
            use $crate::ffi::{FmiString, FmuState, Instance, Status, ValueReference};
            use $crate::instance as api;
            type M = super::$m;
            /// The model these functions export (for tests and fuzz targets).
            pub type Model = super::$m;

            const NO_ME: &str = "this FMU is Co-Simulation only";
            const NO_ASYNC: &str = "fmi2DoStep always completes: there is no pending step";

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
                c"default".as_ptr()
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetVersion() -> *const c_char {
                c"2.0".as_ptr()
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: Component, on: Boolean, n: usize, categories: *const FmiString,
            ) -> Status {
                // SAFETY: the importer passes n category strings (FMI contract).
                unsafe { api::set_debug_logging::<M>(c, "fmi2SetDebugLogging", on != 0, n, categories) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(
                name: FmiString, fmu_type: FmuType, guid: FmiString, resource_location: FmiString,
                functions: *const CallbackFunctions, _visible: Boolean, logging_on: Boolean,
            ) -> Component {
                // SAFETY: strings NULL or NUL-terminated, functions valid (FMI contract).
                unsafe { api::fmi2::instantiate::<M>(name, fmu_type, guid, resource_location, functions, logging_on) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: Component) {
                // SAFETY: the importer passes a handle of ours or NULL (FMI contract).
                unsafe { api::free_instance::<M>(c) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: Component, _tolerance_defined: Boolean, _tolerance: f64, start_time: f64,
                stop_time_defined: Boolean, stop_time: f64,
            ) -> Status {
                // SAFETY: the importer passes a handle of ours or NULL (FMI contract).
                unsafe { api::fmi2::setup_experiment::<M>(c, start_time, stop_time_defined, stop_time) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Component) -> Status {
                // SAFETY: the importer passes a handle of ours or NULL (FMI contract).
                unsafe { api::fmi2::enter_initialization_mode::<M>(c) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Component) -> Status {
                // SAFETY: as above.
                unsafe { api::exit_initialization_mode::<M>(c, "fmi2ExitInitializationMode") }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2Terminate(c: Component) -> Status {
                // SAFETY: as above.
                unsafe { api::terminate::<M>(c, "fmi2Terminate") }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2Reset(c: Component) -> Status {
                // SAFETY: as above.
                unsafe { api::reset::<M>(c, "fmi2Reset") }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetReal(
                c: Component, vr: *const ValueReference, nvr: usize, value: *mut f64,
            ) -> Status {
                // SAFETY: nvr elements in each array (FMI contract).
                unsafe { api::get_scalars::<M, f64>(c, "fmi2GetReal", vr, nvr, value, nvr) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetReal(
                c: Component, vr: *const ValueReference, nvr: usize, value: *const f64,
            ) -> Status {
                // SAFETY: as above.
                unsafe { api::set_scalars::<M, f64>(c, "fmi2SetReal", vr, nvr, value, nvr) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: Component, vr: *const ValueReference, nvr: usize, value: *mut Integer,
            ) -> Status {
                // SAFETY: as above.
                unsafe { api::fmi2::get_integers::<M>(c, vr, nvr, value) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: Component, vr: *const ValueReference, nvr: usize, value: *const Integer,
            ) -> Status {
                // SAFETY: as above.
                unsafe { api::fmi2::set_integers::<M>(c, vr, nvr, value) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: Component, _vr: *const ValueReference, nvr: usize, _value: *mut Boolean,
            ) -> Status {
                // SAFETY: the importer passes a handle of ours or NULL (FMI contract).
                unsafe { api::no_variables_of_type::<M>(c, "fmi2GetBoolean", nvr, true) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: Component, _vr: *const ValueReference, nvr: usize, _value: *const Boolean,
            ) -> Status {
                // SAFETY: as above.
                unsafe { api::no_variables_of_type::<M>(c, "fmi2SetBoolean", nvr, false) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetString(
                c: Component, vr: *const ValueReference, nvr: usize, value: *mut FmiString,
            ) -> Status {
                // SAFETY: nvr elements in each array (FMI contract).
                unsafe { api::get_strings::<M>(c, "fmi2GetString", vr, nvr, value, nvr) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetString(
                c: Component, vr: *const ValueReference, nvr: usize, value: *const FmiString,
            ) -> Status {
                // SAFETY: as above.
                unsafe { api::set_strings::<M>(c, "fmi2SetString", vr, nvr, value, nvr) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(c: Component, state: *mut FmuState) -> Status {
                // SAFETY: the importer's pointers (FMI contract), checked inside.
                unsafe { api::get_fmu_state::<M>(c, "fmi2GetFMUstate", state) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(c: Component, state: FmuState) -> Status {
                // SAFETY: as above.
                unsafe { api::set_fmu_state::<M>(c, "fmi2SetFMUstate", state) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(c: Component, state: *mut FmuState) -> Status {
                // SAFETY: as above.
                unsafe { api::free_fmu_state::<M>(c, "fmi2FreeFMUstate", state) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: Component, state: FmuState, size: *mut usize,
            ) -> Status {
                // SAFETY: as above.
                unsafe { api::serialized_size::<M>(c, "fmi2SerializedFMUstateSize", state, size) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: Component, state: FmuState, bytes: *mut Byte, size: usize,
            ) -> Status {
                // SAFETY: as above; fmi2Byte is a C char, read as a byte.
                unsafe { api::serialize::<M>(c, "fmi2SerializeFMUstate", state, bytes.cast(), size) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: Component, bytes: *const Byte, size: usize, state: *mut FmuState,
            ) -> Status {
                // SAFETY: as above.
                unsafe { api::deserialize::<M>(c, "fmi2DeSerializeFMUstate", bytes.cast(), size, state) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: Component, unknowns: *const ValueReference, nu: usize,
                knowns: *const ValueReference, nk: usize, dv_known: *const f64, dv_unknown: *mut f64,
            ) -> Status {
                // SAFETY: nk seeds and nu sensitivities (FMI contract).
                unsafe {
                    api::directional_derivative::<M>(
                        c, "fmi2GetDirectionalDerivative", unknowns, nu, knowns, nk, dv_known, nk,
                        dv_unknown, nu,
                    )
                }
            }

            $crate::__unsupported!(M, fmi2EnterEventMode() NO_ME);
            $crate::__unsupported!(M, fmi2NewDiscreteStates(info: *mut EventInfo) NO_ME);
            $crate::__unsupported!(M, fmi2EnterContinuousTimeMode() NO_ME);
            $crate::__unsupported!(M, fmi2CompletedIntegratorStep(no_set: Boolean, enter: *mut Boolean,
                term: *mut Boolean) NO_ME);
            $crate::__unsupported!(M, fmi2SetTime(t: f64) NO_ME);
            $crate::__unsupported!(M, fmi2SetContinuousStates(x: *const f64, n: usize) NO_ME);
            $crate::__unsupported!(M, fmi2GetDerivatives(dx: *mut f64, n: usize) NO_ME);
            $crate::__unsupported!(M, fmi2GetEventIndicators(z: *mut f64, n: usize) NO_ME);
            $crate::__unsupported!(M, fmi2GetContinuousStates(x: *mut f64, n: usize) NO_ME);
            $crate::__unsupported!(M, fmi2GetNominalsOfContinuousStates(x: *mut f64, n: usize) NO_ME);
            $crate::__unsupported!(M, fmi2SetRealInputDerivatives(vr: *const ValueReference, nvr: usize,
                order: *const Integer, value: *const f64)
                "input derivatives are not used (canInterpolateInputs = false)");
            $crate::__unsupported!(M, fmi2GetRealOutputDerivatives(vr: *const ValueReference, nvr: usize,
                order: *const Integer, value: *mut f64)
                "output derivatives are not provided (maxOutputDerivativeOrder = 0)");
            $crate::__unsupported!(M, fmi2CancelStep() NO_ASYNC);
            $crate::__unsupported!(M, fmi2GetStatus(s: StatusKind, value: *mut Status) NO_ASYNC);
            $crate::__unsupported!(M, fmi2GetIntegerStatus(s: StatusKind, value: *mut Integer) NO_ASYNC);
            $crate::__unsupported!(M, fmi2GetStringStatus(s: StatusKind, value: *mut FmiString) NO_ASYNC);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealStatus(c: Component, s: StatusKind, value: *mut f64) -> Status {
                // SAFETY: the importer's pointer (FMI contract), checked inside.
                unsafe { api::fmi2::get_real_status::<M>(c, s, value) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(c: Component, s: StatusKind, value: *mut Boolean) -> Status {
                // SAFETY: as above.
                unsafe { api::fmi2::get_boolean_status::<M>(c, s, value) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2DoStep(
                c: Component, current: f64, h: f64, _no_set_prior: Boolean,
            ) -> Status {
                // SAFETY: the importer passes a handle of ours or NULL (FMI contract).
                unsafe { api::fmi2::do_step::<M>(c, current, h) }
            }

            // Keeps the unused-import lint quiet.
            #[allow(dead_code)]
            fn _types(_: Instance) {}
        }
    };
}
