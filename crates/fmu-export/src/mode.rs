//! The states of an instance (its own module: both the instance and the
//! snapshot that copies it name them).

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
    /// After a panic was caught in a call: the instance may be half
    /// updated, so only fmi3Reset, fmi3SetFMUState and fmi3FreeInstance
    /// are allowed.
    Poisoned,
}
