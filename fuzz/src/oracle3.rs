//! An independent model of the FMI 3.0 co-simulation state machine, written from the
//! standard and not from the export layer's `fmi3-export/src/state.rs`:
//!
//! - FMI 3.0, section 2.3 "State Machine and Semantics" (`docs/2_3_common_states.adoc` of
//!   modelica/fmi-standard): the super state *FMU State Setable* (fmi3SetDebugLogging,
//!   fmi3Reset, fmi3FreeInstance and the FMU-state functions in every one of its states;
//!   "If any function called in super state FMU State Setable returns fmi3Error, the FMU
//!   enters state Terminated"; fmi3Fatal leaves it), the states Instantiated,
//!   Configuration Mode, Initialization Mode, the super state Initialized (fmi3Terminate),
//!   Event Mode, Reconfiguration Mode and Terminated with the "Allowed Function Calls" of
//!   each;
//! - section 4.2 "State Machine for Co-Simulation" (`docs/4_2_co-simulation_api.adoc`, the
//!   figure `state-machine-co-simulation.svg`): Step Mode (fmi3Get/Set, fmi3DoStep,
//!   fmi3EnterEventMode, fmi3EnterConfigurationMode), Step Discarded (entered when
//!   fmi3DoStep returns fmi3Discard, left with fmi3EnterStepMode or fmi3Terminate);
//! - section 2.2.3 "Status Returned by Functions": fmi3Discard leaves the FMU "in the same
//!   state as before the call"; "When detecting illegal arguments or a function call not
//!   allowed in the current state according to the respective state machine, the FMU must
//!   return fmi3Error"; after fmi3Fatal "it is not allowed to call any other function".
//!
//! Intermediate Update Mode is left out: only the FMU enters it, from inside fmi3DoStep,
//! through a callback the harness never passes. The Step Mode rule "Calling
//! fmi3Get{VariableType} is not allowed after fmi3Set{VariableType} without calling
//! fmi3DoStep in between" is left out as well: the standard gives it so that an FMU *may*
//! avoid double buffering; an FMU that serves such a get breaks nothing.
//!
//! As in the FMI 2.0 oracle ([`crate::oracle`]), an fmi3Error may leave the instance in
//! its state (a refused call: the project's documented choice) or move it to Terminated
//! (the standard's rule), so the model keeps the *set* of states the instance may be in. A
//! call is forbidden when no state of the set admits it; an FMU that answers such a call
//! with anything but fmi3Error (fmi3Fatal aside) breaks the standard.

use crate::states::{StateList, StateSet};
use fmi_sys::fmi3 as ffi;

/// A state of the standard's co-simulation state machine.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum State {
    /// After fmi3InstantiateCoSimulation or fmi3Reset.
    Instantiated,
    /// fmi3EnterConfigurationMode from Instantiated (structural parameters).
    ConfigurationMode,
    /// Between fmi3EnterInitializationMode and fmi3ExitInitializationMode.
    InitializationMode,
    /// Event Mode (only with eventModeUsed).
    EventMode,
    /// Step Mode: communication points.
    StepMode,
    /// fmi3DoStep returned fmi3Discard.
    StepDiscarded,
    /// fmi3EnterConfigurationMode from Step or Event Mode (tunable structural parameters).
    ReconfigurationMode,
    /// After fmi3Terminate, or after a call returned fmi3Error.
    Terminated,
    /// A call returned fmi3Fatal.
    Fatal,
}

const ALL: [State; 9] = [
    State::Instantiated,
    State::ConfigurationMode,
    State::InitializationMode,
    State::EventMode,
    State::StepMode,
    State::StepDiscarded,
    State::ReconfigurationMode,
    State::Terminated,
    State::Fatal,
];

/// A call, grouped as the standard's state descriptions list them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Call {
    /// fmi3SetDebugLogging.
    SetDebugLogging,
    /// fmi3EnterInitializationMode.
    EnterInitializationMode,
    /// fmi3ExitInitializationMode.
    ExitInitializationMode,
    /// fmi3EnterEventMode.
    EnterEventMode,
    /// fmi3EnterStepMode.
    EnterStepMode,
    /// fmi3EnterConfigurationMode.
    EnterConfigurationMode,
    /// fmi3ExitConfigurationMode.
    ExitConfigurationMode,
    /// fmi3Terminate.
    Terminate,
    /// fmi3Reset.
    Reset,
    /// fmi3Get{VariableType} (all thirteen).
    Get,
    /// fmi3Set{VariableType} (all thirteen).
    Set,
    /// fmi3GetFMUState, fmi3SetFMUState, fmi3FreeFMUState.
    FmuState,
    /// fmi3SerializedFMUStateSize, fmi3SerializeFMUState, fmi3DeserializeFMUState.
    SerializeFmuState,
    /// fmi3GetDirectionalDerivative.
    DirectionalDerivative,
    /// fmi3GetAdjointDerivative.
    AdjointDerivative,
    /// fmi3GetOutputDerivatives.
    GetOutputDerivatives,
    /// fmi3DoStep.
    DoStep,
    /// fmi3GetNumberOfVariableDependencies, fmi3GetVariableDependencies.
    VariableDependencies,
    /// fmi3UpdateDiscreteStates.
    UpdateDiscreteStates,
    /// fmi3EvaluateDiscreteStates.
    EvaluateDiscreteStates,
    /// fmi3GetClock, fmi3SetClock and the interval and shift functions.
    Clocks,
    /// The Model Exchange functions (fmi3SetTime, fmi3GetContinuousStates, …): never
    /// for a Co-Simulation instance.
    ModelExchange,
    /// fmi3ActivateModelPartition (Scheduled Execution): never for a Co-Simulation instance.
    ScheduledExecution,
}

