//! What an FMU instance is apart from its FMI version: the model, its value store, the
//! simulation time and the rules for setting a value. The shared instance shell
//! ([`crate::instance`]) holds a [`Session`] beside its version's state machine and logger,
//! so the model sees the same calls through either version.

use crate::logger::{Level, Logger};
use crate::variables::{Causality, Initial, Store, Value, Variability, VariableInfo};
use crate::version::Version;
use crate::{Context, Experiment, Model};
use std::any::Any;
use std::ffi::c_void;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// Why a call did not succeed.
#[derive(Debug, Clone, PartialEq)]
pub enum Failure {
    /// The arguments or the moment were wrong: nothing changed, the instance keeps its state.
    Refused(String),
    /// The model itself failed: the instance must enter its error state.
    Model(String),
}

impl From<String> for Failure {
    fn from(message: String) -> Failure {
        Failure::Refused(message)
    }
}

/// Where the instance is in its life, as far as setting a value is concerned.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    /// Instantiated, before initialisation.
    Instantiated,
    /// Between entering and leaving initialisation mode.
    Initialization,
    /// Initialised, between communication steps.
    Stepping,
    /// Terminated, failed, or any other state in which nothing may be set.
    Closed,
}

/// True if the standard allows setting `var` in `phase` (FMI 2.0 section 4.2.4, FMI 3.0
/// section 4.2.3, alike for the variables these FMUs have: before and during initialisation a
/// variable with a start value that is not constant; when stepping only inputs and tunable
/// parameters).
pub fn settable(var: &VariableInfo, phase: Phase) -> bool {
    match phase {
        Phase::Instantiated | Phase::Initialization => {
            var.variability != Variability::Constant
                && (matches!(var.initial, Initial::Exact | Initial::Approx)
                    || var.causality == Causality::Input)
                && var.causality != Causality::Independent
        }
        Phase::Stepping => {
            var.causality == Causality::Input
                || (var.causality == Causality::Parameter
                    && var.variability == Variability::Tunable)
        }
        Phase::Closed => false,
    }
}

/// Checks a value against what its variable admits: a finite real, within the declared
/// `min`/`max`. The message (`= 1e300 is outside …`) follows the value's name, which the
/// caller puts in front.
pub fn check_value(var: &VariableInfo, value: &Value) -> Result<(), String> {
    if let Value::Real(x) = value {
        if !x.is_finite() {
            return Err(format!("= {x} is not finite"));
        }
    }
    let numeric = match value {
        Value::Real(x) => Some(*x),
        Value::Integer(x) => Some(*x as f64),
        _ => None,
    };
    if let Some(x) = numeric {
        if var.min.is_some_and(|m| x < m) || var.max.is_some_and(|m| x > m) {
            return Err(format!(
                "= {x} is outside its declared range [{}, {}]",
                var.min.unwrap_or(f64::NEG_INFINITY),
                var.max.unwrap_or(f64::INFINITY)
            ));
        }
    }
    Ok(())
}

/// Runs `body`, turning a panic into its message (`Err`): no panic crosses an FFI boundary.
pub fn catch_panic<R>(body: impl FnOnce() -> R) -> Result<R, String> {
    catch_unwind(AssertUnwindSafe(body)).map_err(|panic| panic_text(&*panic))
}

fn panic_text(panic: &(dyn Any + Send)) -> String {
    panic
        .downcast_ref::<String>()
        .cloned()
        .or_else(|| panic.downcast_ref::<&str>().map(|s| s.to_string()))
        .unwrap_or_else(|| "unknown panic".to_string())
}

/// The version-independent part of an instance: the model, its values and the time.
#[derive(Clone)]
pub struct Session<M: Model> {
    /// What the model was told at instantiation.
    pub context: Context,
    /// Current values of every variable.
    pub store: Store,
    /// The model.
    pub model: M,
    /// Current simulation time (s).
    pub time: f64,
    /// Stop time of the experiment, if defined.
    pub stop_time: Option<f64>,
    /// True once the model has computed outputs for the current values.
    pub outputs_current: bool,
}

impl<M: Model> Session<M> {
    /// A fresh session holding the start values.
    pub fn new(context: Context) -> Result<Session<M>, String> {
        let model = M::new(&context)?;
        let variables = crate::description_of::<M>(context.description)
            .ok_or_else(|| {
                format!(
                    "the binary has no model description {}",
                    context.description
                )
            })?
            .variables;
        let mut store = Store::new(variables);
        store.apply_starts(&context.start_values)?;
        Ok(Session {
            context,
            store,
            model,
            time: 0.0,
            stop_time: None,
            outputs_current: false,
        })
    }

