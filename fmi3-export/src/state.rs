//! The FMI 3.0 co-simulation instance state machine (standard section 2.3, the common
//! states and their allowed calls, and 4.2, co-simulation), for an FMU without event mode,
//! clocks or structural parameters:
//! `fmi3ExitInitializationMode` goes straight to Step Mode, and Configuration, Event,
//! Step Discarded, Reconfiguration and Intermediate Update Mode are never entered.
//!
//! A call outside its states returns `fmi3Error` with a logged message and leaves the state
//! unchanged (as the 2.0 layer does; the standard would move to Terminated). A model failure
//! moves the instance to `Error`, which admits what the standard's Terminated admits (get,
//! FMU state, reset, free), a caught panic to `Fatal` (only free).

use fmu_export::instance::Call;

/// Instance state.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum State {
    /// After fmi3InstantiateCoSimulation or fmi3Reset.
    Instantiated,
    /// Between fmi3EnterInitializationMode and fmi3ExitInitializationMode.
    InitializationMode,
    /// Initialised, ready for fmi3DoStep.
    StepMode,
    /// After fmi3Terminate.
    Terminated,
    /// A call failed inside the model (fmi3Error).
    Error,
    /// A call panicked (fmi3Fatal).
    Fatal,
}

/// The exported functions, grouped by the states that admit them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Func {
    /// fmi3SetDebugLogging.
    SetDebugLogging,
    /// fmi3EnterInitializationMode.
    EnterInitializationMode,
    /// fmi3ExitInitializationMode.
    ExitInitializationMode,
    /// fmi3Terminate.
    Terminate,
    /// fmi3Reset.
    Reset,
    /// fmi3Get{Type}.
    Get,
    /// fmi3Set{Type}.
    Set,
    /// fmi3GetFMUState, fmi3SetFMUState, fmi3FreeFMUState.
    FmuState,
    /// fmi3DoStep.
    DoStep,
    /// A function of an interface or capability this FMU does not provide.
    Unsupported,
}

impl Func {
    /// The function as the shared guard sees it: its group and the C name `name`.
    pub fn named(self, name: &'static str) -> Call<Func> {
        Call { func: self, name }
    }
}

/// True if the standard allows calling `func` in `state`.
pub fn allowed(func: Func, state: State) -> bool {
    use State::*;
    match func {
        Func::SetDebugLogging | Func::Reset | Func::Unsupported => state != Fatal,
        Func::EnterInitializationMode => state == Instantiated,
        Func::ExitInitializationMode => state == InitializationMode,
        Func::Terminate | Func::DoStep => state == StepMode,
        Func::Get => matches!(state, InitializationMode | StepMode | Terminated | Error),
        Func::Set => matches!(state, Instantiated | InitializationMode | StepMode),
        Func::FmuState => state != Fatal,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn do_step_only_in_step_mode() {
        for s in [
            State::Instantiated,
            State::InitializationMode,
            State::Terminated,
            State::Error,
            State::Fatal,
        ] {
            assert!(!allowed(Func::DoStep, s), "{s:?}");
        }
        assert!(allowed(Func::DoStep, State::StepMode));
    }

    #[test]
    fn no_get_before_initialisation_and_nothing_after_a_panic() {
        assert!(!allowed(Func::Get, State::Instantiated));
        assert!(allowed(Func::Get, State::InitializationMode));
        assert!(allowed(Func::Get, State::Error));
        for f in [
            Func::Get,
            Func::Set,
            Func::Reset,
            Func::FmuState,
            Func::DoStep,
        ] {
            assert!(!allowed(f, State::Fatal), "{f:?}");
        }
        assert!(!allowed(Func::Set, State::Terminated));
        assert!(allowed(Func::Reset, State::Error));
    }
}