/// What the model description declares and the instantiation asked for: the standard
/// forbids the functions of a capability that is not there, in every state.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Capabilities {
    /// eventModeUsed of fmi3InstantiateCoSimulation (possible only with hasEventMode).
    pub event_mode_used: bool,
    /// Some variable has causality="structuralParameter".
    pub structural_parameters: bool,
    /// Some structural parameter is tunable.
    pub tunable_structural_parameters: bool,
    /// canGetAndSetFMUState.
    pub get_set_state: bool,
    /// canSerializeFMUState.
    pub serialize_state: bool,
    /// providesDirectionalDerivatives.
    pub directional_derivatives: bool,
    /// providesAdjointDerivatives.
    pub adjoint_derivatives: bool,
    /// maxOutputDerivativeOrder > 0.
    pub output_derivatives: bool,
    /// providesPerElementDependencies.
    pub per_element_dependencies: bool,
    /// providesEvaluateDiscreteStates.
    pub evaluate_discrete_states: bool,
    /// Some variable is a Clock.
    pub clocks: bool,
}

/// The standard's table: may `call` be made in `state` of an instance with `caps`?
pub fn admits(call: Call, state: State, caps: &Capabilities) -> bool {
    use State::*;
    let s = state;
    // the super state FMU State Setable: every state but Fatal
    let setable = s != Fatal;
    match call {
        Call::SetDebugLogging | Call::Reset => setable,
        Call::FmuState => caps.get_set_state && setable,
        Call::SerializeFmuState => caps.serialize_state && setable,
        Call::VariableDependencies => caps.per_element_dependencies && setable,
        Call::EnterInitializationMode => s == Instantiated,
        Call::ExitInitializationMode => s == InitializationMode,
        Call::EnterEventMode => caps.event_mode_used && s == StepMode,
        // from Event Mode (2.3) and from Step Discarded (4.2, the figure)
        Call::EnterStepMode => matches!(s, EventMode | StepDiscarded),
        Call::EnterConfigurationMode => match s {
            Instantiated => caps.structural_parameters,
            StepMode | EventMode => caps.tunable_structural_parameters,
            _ => false,
        },
        Call::ExitConfigurationMode => matches!(s, ConfigurationMode | ReconfigurationMode),
        // the super state Initialized
        Call::Terminate => matches!(
            s,
            StepMode | StepDiscarded | EventMode | ReconfigurationMode
        ),
        Call::Get => matches!(s, InitializationMode | EventMode | StepMode | Terminated),
        Call::Set => matches!(
            s,
            Instantiated
                | ConfigurationMode
                | InitializationMode
                | EventMode
                | StepMode
                | ReconfigurationMode
        ),
        Call::DirectionalDerivative => {
            caps.directional_derivatives
                && matches!(s, InitializationMode | EventMode | StepMode | Terminated)
        }
        Call::AdjointDerivative => {
            caps.adjoint_derivatives
                && matches!(s, InitializationMode | EventMode | StepMode | Terminated)
        }
        Call::GetOutputDerivatives => caps.output_derivatives && matches!(s, StepMode | Terminated),
        Call::DoStep => s == StepMode,
        Call::UpdateDiscreteStates => s == EventMode,
        Call::EvaluateDiscreteStates => caps.evaluate_discrete_states && s == EventMode,
        Call::Clocks => caps.clocks && matches!(s, InitializationMode | EventMode),
        Call::ModelExchange | Call::ScheduledExecution => false,
    }
}