    /// Back to the start values (fmi2Reset, fmi3Reset).
    pub fn reset(&mut self) -> Result<(), String> {
        *self = Session::new(self.context.clone())?;
        Ok(())
    }

    /// Records the experiment's start and stop time (s), refusing a start that is not
    /// finite or a stop before the start.
    pub fn set_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), String> {
        if !start.is_finite() {
            return Err(format!("startTime {start} is not finite"));
        }
        if let Some(stop) = stop {
            if !(stop >= start) {
                return Err(format!("stopTime {stop} is before startTime {start}"));
            }
        }
        self.time = start;
        self.stop_time = stop;
        Ok(())
    }

    /// Brings the outputs up to date with the current parameters and inputs (outputs read
    /// during initialisation). A failure changes nothing: during initialisation the
    /// environment may still be setting values one at a time.
    pub fn refresh_outputs(&mut self) -> Result<(), String> {
        if !self.outputs_current || self.store.changed() {
            let experiment = Experiment {
                start_time: self.time,
                stop_time: self.stop_time,
            };
            self.model.initialize(&mut self.store, &experiment)?;
            self.store.clear_changed();
            self.outputs_current = true;
        }
        Ok(())
    }

    /// Logs the model's pending warnings (each once) through `logger`; true if there were
    /// any: the call then returns its version's Warning status.
    pub fn log_warnings<V: Version>(&mut self, logger: &Logger<V>) -> bool {
        let warnings = self.model.take_warnings();
        for w in &warnings {
            logger.log(Level::Warning, w);
        }
        !warnings.is_empty()
    }

    /// Leaves initialisation: the model checks its parameters and computes the outputs.
    pub fn initialize(&mut self) -> Result<(), Failure> {
        self.outputs_current = false;
        self.refresh_outputs().map_err(Failure::Model)
    }

    /// Checks every `(position, value)` against `phase` and its variable's range, then
    /// writes them all; nothing is written if one is refused. `name(i)` is how messages call
    /// value `i` (the variable's name in FMI 2.0, an array element's in FMI 3.0) and
    /// `state` the instance's state: both only formatted for a refusal.
    pub fn set(
        &mut self,
        values: &[(usize, Value)],
        phase: Phase,
        name: impl Fn(usize) -> String,
        state: &dyn std::fmt::Debug,
    ) -> Result<(), String> {
        for (i, (pos, value)) in values.iter().enumerate() {
            let var = &self.store.variables()[*pos];
            if !settable(var, phase) {
                return Err(format!(
                    "variable {} (causality {:?}, variability {:?}) cannot be set in state {state:?}",
                    name(i),
                    var.causality,
                    var.variability
                ));
            }
            check_value(var, value).map_err(|why| format!("{} {why}", name(i)))?;
        }
        for (pos, value) in values {
            self.store.put_at(*pos, value.clone());
        }
        Ok(())
    }

    /// One communication step from `t` by `h` (s, > 0); `t` must be the current time, and
    /// `t + h` not beyond a stop time the experiment defined.
    pub fn step(&mut self, t: f64, h: f64) -> Result<(), Failure> {
        if !(h > 0.0) || !h.is_finite() {
            return Err(Failure::Refused(format!(
                "communicationStepSize {h} must be positive and finite"
            )));
        }
        let tol = 1e-9 * self.time.abs().max(1.0);
        if !((t - self.time).abs() <= tol) {
            return Err(Failure::Refused(format!(
                "currentCommunicationPoint {t} does not match the FMU time {} (restore an FMU state to go back)",
                self.time
            )));
        }
        if let Some(stop) = self.stop_time {
            // the standards: computing past a defined stop time is an error
            if t + h > stop + 1e-9 * stop.abs().max(1.0) {
                return Err(Failure::Refused(format!(
                    "the step from {t} s by {h} s ends past the stopTime {stop} s of the experiment"
                )));
            }
        }
        self.model
            .do_step(&mut self.store, self.time, h)
            .map_err(Failure::Model)?;
        self.store.clear_changed();
        self.time = t + h;
        Ok(())
    }
}

/// A saved FMU state: the instance's state-machine state `S` and a deep copy of its
/// session.
struct Snapshot<M: Model, S> {
    state: S,
    session: Session<M>,
}

/// The refusal of an FMU state the instance did not hand out (or has freed).
const NOT_OURS: &str = "the FMU state is not a state of this instance (or was freed)";

