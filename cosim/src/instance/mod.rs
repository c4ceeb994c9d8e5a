//! One instance of a loaded FMU, FMI 2.0 or 3.0 behind one interface: safe calls, each
//! checked, errors carrying the FMU's own log messages.
//!
//! The version's C API is behind one pair of traits (`version`: `FmiImport` instantiates,
//! `FmiInstance` makes each call), implemented by `fmi2` and `fmi3`, which only
//! translate; what a status means, the errors and the log ([`LogBuffer`]) are written once
//! here.
//!
//! The C instance lives in a shared [`Handle`] that the instance and its saved FMU states
//! hold: a [`SavedState`] frees itself (fmi2FreeFMUstate, fmi3FreeFMUState) when dropped,
//! and the C instance is freed (fmi2FreeInstance, fmi3FreeInstance) after the instance and
//! all its states are gone. Every call goes through the handle's lock, so a state dropped
//! on another thread never races a call of the instance.
//!
//! FMI 3.0's step: a request to terminate ends the run after the complete step;
//! fmi3Discard, whose out-arguments the standard leaves undefined, and an early return,
//! which was not allowed, are errors.

pub(crate) mod fmi2;
pub(crate) mod fmi3;
mod log;
pub(crate) mod version;

pub use log::{cosim_log_sink, LogBuffer};

use crate::error::{Error, Result};
use crate::fmu::Fmu;
use crate::values::Values;
use fmi_description::{FmiVersion, VarType};
use std::ffi::{c_void, CString};
use std::mem::ManuallyDrop;
use std::sync::{Arc, Mutex};
use version::{FmiInstance, Outcome, Refused, Status, Stepped};

/// The C instance and what must outlive it (the log buffer, the name), shared by an
/// instance and its saved states; the C instance is freed when the last holder is gone.
struct Handle {
    // freed first, in `drop`: before the instance count goes down (a second instance of a
    // once-per-process FMU must not exist beside it) and before the log it may log into and
    // the FMU whose library it calls
    instance: ManuallyDrop<Mutex<Box<dyn FmiInstance>>>,
    log: Box<LogBuffer>,
    _name_c: CString,
    fmu: Arc<Fmu>,
}

impl Handle {
    /// Runs `f` with the C instance, holding the lock.
    fn call<T>(&self, f: impl FnOnce(&mut dyn FmiInstance) -> T) -> T {
        let mut i = self.instance.lock().unwrap_or_else(|e| e.into_inner());
        f(&mut **i)
    }
}

impl Drop for Handle {
    fn drop(&mut self) {
        // SAFETY: the field is not used again; the other fields are dropped after it.
        unsafe { ManuallyDrop::drop(&mut self.instance) };
        count_down(&self.fmu);
    }
}

/// One live instance of `fmu` fewer, where they are counted
/// (canBeInstantiatedOnlyOncePerProcess).
fn count_down(fmu: &Fmu) {
    if fmu.md.only_once_per_process {
        fmu.instances
            .fetch_sub(1, std::sync::atomic::Ordering::SeqCst);
    }
}

/// A live FMU instance (freed when it and its saved states are dropped).
pub struct Instance {
    handle: Arc<Handle>,
    name: String,
    time: f64,
    /// The experiment's start and stop time, for fmi3EnterInitializationMode.
    experiment: (f64, Option<f64>),
}

/// How a communication step ended.
#[must_use]
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StepEnd {
    /// The step completed (OK or Warning).
    Completed,
    /// The FMU asks to terminate: FMI 2.0 fmi2DoStep returned fmi2Discard with
    /// fmi2GetBooleanStatus(fmi2Terminated) true, FMI 3.0 fmi3DoStep set
    /// terminateSimulation.
    Terminated {
        /// The step reached its end (FMI 3.0: fmi3OK or fmi3Warning); false when it is
        /// incomplete (FMI 2.0: fmi2Discard).
        completed: bool,
        /// fmi2LastSuccessfulTime or fmi3DoStep's lastSuccessfulTime, when reported.
        last_successful_time: Option<f64>,
    },
}

impl std::fmt::Debug for Instance {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Instance")
            .field("name", &self.name)
            .finish()
    }
}

