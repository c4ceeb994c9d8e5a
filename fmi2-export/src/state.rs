//! The FMI 2.0 co-simulation instance state machine (standard section 4.2.4, Figure 9).
//!
//! Each `fmi2*` function is allowed in a set of states; a call outside them returns
//! `fmi2Error` with a logged message and leaves the state unchanged. `fmi2DoStep` is
//! synchronous here, so `stepInProgress` and `stepCanceled` are never entered.

use crate::variables::{Causality, Initial, Variability, VariableInfo};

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

/// Why a set is refused, or `None` if the standard allows setting `var` in `state`
/// (FMI 2.0 section 4.2.4: before and during initialisation a variable with a start value
/// that is not constant; after initialisation only inputs and tunable parameters).
pub fn set_refusal(var: &VariableInfo, state: State) -> Option<String> {
    let ok = match state {
        State::Instantiated | State::InitializationMode => {
            var.variability != Variability::Constant
                && (matches!(var.initial, Initial::Exact | Initial::Approx)
                    || var.causality == Causality::Input)
                && var.causality != Causality::Independent
        }
        State::StepComplete => {
            var.causality == Causality::Input
                || (var.causality == Causality::Parameter
                    && var.variability == Variability::Tunable)
        }
        _ => false,
    };
    if ok {
        None
    } else {
        Some(format!(
            "variable {} (causality {:?}, variability {:?}) cannot be set in state {:?}",
            var.name, var.causality, var.variability, state
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::variables::{Kind, Start};

    fn var(causality: Causality, variability: Variability, initial: Initial) -> VariableInfo {
        VariableInfo {
            name: "x",
            vr: 1,
            kind: Kind::Real,
            causality,
            variability,
            initial,
            start: Start::Real(0.0),
            min: None,
            max: None,
        }
    }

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

    #[test]
    fn fixed_parameter_settable_only_before_initialisation_ends() {
        let p = var(Causality::Parameter, Variability::Fixed, Initial::Exact);
        assert!(set_refusal(&p, State::Instantiated).is_none());
        assert!(set_refusal(&p, State::InitializationMode).is_none());
        assert!(set_refusal(&p, State::StepComplete).is_some());
        let t = var(Causality::Parameter, Variability::Tunable, Initial::Exact);
        assert!(set_refusal(&t, State::StepComplete).is_none());
    }

    #[test]
    fn outputs_never_settable_inputs_always() {
        let y = var(
            Causality::Output,
            Variability::Continuous,
            Initial::Calculated,
        );
        let u = var(Causality::Input, Variability::Continuous, Initial::Exact);
        for s in [
            State::Instantiated,
            State::InitializationMode,
            State::StepComplete,
        ] {
            assert!(set_refusal(&y, s).is_some());
            assert!(set_refusal(&u, s).is_none());
        }
        assert!(set_refusal(&u, State::Terminated).is_some());
    }
}
