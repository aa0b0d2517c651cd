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

pub mod calls;
mod export;
pub mod ffi;
pub mod instance;
pub mod mode;
pub mod model;
pub mod state;
pub mod variables;
pub mod xml;

pub use instance::Instance;
pub use model::{
    identity, Model, ModelInfo, Point, Terminal, TerminalMember, UnitDefinition, LOG_CATEGORIES,
};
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