/// A saved FMU state of an instance: it belongs to that instance and is freed
/// (fmi2FreeFMUstate, fmi3FreeFMUState) when dropped.
pub struct SavedState {
    handle: Arc<Handle>,
    state: *mut c_void,
}

// SAFETY: the state is an opaque block of the instance's FMU, used and freed only through
// the handle's lock.
unsafe impl Send for SavedState {}

impl std::fmt::Debug for SavedState {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SavedState")
            .field("state", &self.state)
            .finish()
    }
}

impl SavedState {
    /// Frees the state now; the status (None if it was freed before).
    fn release(&mut self) -> Option<Status> {
        if self.state.is_null() {
            return None;
        }
        let state = &mut self.state;
        // SAFETY: the state came from this instance's get-state function, not freed yet.
        let s = self.handle.call(|i| unsafe { i.free_state(state) });
        self.state = std::ptr::null_mut();
        Some(s)
    }
}

impl Drop for SavedState {
    fn drop(&mut self) {
        // a failure is in the instance's log; there is nobody to return it to
        let _ = self.release();
    }
}

/// C strings of `values`; the error names a value with a NUL.
fn c_strings(values: &[String]) -> Result<Vec<CString>> {
    values
        .iter()
        .map(|s| {
            CString::new(s.as_str())
                .map_err(|_| Error::InvalidArgument(format!("string value {s:?} contains NUL")))
        })
        .collect()
}

impl Instance {
    /// A new co-simulation instance of `fmu` named `name` (fmi2Instantiate, or
    /// fmi3InstantiateCoSimulation without event mode or early return), its log messages
    /// collected.
    pub fn new(fmu: &Arc<Fmu>, name: &str) -> Result<Instance> {
        let fmu = fmu.clone();
        if fmu.md.only_once_per_process
            && fmu
                .instances
                .fetch_add(1, std::sync::atomic::Ordering::SeqCst)
                > 0
        {
            count_down(&fmu);
            return Err(Error::Unsupported {
                component: fmu.path.display().to_string(),
                message:
                    "the FMU declares canBeInstantiatedOnlyOncePerProcess and already has an instance"
                        .into(),
            });
        }
        let made = Self::instantiate(&fmu, name);
        if made.is_err() {
            count_down(&fmu);
        }
        made
    }

    /// The C instance of `fmu` called `name` (counted by [`Instance::new`]).
    fn instantiate(fmu: &Arc<Fmu>, name: &str) -> Result<Instance> {
        let log = Box::<LogBuffer>::default();
        let name_c = CString::new(name)
            .map_err(|_| Error::InvalidArgument(format!("instance name {name:?} contains NUL")))?;
        let token = CString::new(fmu.md.guid.clone())
            .map_err(|_| Error::InvalidArgument("guid contains NUL".into()))?;
        let instance = match fmu.library.instantiate(&name_c, &token, &log)? {
            Ok(instance) => instance,
            Err(call) => {
                let error = Error::Fmu {
                    component: name.to_string(),
                    call,
                    status: "NULL",
                    time: 0.0,
                    log: log.error_log(),
                };
                return Err(error);
            }
        };
        Ok(Instance {
            handle: Arc::new(Handle {
                instance: ManuallyDrop::new(Mutex::new(instance)),
                log,
                _name_c: name_c,
                fmu: fmu.clone(),
            }),
            name: name.to_string(),
            time: 0.0,
            experiment: (0.0, None),
        })
    }

    /// Instance name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The FMU this is an instance of.
    pub fn fmu(&self) -> &Arc<Fmu> {
        &self.handle.fmu
    }

    /// The FMI version of its FMU.
    pub fn version(&self) -> FmiVersion {
        self.handle.fmu.md.fmi_version
    }

    /// Every message logged so far (status, category, text).
    pub fn messages(&self) -> Vec<(u32, String, String)> {
        self.handle.log.messages()
    }

    fn error_log(&self) -> String {
        self.handle.log.error_log()
    }

    /// Runs `f` with the C instance (under the handle's lock).
    fn call<T>(&self, f: impl FnOnce(&mut dyn FmiInstance) -> T) -> T {
        self.handle.call(f)
    }

