//! What an FMU crate gives the layer: its identity ([`ModelInfo`]), its
//! units and terminals, and the [`Model`] trait (parameter checks, build,
//! the step, the commit and the saved state).

use crate::variables::{Values, Variable};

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
