//! Which call each state allows: one table, as the Reference FMUs' `MASK_`
//! block is, read by every FMI 3 and FMI 2 body through `instance::run`.
//! `tests/states.rs` walks it against the standard's state machine (and
//! every call against a live instance in every state).

use crate::mode::Mode;

/// The calls as the state machine tells them apart. An FMI 3 and an FMI 2
/// function of the same role are one call (fmi3DoStep and fmi2DoStep are
/// [`Call::DoStep`]); every typed getter is [`Call::GetValues`], every
/// typed setter [`Call::SetValues`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Call {
    /// fmi3SetDebugLogging, fmi2SetDebugLogging.
    SetDebugLogging,
    /// fmi2SetupExperiment (FMI 3 gives its times to EnterInitializationMode).
    SetupExperiment,
    /// fmi3EnterInitializationMode, fmi2EnterInitializationMode.
    EnterInitializationMode,
    /// fmi3ExitInitializationMode, fmi2ExitInitializationMode.
    ExitInitializationMode,
    /// fmi3DoStep, fmi2DoStep.
    DoStep,
    /// fmi3Terminate, fmi2Terminate.
    Terminate,
    /// fmi3Reset, fmi2Reset.
    Reset,
    /// fmi3Get{Float64, Int64, ...}, fmi2Get{Real, Integer, ...}.
    GetValues,
    /// fmi3Set{Float64, Int64, ...}, fmi2Set{Real, Integer, ...}.
    SetValues,
    /// fmi3GetDirectionalDerivative, fmi2GetDirectionalDerivative.
    GetDirectionalDerivative,
    /// fmi2Get{Real, Boolean, ...}Status.
    GetStatus,
    /// fmi3GetFMUState, fmi2GetFMUstate.
    GetFmuState,
    /// fmi3SetFMUState, fmi2SetFMUstate.
    SetFmuState,
    /// fmi3FreeFMUState, fmi2FreeFMUstate.
    FreeFmuState,
    /// fmi3SerializedFMUStateSize, fmi2SerializedFMUstateSize.
    SerializedFmuStateSize,
    /// fmi3SerializeFMUState, fmi2SerializeFMUstate.
    SerializeFmuState,
    /// fmi3DeserializeFMUState, fmi2DeserializeFMUstate.
    DeserializeFmuState,
    /// A function this layer does not support (Model Exchange, clocks,
    /// Configuration Mode, ...): refused in every state with its reason.
    Unsupported,
}

impl Call {
    /// Every call, for the tests that walk the table.
    pub const ALL: [Call; 18] = [
        Call::SetDebugLogging,
        Call::SetupExperiment,
        Call::EnterInitializationMode,
        Call::ExitInitializationMode,
        Call::DoStep,
        Call::Terminate,
        Call::Reset,
        Call::GetValues,
        Call::SetValues,
        Call::GetDirectionalDerivative,
        Call::GetStatus,
        Call::GetFmuState,
        Call::SetFmuState,
        Call::FreeFmuState,
        Call::SerializedFmuStateSize,
        Call::SerializeFmuState,
        Call::DeserializeFmuState,
        Call::Unsupported,
    ];

    /// The states in which the call may run (any other: fmi3Error, "not
    /// allowed in … mode"). The table.
    pub const fn allowed(self) -> &'static [Mode] {
        use Mode::*;
        match self {
            Call::SetupExperiment | Call::EnterInitializationMode => &[Instantiated],
            Call::ExitInitializationMode => &[Initialization],
            Call::DoStep => &[Step],
            // Also from Initialization Mode: an importer that gives up
            // there (a refused exit) terminates before it frees.
            Call::Terminate => &[Initialization, Step],
            // The model is built at EnterInitializationMode: nothing to
            // read before; after fmi3Terminate the values stay readable.
            Call::GetValues => &[Initialization, Step, Terminated],
            // Nothing to set once terminated: no step follows.
            Call::SetValues => &[Instantiated, Initialization, Step],
            Call::GetDirectionalDerivative => &[Initialization, Step],
            // The calls that bring a poisoned instance back.
            Call::Reset | Call::SetFmuState | Call::FreeFmuState => {
                &[Instantiated, Initialization, Step, Terminated, Poisoned]
            }
            Call::SetDebugLogging
            | Call::GetStatus
            | Call::GetFmuState
            | Call::SerializedFmuStateSize
            | Call::SerializeFmuState
            | Call::DeserializeFmuState
            | Call::Unsupported => &[Instantiated, Initialization, Step, Terminated],
        }
    }
}
