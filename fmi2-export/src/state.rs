//! The FMI 2.0 co-simulation instance state machine (standard section 4.2.4, Figure 9).
//!
//! Each `fmi2*` function is allowed in a set of states; a call outside them returns
//! `fmi2Error` with a logged message and leaves the state unchanged. `fmi2DoStep` is
//! synchronous here, so `stepInProgress` and `stepCanceled` are never entered.

use fmu_export::instance::Call;

/// Instance state.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum State {
    /// After fmi2Instantiate or fmi2Reset.
    Instantiated,
    /// Between fmi2EnterInitializationMode and fmi2ExitInitializationMode.
    InitializationMode,
    /// Initialised and ready for fmi2DoStep ("slaveInitialized/stepComplete").
    StepComplete,
    /// A step returned fmi2Discard.
    StepFailed,
    /// After fmi2Terminate.
    Terminated,
    /// A function returned fmi2Error: only get, FMU-state restore, reset and free are allowed.
    Error,
    /// A function returned fmi2Fatal (e.g. a caught panic): only free is allowed.
    Fatal,
}

/// The exported functions whose admissibility depends on the state.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Func {
    /// fmi2SetDebugLogging.
    SetDebugLogging,
    /// fmi2SetupExperiment.
    SetupExperiment,
    /// fmi2EnterInitializationMode.
    EnterInitializationMode,
    /// fmi2ExitInitializationMode.
    ExitInitializationMode,
    /// fmi2Terminate.
    Terminate,
    /// fmi2Reset.
    Reset,
    /// fmi2GetReal/Integer/Boolean/String.
    Get,
    /// fmi2SetReal/Integer/Boolean/String.
    Set,
    /// fmi2GetFMUstate, fmi2SetFMUstate, fmi2FreeFMUstate, serialisation.
    FmuState,
    /// fmi2GetDirectionalDerivative.
    DirectionalDerivative,
    /// fmi2SetRealInputDerivatives.
    SetInputDerivatives,
    /// fmi2GetRealOutputDerivatives.
    GetOutputDerivatives,
    /// fmi2DoStep.
    DoStep,
    /// fmi2CancelStep.
    CancelStep,
    /// fmi2GetStatus and its typed variants.
    GetStatus,
}

impl Func {
    /// The C name, for messages.
    pub fn c_name(self) -> &'static str {
        match self {
            Func::SetDebugLogging => "fmi2SetDebugLogging",
            Func::SetupExperiment => "fmi2SetupExperiment",
            Func::EnterInitializationMode => "fmi2EnterInitializationMode",
            Func::ExitInitializationMode => "fmi2ExitInitializationMode",
            Func::Terminate => "fmi2Terminate",
            Func::Reset => "fmi2Reset",
            Func::Get => "fmi2Get*",
            Func::Set => "fmi2Set*",
            Func::FmuState => "fmi2*FMUstate",
            Func::DirectionalDerivative => "fmi2GetDirectionalDerivative",
            Func::SetInputDerivatives => "fmi2SetRealInputDerivatives",
            Func::GetOutputDerivatives => "fmi2GetRealOutputDerivatives",
            Func::DoStep => "fmi2DoStep",
            Func::CancelStep => "fmi2CancelStep",
            Func::GetStatus => "fmi2Get*Status",
        }
    }

    /// The function as the shared guard sees it: its group and its C name.
    pub fn call(self) -> Call<Func> {
        Call {
            func: self,
            name: self.c_name(),
        }
    }
}

/// True if the standard allows calling `func` in `state`.
pub fn allowed(func: Func, state: State) -> bool {
    use State::*;
    match func {
        Func::SetDebugLogging => state != Fatal,
        Func::SetupExperiment | Func::EnterInitializationMode => state == Instantiated,
        Func::ExitInitializationMode => state == InitializationMode,
        Func::Terminate => matches!(state, StepComplete | StepFailed),
        Func::Reset => state != Fatal,
        Func::Get | Func::FmuState | Func::GetOutputDerivatives => {
            matches!(
                state,
                InitializationMode | StepComplete | StepFailed | Terminated | Error
            ) || (func == Func::FmuState && state == Instantiated)
        }
        Func::Set | Func::SetInputDerivatives => {
            matches!(state, Instantiated | InitializationMode | StepComplete)
        }
        Func::DirectionalDerivative => matches!(
            state,
            InitializationMode | StepComplete | StepFailed | Terminated | Error
        ),
        Func::DoStep => state == StepComplete,
        Func::CancelStep => false,
        Func::GetStatus => matches!(state, StepComplete | StepFailed | Terminated),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn do_step_only_after_initialisation() {
        assert!(!allowed(Func::DoStep, State::Instantiated));
        assert!(!allowed(Func::DoStep, State::InitializationMode));
        assert!(allowed(Func::DoStep, State::StepComplete));
        assert!(!allowed(Func::DoStep, State::Terminated));
        assert!(!allowed(Func::DoStep, State::Error));
    }

    #[test]
    fn fatal_allows_nothing_but_free() {
        for f in [
            Func::Get,
            Func::Set,
            Func::Reset,
            Func::FmuState,
            Func::DoStep,
        ] {
            assert!(!allowed(f, State::Fatal), "{f:?}");
        }
        assert!(allowed(Func::Reset, State::Error));
        assert!(allowed(Func::Get, State::Error));
    }
}
