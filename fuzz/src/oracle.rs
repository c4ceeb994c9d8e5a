//! An independent model of the FMI 2.0 co-simulation state machine (standard section
//! 4.2.4, the table of admissible calls per state), written from the standard and not from
//! the export layer's `state.rs`.
//!
//! Since an `fmi2Error` may leave the instance in its state (a refused call: the project's
//! documented choice) or move it to the `error` state (the standard's general rule), the
//! model keeps the *set* of states the instance may be in. A call is forbidden when no state
//! of the set admits it; an FMU that answers such a call with `fmi2OK` or `fmi2Warning`
//! breaks the standard.

use crate::states::{StateList, StateSet};
use fmi_sys::fmi2 as ffi;

/// A state of the standard's co-simulation state machine.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum State {
    /// After fmi2Instantiate or fmi2Reset.
    Instantiated,
    /// Between fmi2EnterInitializationMode and fmi2ExitInitializationMode.
    InitializationMode,
    /// slaveInitialized, stepComplete.
    StepComplete,
    /// An asynchronous step is running (fmi2DoStep returned fmi2Pending).
    StepInProgress,
    /// fmi2DoStep returned fmi2Discard.
    StepFailed,
    /// fmi2CancelStep was called.
    StepCanceled,
    /// After fmi2Terminate.
    Terminated,
    /// A call returned fmi2Error.
    Error,
    /// A call returned fmi2Fatal.
    Fatal,
}

const ALL: [State; 9] = [
    State::Instantiated,
    State::InitializationMode,
    State::StepComplete,
    State::StepInProgress,
    State::StepFailed,
    State::StepCanceled,
    State::Terminated,
    State::Error,
    State::Fatal,
];

/// A call, as the standard's table lists them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Call {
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
    /// fmi2GetFMUstate, fmi2SetFMUstate, fmi2FreeFMUstate and the serialisation functions.
    FmuState,
    /// fmi2GetDirectionalDerivative.
    DirectionalDerivative,
    /// fmi2SetRealInputDerivatives.
    SetRealInputDerivatives,
    /// fmi2GetRealOutputDerivatives.
    GetRealOutputDerivatives,
    /// fmi2DoStep.
    DoStep,
    /// fmi2CancelStep.
    CancelStep,
    /// fmi2GetStatus and its typed variants.
    GetStatus,
}

/// The standard's table: may `call` be made in `state`?
pub fn admits(call: Call, state: State) -> bool {
    use State::*;
    let s = state;
    match call {
        Call::SetDebugLogging => s != Fatal,
        Call::SetupExperiment | Call::EnterInitializationMode => s == Instantiated,
        Call::ExitInitializationMode => s == InitializationMode,
        Call::Terminate => matches!(s, StepComplete | StepFailed),
        Call::Reset | Call::FmuState => !matches!(s, StepInProgress | Fatal),
        Call::Get | Call::DirectionalDerivative => {
            !matches!(s, Instantiated | StepInProgress | Fatal)
        }
        Call::Set | Call::SetRealInputDerivatives => {
            matches!(s, Instantiated | InitializationMode | StepComplete)
        }
        Call::GetRealOutputDerivatives => {
            matches!(
                s,
                StepComplete | StepFailed | StepCanceled | Terminated | Error
            )
        }
        Call::DoStep => s == StepComplete,
        Call::CancelStep => s == StepInProgress,
        Call::GetStatus => matches!(s, StepComplete | StepInProgress | StepFailed | Terminated),
    }
}

/// The state after `call` returned a success status in `state`.
fn after_success(call: Call, state: State) -> State {
    match call {
        Call::EnterInitializationMode => State::InitializationMode,
        Call::ExitInitializationMode | Call::DoStep => State::StepComplete,
        Call::Terminate => State::Terminated,
        Call::Reset => State::Instantiated,
        Call::CancelStep => State::StepCanceled,
        _ => state,
    }
}

impl StateList for State {
    const ALL: &'static [State] = &ALL;
}

/// The set of states the instance may be in.
pub type Possible = StateSet<State>;

impl Possible {
    /// Does some state of the set admit `call`?
    pub fn admits(self, call: Call) -> bool {
        self.states().any(|s| admits(call, s))
    }

    /// The set after `call` returned `status`; `restored` is the set an fmi2SetFMUstate
    /// restores. `Err` describes a breach of the standard.
    pub fn after(
        self,
        call: Call,
        status: ffi::fmi2Status,
        restored: Option<Possible>,
    ) -> Result<Possible, String> {
        match status {
            ffi::fmi2Status_fmi2OK | ffi::fmi2Status_fmi2Warning => self
                .moved(|s| admits(call, s), |s| after_success(call, s), restored)
                .ok_or_else(|| {
                    format!(
                        "{call:?} returned success (status {status}) in state(s) {:?}, which the standard's table forbids",
                        self.states().collect::<Vec<_>>()
                    )
                }),
            ffi::fmi2Status_fmi2Discard => Ok(if call == Call::DoStep && self.admits(call) {
                Possible::only(State::StepFailed)
            } else {
                self
            }),
            ffi::fmi2Status_fmi2Error => Ok(self.with(State::Error)),
            ffi::fmi2Status_fmi2Fatal => Ok(Possible::only(State::Fatal)),
            ffi::fmi2Status_fmi2Pending => Err(format!(
                "{call:?} returned fmi2Pending from an FMU that cannot run asynchronously"
            )),
            other => Err(format!("{call:?} returned the undefined status {other}")),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_refused_call_keeps_both_readings_and_a_success_narrows_them() {
        let p = Possible::only(State::Instantiated);
        assert!(p.after(Call::DoStep, ffi::fmi2Status_fmi2OK, None).is_err());
        let p = p
            .after(Call::DoStep, ffi::fmi2Status_fmi2Error, None)
            .unwrap();
        assert!(p.contains(State::Instantiated) && p.contains(State::Error));
        let p = p
            .after(Call::EnterInitializationMode, ffi::fmi2Status_fmi2OK, None)
            .unwrap();
        assert_eq!(p, Possible::only(State::InitializationMode));
        let p = p
            .after(Call::Reset, ffi::fmi2Status_fmi2Fatal, None)
            .unwrap();
        assert!(p.after(Call::Get, ffi::fmi2Status_fmi2OK, None).is_err());
    }
}