    /// Makes the call `f` and checks its status.
    fn checked_call(&self, f: impl FnOnce(&mut dyn FmiInstance) -> Status) -> Result<()> {
        let s = self.call(f);
        self.check(s)
    }

    /// Makes the call `f`, which may be refused, and checks it.
    fn refusable_call(&self, f: impl FnOnce(&mut dyn FmiInstance) -> Outcome) -> Result<()> {
        let s = self.call(f);
        self.checked(s)
    }

    /// Ok for OK and Warning (the same numbers in both versions), else the error of the
    /// call.
    fn check(&self, status: Status) -> Result<()> {
        if status.code <= 1 {
            return Ok(());
        }
        let names = self.call(|i| i.status_names());
        Err(Error::Fmu {
            component: self.name.clone(),
            call: status.call,
            status: names
                .get(status.code as usize)
                .copied()
                .unwrap_or("an unknown status"),
            time: self.time,
            log: self.error_log(),
        })
    }

    /// The check of a call that may have been refused.
    fn checked(&self, outcome: Outcome) -> Result<()> {
        let unsupported = |message: String| Error::Unsupported {
            component: self.name.clone(),
            message,
        };
        match outcome {
            Ok(s) => self.check(s),
            Err(Refused::Count { call, nvr, count }) => Err(unsupported(format!(
                "{call} of {nvr} value reference(s) with {count} value(s): FMI 2.0 transfers one value per value reference"
            ))),
            Err(Refused::Type(ty)) => {
                Err(unsupported(format!("FMI 2.0 has no {} values", ty.name())))
            }
            Err(Refused::NoConfigurationMode(call)) => Err(unsupported(format!(
                "FMI 2.0 has no configuration mode ({call})"
            ))),
            Err(Refused::NotExported(call)) => Err(unsupported(format!(
                "the FMU does not export {call}, needed to set a structural parameter"
            ))),
        }
    }

    /// The experiment: fmi2SetupExperiment (no tolerance) in FMI 2.0; in FMI 3.0 the start
    /// and stop time are kept for fmi3EnterInitializationMode.
    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<()> {
        self.time = start;
        self.experiment = (start, stop);
        match self.call(|i| i.setup_experiment(start, stop)) {
            Some(s) => self.check(s),
            None => Ok(()),
        }
    }

    /// fmi3EnterConfigurationMode (FMI 3.0, from the instantiated state: structural
    /// parameters may then be set).
    pub fn enter_configuration_mode(&mut self) -> Result<()> {
        self.refusable_call(|i| i.enter_configuration_mode())
    }

    /// fmi3ExitConfigurationMode (back to the instantiated state).
    pub fn exit_configuration_mode(&mut self) -> Result<()> {
        self.refusable_call(|i| i.exit_configuration_mode())
    }

    /// fmi2EnterInitializationMode, or fmi3EnterInitializationMode with the experiment's
    /// start and stop time (no tolerance).
    pub fn enter_initialization_mode(&mut self) -> Result<()> {
        let (start, stop) = self.experiment;
        self.checked_call(|i| i.enter_initialization_mode(start, stop))
    }

    /// fmi2ExitInitializationMode, fmi3ExitInitializationMode (to step mode: no event mode).
    pub fn exit_initialization_mode(&mut self) -> Result<()> {
        self.checked_call(|i| i.exit_initialization_mode())
    }