/// The state after `call` returned fmi3OK or fmi3Warning in `state`.
fn after_success(call: Call, state: State, caps: &Capabilities) -> State {
    match call {
        Call::EnterInitializationMode => State::InitializationMode,
        // "Changes the state to Event Mode (ME), Step Mode (CS)": Event Mode only when the
        // importer uses it
        Call::ExitInitializationMode if caps.event_mode_used => State::EventMode,
        Call::ExitInitializationMode | Call::EnterStepMode | Call::DoStep => State::StepMode,
        Call::EnterEventMode => State::EventMode,
        Call::EnterConfigurationMode if state == State::Instantiated => State::ConfigurationMode,
        Call::EnterConfigurationMode => State::ReconfigurationMode,
        Call::ExitConfigurationMode if state == State::ConfigurationMode => State::Instantiated,
        Call::ExitConfigurationMode => State::StepMode,
        Call::Terminate => State::Terminated,
        Call::Reset => State::Instantiated,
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
    pub fn admits(self, call: Call, caps: &Capabilities) -> bool {
        self.states().any(|s| admits(call, s, caps))
    }

    /// Does every state of the set admit `call`?
    pub fn all_admit(self, call: Call, caps: &Capabilities) -> bool {
        self.states().all(|s| admits(call, s, caps))
    }

    /// The set after `call` returned `status`; `restored` is the set an fmi3SetFMUState
    /// restores. `Err` describes a breach of the standard.
    pub fn after(
        self,
        call: Call,
        status: ffi::fmi3Status,
        restored: Option<Possible>,
        caps: &Capabilities,
    ) -> Result<Possible, String> {
        let forbidden = || {
            format!(
                "{call:?} returned status {status} in state(s) {:?}, in which the standard forbids it (it must return fmi3Error)",
                self.states().collect::<Vec<_>>()
            )
        };
        match status {
            ffi::fmi3Status_fmi3OK | ffi::fmi3Status_fmi3Warning => self
                .moved(
                    |s| admits(call, s, caps),
                    |s| after_success(call, s, caps),
                    restored,
                )
                .ok_or_else(forbidden),
            // "the FMU is in the same state as before the call"; fmi3DoStep: or Step
            // Discarded (4.2)
            ffi::fmi3Status_fmi3Discard => self
                .moved(|s| admits(call, s, caps), |s| s, None)
                .map(|next| match call {
                    Call::DoStep => next.with(State::StepDiscarded),
                    _ => next,
                })
                .ok_or_else(forbidden),
            ffi::fmi3Status_fmi3Error => {
                // refused and unchanged, or Terminated; Fatal stays Fatal
                Ok(if self.contains(State::Fatal) {
                    self
                } else {
                    self.with(State::Terminated)
                })
            }
            ffi::fmi3Status_fmi3Fatal => Ok(Possible::only(State::Fatal)),
            other => Err(format!(
                "{call:?} returned {other}, which is no fmi3Status (0..=4)"
            )),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const CS: Capabilities = Capabilities {
        event_mode_used: false,
        structural_parameters: false,
        tunable_structural_parameters: false,
        get_set_state: true,
        serialize_state: false,
        directional_derivatives: false,
        adjoint_derivatives: false,
        output_derivatives: false,
        per_element_dependencies: false,
        evaluate_discrete_states: false,
        clocks: false,
    };

    #[test]
    fn a_normal_run_and_a_refused_call() {
        let ok = ffi::fmi3Status_fmi3OK;
        let err = ffi::fmi3Status_fmi3Error;
        let p = Possible::only(State::Instantiated);
        assert!(p.after(Call::Get, ok, None, &CS).is_err());
        assert!(p.after(Call::DoStep, ok, None, &CS).is_err());
        let p = p.after(Call::DoStep, err, None, &CS).unwrap();
        assert!(p.contains(State::Instantiated) && p.contains(State::Terminated));
        let p = p
            .after(Call::EnterInitializationMode, ok, None, &CS)
            .unwrap();
        assert_eq!(p, Possible::only(State::InitializationMode));
        let p = p
            .after(Call::ExitInitializationMode, ok, None, &CS)
            .unwrap();
        assert_eq!(p, Possible::only(State::StepMode));
        // no event mode: fmi3EnterEventMode is forbidden in every state
        assert!(p.after(Call::EnterEventMode, ok, None, &CS).is_err());
        assert!(p
            .after(Call::DoStep, ffi::fmi3Status_fmi3Discard, None, &CS)
            .unwrap()
            .contains(State::StepDiscarded));
        let p = p.after(Call::Terminate, ok, None, &CS).unwrap();
        assert!(p.after(Call::Set, ok, None, &CS).is_err());
        assert!(p.after(Call::Get, ok, None, &CS).is_ok());
        let p = p
            .after(Call::Reset, ffi::fmi3Status_fmi3Fatal, None, &CS)
            .unwrap();
        assert!(p.after(Call::FmuState, ok, None, &CS).is_err());
        assert!(p.after(Call::Reset, 5, None, &CS).is_err());
    }

    #[test]
    fn the_capabilities_gate_their_functions() {
        let ok = ffi::fmi3Status_fmi3OK;
        for s in ALL {
            for call in [
                Call::SerializeFmuState,
                Call::DirectionalDerivative,
                Call::AdjointDerivative,
                Call::GetOutputDerivatives,
                Call::EnterConfigurationMode,
                Call::EnterEventMode,
                Call::Clocks,
                Call::ModelExchange,
                Call::ScheduledExecution,
                Call::VariableDependencies,
            ] {
                assert!(!admits(call, s, &CS), "{call:?} in {s:?}");
                assert!(Possible::only(s).after(call, ok, None, &CS).is_err());
            }
        }
        let with_events = Capabilities {
            event_mode_used: true,
            ..CS
        };
        let p = Possible::only(State::InitializationMode)
            .after(Call::ExitInitializationMode, ok, None, &with_events)
            .unwrap();
        assert_eq!(p, Possible::only(State::EventMode));
        let p = p
            .after(Call::EnterStepMode, ok, None, &with_events)
            .unwrap();
        assert_eq!(p, Possible::only(State::StepMode));
    }
}