/// The FMU states an instance handed out (fmi2GetFMUstate, fmi3GetFMUState) and the
/// importer has not freed, owned by the instance: freeing the instance frees them ("frees
/// all the allocated memory", both standards). An importer's pointer is only compared with
/// them by address, never read, so a freed or foreign one is an error, not undefined
/// behaviour.
pub struct SavedStates<M: Model, S> {
    states: Vec<Box<Snapshot<M, S>>>,
}

impl<M: Model, S: Copy> Default for SavedStates<M, S> {
    fn default() -> Self {
        SavedStates { states: Vec::new() }
    }
}

impl<M: Model, S: Copy> SavedStates<M, S> {
    /// Where `p` is among the states (None: not one of them).
    fn find(&self, p: *mut c_void) -> Option<usize> {
        let p = p as *const Snapshot<M, S>;
        self.states.iter().position(|s| std::ptr::eq(&**s, p))
    }

    /// Saves `state` and `session` into `*out`: a new FMU state if `*out` is NULL, else the
    /// one it points to (one of this instance's), updated in place.
    ///
    /// # Safety
    /// `out` null or valid for one read and write.
    pub unsafe fn save(
        &mut self,
        out: *mut *mut c_void,
        state: S,
        session: &Session<M>,
    ) -> Result<(), String> {
        if out.is_null() {
            return Err("the FMU state pointer is NULL".into());
        }
        let snap = Snapshot {
            state,
            session: session.clone(),
        };
        // SAFETY: `out` is valid per the caller.
        let current = unsafe { *out };
        if current.is_null() {
            self.states.push(Box::new(snap));
            let b = self.states.last().expect("just pushed");
            // SAFETY: as above.
            unsafe { *out = &**b as *const Snapshot<M, S> as *mut c_void };
        } else {
            let i = self.find(current).ok_or(NOT_OURS)?;
            *self.states[i] = snap;
        }
        Ok(())
    }

    /// The state-machine state and a copy of the session saved in `s`.
    pub fn restore(&self, s: *mut c_void) -> Result<(S, Session<M>), String> {
        if s.is_null() {
            return Err("the FMU state is NULL".into());
        }
        let snap = &self.states[self.find(s).ok_or(NOT_OURS)?];
        Ok((snap.state, snap.session.clone()))
    }

    /// Frees the FMU state `*s` and sets it to NULL (nothing if either pointer is NULL).
    ///
    /// # Safety
    /// `s` null or valid for one read and write.
    pub unsafe fn free(&mut self, s: *mut *mut c_void) -> Result<(), String> {
        // SAFETY: `s` is valid per the caller.
        if s.is_null() || unsafe { (*s).is_null() } {
            return Ok(());
        }
        let i = self.find(unsafe { *s }).ok_or(NOT_OURS)?;
        self.states.swap_remove(i);
        // SAFETY: as above.
        unsafe { *s = std::ptr::null_mut() };
        Ok(())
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
            min: Some(-1.0),
            max: Some(1.0),
        }
    }

    #[test]
    fn fixed_parameter_settable_only_before_initialisation_ends() {
        let p = var(Causality::Parameter, Variability::Fixed, Initial::Exact);
        assert!(settable(&p, Phase::Instantiated));
        assert!(settable(&p, Phase::Initialization));
        assert!(!settable(&p, Phase::Stepping));
        let t = var(Causality::Parameter, Variability::Tunable, Initial::Exact);
        assert!(settable(&t, Phase::Stepping));
    }

    #[test]
    fn outputs_never_settable_inputs_always() {
        let y = var(
            Causality::Output,
            Variability::Continuous,
            Initial::Calculated,
        );
        let u = var(Causality::Input, Variability::Continuous, Initial::Exact);
        for phase in [Phase::Instantiated, Phase::Initialization, Phase::Stepping] {
            assert!(!settable(&y, phase));
            assert!(settable(&u, phase));
        }
        assert!(!settable(&u, Phase::Closed));
    }

    #[test]
    fn values_outside_their_range_or_not_finite_are_refused_by_name() {
        let u = var(Causality::Input, Variability::Continuous, Initial::Exact);
        assert!(check_value(&u, &Value::Real(0.5)).is_ok());
        for bad in [2.0, -1.5, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let e = check_value(&u, &Value::Real(bad)).unwrap_err();
            assert!(e.starts_with(&format!("= {bad} is ")), "{e}");
        }
    }
}