    /// One communication step from `t` by `h`. A request to terminate ends the step as
    /// [`StepEnd::Terminated`]; a discarded step without one is an error (a fixed-step
    /// master cannot retry it with a smaller step), an early return (not allowed) too.
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<StepEnd> {
        self.time = t;
        let step_error = |message: String| Error::Step {
            component: self.name.clone(),
            message,
        };
        match self.call(|i| i.do_step(t, h)) {
            Stepped::NotComputed => Err(step_error(format!(
                "fmi3DoStep returned fmi3Discard at t = {t} s: the step was not computed, and the fixed-step master cannot retry it with a smaller one; try a smaller --step{}",
                self.error_log()
            ))),
            Stepped::Discarded {
                terminated: Some(true),
                last_successful_time,
            } => Ok(StepEnd::Terminated {
                completed: false,
                last_successful_time,
            }),
            Stepped::Discarded { terminated, .. } => Err(step_error(format!(
                "fmi2DoStep returned fmi2Discard at t = {t} s without asking to terminate (fmi2Terminated {}): the fixed-step master cannot retry the step with a smaller one; try a smaller --step{}",
                if terminated.is_some() { "false" } else { "not reported" },
                self.error_log()
            ))),
            Stepped::Returned {
                status,
                terminate,
                early_return,
                last_successful_time,
            } => {
                self.check(status)?;
                if early_return {
                    return Err(step_error(format!(
                        "fmi3DoStep returned early at t = {} s although early return was not allowed (earlyReturnAllowed = false)",
                        last_successful_time.unwrap_or(t)
                    )));
                }
                self.time = t + h;
                Ok(if terminate {
                    StepEnd::Terminated {
                        completed: true,
                        last_successful_time,
                    }
                } else {
                    StepEnd::Completed
                })
            }
        }
    }

    /// fmi2Terminate, fmi3Terminate.
    pub fn terminate(&mut self) -> Result<()> {
        self.checked_call(|i| i.terminate())
    }

    /// fmi2Reset, fmi3Reset.
    pub fn reset(&mut self) -> Result<()> {
        self.checked_call(|i| i.reset())
    }

    /// Float64 values (fmi2GetReal, fmi3GetFloat64): `values` holds them all, an array's
    /// in row-major order (in 2.0 one per value reference).
    pub fn get_real(&mut self, vr: &[u32], values: &mut [f64]) -> Result<()> {
        self.refusable_call(|i| i.get_float64(vr, values))
    }

    /// Sets Float64 values (fmi2SetReal, fmi3SetFloat64), counted as in [`Instance::get_real`].
    pub fn set_real(&mut self, vr: &[u32], values: &[f64]) -> Result<()> {
        self.refusable_call(|i| i.set_float64(vr, values))
    }

    /// `count` values of type `ty` of the variables `vr` (their sizes summed), read in
    /// one call.
    pub fn get_values(&mut self, ty: VarType, vr: &[u32], count: usize) -> Result<Values> {
        let mut out = Values::zeros(ty, count);
        self.refusable_call(|i| i.get(vr, &mut out))?;
        Ok(out)
    }

    /// Sets `values` on the variables `vr` (their sizes summed), in one call.
    pub fn set_values(&mut self, vr: &[u32], values: &Values) -> Result<()> {
        let strings = match values {
            Values::String(v) => c_strings(v)?,
            _ => vec![],
        };
        self.refusable_call(|i| i.set(vr, values, &strings))
    }

    /// Saves the FMU state (needs canGetAndSetFMUstate/canGetAndSetFMUState): a state of
    /// this instance, freed when dropped.
    pub fn get_state(&mut self) -> Result<SavedState> {
        if !self.fmu().md.can_get_and_set_state {
            return Err(Error::Unsupported {
                component: self.name.clone(),
                message: "the FMU cannot get and set its state".into(),
            });
        }
        let mut state: *mut c_void = std::ptr::null_mut();
        self.checked_call(|i| i.get_state(&mut state))?;
        Ok(SavedState {
            handle: self.handle.clone(),
            state,
        })
    }

    /// Restores a saved state; `time` is the time it was saved at.
    pub fn set_state(&mut self, state: &SavedState, time: f64) -> Result<()> {
        if !Arc::ptr_eq(&state.handle, &self.handle) || state.state.is_null() {
            return Err(Error::InvalidArgument(format!(
                "{}: the FMU state belongs to another instance or was freed",
                self.name
            )));
        }
        let st = state.state;
        // SAFETY: a state of this instance, not freed.
        self.checked_call(|i| unsafe { i.set_state(st) })?;
        self.time = time;
        Ok(())
    }

    /// Frees a saved state now, reporting its status (dropping the state frees it too).
    pub fn free_state(&mut self, mut state: SavedState) -> Result<()> {
        match state.release() {
            Some(s) => self.check(s),
            None => Ok(()),
        }
    }
}
