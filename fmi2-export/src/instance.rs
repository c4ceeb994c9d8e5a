//! One FMU instance and the generic bodies of every exported `fmi2*` function.
//!
//! The [`crate::export_fmu`] macro defines the C symbols and forwards to these functions.
//! Every body runs inside [`guard`], which checks the component pointer and the state
//! machine and catches panics: a panic is logged and returned as `fmi2Fatal`, and the
//! instance then only accepts `fmi2FreeInstance`.

use crate::logger::{Level, Logger};
use crate::state::{allowed, set_refusal, Func, State};
use crate::variables::{Kind, Store, Value};
use crate::{Context, Experiment, Model};
use fmi_sys::fmi2 as ffi;
use std::ffi::{c_char, c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

const OK: ffi::fmi2Status = ffi::fmi2Status_fmi2OK;
const WARNING: ffi::fmi2Status = ffi::fmi2Status_fmi2Warning;
const DISCARD: ffi::fmi2Status = ffi::fmi2Status_fmi2Discard;
const ERROR: ffi::fmi2Status = ffi::fmi2Status_fmi2Error;
const FATAL: ffi::fmi2Status = ffi::fmi2Status_fmi2Fatal;

/// Everything an instance holds; `fmi2Component` points to one of these.
pub struct Instance<M: Model> {
    context: Context,
    logger: Logger,
    state: State,
    store: Store,
    model: M,
    /// Current simulation time (s).
    time: f64,
    /// Stop time from fmi2SetupExperiment, if defined.
    stop_time: Option<f64>,
    /// True once the model has computed outputs for the current values.
    outputs_current: bool,
    /// Strings handed out by fmi2GetString (valid until the next call).
    string_buffer: Vec<CString>,
}

/// A saved FMU state (fmi2GetFMUstate): a deep copy of everything that evolves.
struct Snapshot<M: Model> {
    state: State,
    store: Store,
    model: M,
    time: f64,
    outputs_current: bool,
}

/// Result of a function body: status on success, message on error.
type Outcome = Result<ffi::fmi2Status, String>;

impl<M: Model> Instance<M> {
    /// Logs a refused or failed call. A refused call (bad arguments, wrong state) changes
    /// nothing; a failure inside the model has already moved the instance to `Error`.
    fn fail(&mut self, func: Func, message: &str) -> ffi::fmi2Status {
        self.logger
            .log(Level::Error, &format!("{}: {message}", func.c_name()));
        ERROR
    }

    /// Marks a failure inside the model: the instance enters the `Error` state.
    fn model_failed(&mut self, message: String) -> String {
        self.state = State::Error;
        message
    }

    /// Logs the model's pending warnings; `fmi2Warning` if there were any, else `fmi2OK`.
    fn report_warnings(&mut self) -> ffi::fmi2Status {
        let warnings = self.model.take_warnings();
        for w in &warnings {
            self.logger.log(Level::Warning, w);
        }
        if warnings.is_empty() {
            OK
        } else {
            WARNING
        }
    }

    /// Brings the outputs up to date with the current parameters and inputs
    /// (needed when outputs are read during initialisation).
    fn refresh_outputs(&mut self) -> Result<(), String> {
        if self.state == State::InitializationMode
            && (!self.outputs_current || self.store.changed())
        {
            let experiment = Experiment {
                start_time: self.time,
                stop_time: self.stop_time,
            };
            // a failure here is reported but changes nothing: during initialisation the
            // environment may still be setting values one at a time
            self.model.initialize(&mut self.store, &experiment)?;
            self.store.clear_changed();
            self.outputs_current = true;
        }
        Ok(())
    }
}

/// Runs `body` for the instance behind `c` if `func` is allowed in its state.
///
/// # Safety
/// `c` must be null or a pointer returned by [`instantiate`] for the same `M` and not freed.
pub unsafe fn guard<M: Model>(
    c: ffi::fmi2Component,
    func: Func,
    body: impl FnOnce(&mut Instance<M>) -> Outcome,
) -> ffi::fmi2Status {
    if c.is_null() {
        return ERROR;
    }
    // SAFETY: the caller guarantees `c` came from `instantiate::<M>`.
    let inst = unsafe { &mut *(c as *mut Instance<M>) };
    if !allowed(func, inst.state) {
        let message = format!("not allowed in state {:?}", inst.state);
        return inst.fail(func, &message);
    }
    if inst.logger.traces_calls() {
        inst.logger.log(Level::Call, func.c_name());
    }
    match catch_unwind(AssertUnwindSafe(|| body(&mut *inst))) {
        Ok(Ok(status)) => status,
        Ok(Err(message)) => inst.fail(func, &message),
        Err(panic) => {
            let what = panic
                .downcast_ref::<String>()
                .map(String::as_str)
                .or_else(|| panic.downcast_ref::<&str>().copied())
                .unwrap_or("unknown panic");
            inst.logger.log(
                Level::Fatal,
                &format!("{}: internal error (panic): {what}", func.c_name()),
            );
            inst.state = State::Fatal;
            FATAL
        }
    }
}

unsafe fn c_str<'a>(p: *const c_char) -> Option<&'a str> {
    if p.is_null() {
        None
    } else {
        // SAFETY: the caller passes a NUL-terminated string per the FMI standard.
        unsafe { CStr::from_ptr(p) }.to_str().ok()
    }
}

/// fmi2Instantiate: checks type and GUID; returns null (after logging) on any problem.
///
/// # Safety
/// Pointer arguments must follow the FMI 2.0 standard (NUL-terminated strings or null,
/// `functions` null or valid for the call).
pub unsafe fn instantiate<M: Model>(
    instance_name: ffi::fmi2String,
    fmu_type: ffi::fmi2Type,
    guid: ffi::fmi2String,
    resource_location: ffi::fmi2String,
    functions: *const ffi::fmi2CallbackFunctions,
    _visible: ffi::fmi2Boolean,
    logging_on: ffi::fmi2Boolean,
) -> ffi::fmi2Component {
    let result = catch_unwind(|| {
        let (callback, environment) = if functions.is_null() {
            (None, std::ptr::null_mut())
        } else {
            // SAFETY: non-null, valid for this call per the standard.
            let f = unsafe { &*functions };
            (f.logger, f.componentEnvironment)
        };
        let name = unsafe { c_str(instance_name) }.unwrap_or("").to_string();
        let logger = Logger::new(callback, environment, &name, logging_on != 0);
        let refuse = |message: String| {
            logger.log(Level::Error, &format!("fmi2Instantiate: {message}"));
            std::ptr::null_mut()
        };
        if instance_name.is_null() || name.is_empty() {
            return refuse("instanceName must be a non-empty string".into());
        }
        if fmu_type != ffi::fmi2Type_fmi2CoSimulation {
            return refuse(format!(
                "{} supports only co-simulation (fmuType {fmu_type} requested)",
                M::MODEL_IDENTIFIER
            ));
        }
        match unsafe { c_str(guid) } {
            Some(g) if g == M::GUID => {}
            other => {
                return refuse(format!(
                    "fmuGUID {other:?} does not match this binary's {} (modelDescription.xml and binary are from different builds)",
                    M::GUID
                ))
            }
        }
        let context = Context {
            instance_name: name,
            resource_location: unsafe { c_str(resource_location) }.map(str::to_string),
        };
        let model = match M::new(&context) {
            Ok(m) => m,
            Err(e) => return refuse(e),
        };
        let inst = Box::new(Instance {
            store: Store::new(M::variables()),
            context,
            logger,
            state: State::Instantiated,
            model,
            time: 0.0,
            stop_time: None,
            outputs_current: false,
            string_buffer: Vec::new(),
        });
        Box::into_raw(inst) as ffi::fmi2Component
    });
    result.unwrap_or(std::ptr::null_mut())
}

/// fmi2FreeInstance.
///
/// # Safety
/// `c` null or from [`instantiate`] for `M`, not used afterwards.
pub unsafe fn free_instance<M: Model>(c: ffi::fmi2Component) {
    if !c.is_null() {
        let _ = catch_unwind(|| drop(unsafe { Box::from_raw(c as *mut Instance<M>) }));
    }
}

/// fmi2SetDebugLogging.
///
/// # Safety
/// As [`guard`]; `categories` holds `n` C strings.
pub unsafe fn set_debug_logging<M: Model>(
    c: ffi::fmi2Component,
    on: ffi::fmi2Boolean,
    n: usize,
    categories: *const ffi::fmi2String,
) -> ffi::fmi2Status {
    unsafe {
        guard::<M>(c, Func::SetDebugLogging, |inst| {
            if n > 0 && categories.is_null() {
                return Err("categories is NULL with nCategories > 0".into());
            }
            let list: Vec<String> = (0..n)
                .map(|i| c_str(*categories.add(i)).unwrap_or("").to_string())
                .collect();
            inst.logger.set_debug(on != 0, &list)?;
            Ok(OK)
        })
    }
}

/// fmi2SetupExperiment: records the start and stop time (the tolerance is not used).
///
/// # Safety
/// As [`guard`].
pub unsafe fn setup_experiment<M: Model>(
    c: ffi::fmi2Component,
    start_time: f64,
    stop_time_defined: ffi::fmi2Boolean,
    stop_time: f64,
) -> ffi::fmi2Status {
    unsafe {
        guard::<M>(c, Func::SetupExperiment, |inst| {
            if !start_time.is_finite() {
                return Err(format!("startTime {start_time} is not finite"));
            }
            if stop_time_defined != 0 && !(stop_time >= start_time) {
                return Err(format!(
                    "stopTime {stop_time} is before startTime {start_time}"
                ));
            }
            inst.time = start_time;
            inst.stop_time = (stop_time_defined != 0).then_some(stop_time);
            Ok(OK)
        })
    }
}

/// fmi2EnterInitializationMode.
///
/// # Safety
/// As [`guard`].
pub unsafe fn enter_initialization_mode<M: Model>(c: ffi::fmi2Component) -> ffi::fmi2Status {
    unsafe {
        guard::<M>(c, Func::EnterInitializationMode, |inst| {
            inst.state = State::InitializationMode;
            inst.outputs_current = false;
            Ok(OK)
        })
    }
}

/// fmi2ExitInitializationMode: the model checks its parameters and computes the outputs.
///
/// # Safety
/// As [`guard`].
pub unsafe fn exit_initialization_mode<M: Model>(c: ffi::fmi2Component) -> ffi::fmi2Status {
    unsafe {
        guard::<M>(c, Func::ExitInitializationMode, |inst| {
            inst.outputs_current = false;
            if let Err(e) = inst.refresh_outputs() {
                return Err(inst.model_failed(e));
            }
            inst.state = State::StepComplete;
            Ok(inst.report_warnings())
        })
    }
}

/// fmi2Terminate.
///
/// # Safety
/// As [`guard`].
pub unsafe fn terminate<M: Model>(c: ffi::fmi2Component) -> ffi::fmi2Status {
    unsafe {
        guard::<M>(c, Func::Terminate, |inst| {
            inst.state = State::Terminated;
            Ok(OK)
        })
    }
}

/// fmi2Reset: back to the freshly instantiated state with start values.
///
/// # Safety
/// As [`guard`].
pub unsafe fn reset<M: Model>(c: ffi::fmi2Component) -> ffi::fmi2Status {
    unsafe {
        guard::<M>(c, Func::Reset, |inst| {
            inst.model = M::new(&inst.context)?;
            inst.store = Store::new(M::variables());
            inst.time = 0.0;
            inst.stop_time = None;
            inst.outputs_current = false;
            inst.state = State::Instantiated;
            Ok(OK)
        })
    }
}

/// Reads `n` values of one kind.
///
/// # Safety
/// As [`guard`]; `vr` and `out` hold `n` elements.
pub unsafe fn get<M: Model, T>(
    c: ffi::fmi2Component,
    kind: Kind,
    vr: *const ffi::fmi2ValueReference,
    n: usize,
    out: *mut T,
    convert: impl Fn(&Value, &mut Vec<CString>) -> T,
) -> ffi::fmi2Status {
    unsafe {
        guard::<M>(c, Func::Get, |inst| {
            if n > 0 && (vr.is_null() || out.is_null()) {
                return Err("null array with nvr > 0".into());
            }
            inst.refresh_outputs()?;
            inst.string_buffer.clear();
            for i in 0..n {
                let r = *vr.add(i);
                let pos = inst
                    .store
                    .position(kind, r)
                    .ok_or_else(|| format!("unknown {kind:?} value reference {r}"))?;
                *out.add(i) = convert(inst.store.value_at(pos), &mut inst.string_buffer);
            }
            Ok(OK)
        })
    }
}

/// Writes `n` values of one kind, checking each against the state machine, the declared
/// limits and finiteness; nothing is written if any value is refused.
///
/// # Safety
/// As [`guard`]; `vr` and `values` hold `n` elements.
pub unsafe fn set<M: Model, T: Copy>(
    c: ffi::fmi2Component,
    kind: Kind,
    vr: *const ffi::fmi2ValueReference,
    n: usize,
    values: *const T,
    convert: impl Fn(T) -> Result<Value, String>,
) -> ffi::fmi2Status {
    unsafe {
        guard::<M>(c, Func::Set, |inst| {
            if n > 0 && (vr.is_null() || values.is_null()) {
                return Err("null array with nvr > 0".into());
            }
            let mut accepted = Vec::with_capacity(n);
            for i in 0..n {
                let r = *vr.add(i);
                let pos = inst
                    .store
                    .position(kind, r)
                    .ok_or_else(|| format!("unknown {kind:?} value reference {r}"))?;
                let var = &inst.store.variables()[pos];
                if let Some(why) = set_refusal(var, inst.state) {
                    return Err(why);
                }
                let value = convert(*values.add(i)).map_err(|e| format!("{} {e}", var.name))?;
                if let Value::Real(x) = value {
                    if !x.is_finite() {
                        return Err(format!("{} = {x} is not finite", var.name));
                    }
                }
                let numeric = match value {
                    Value::Real(x) => Some(x),
                    Value::Integer(x) => Some(x as f64),
                    _ => None,
                };
                if let Some(x) = numeric {
                    if var.min.is_some_and(|m| x < m) || var.max.is_some_and(|m| x > m) {
                        return Err(format!(
                            "{} = {x} is outside its declared range [{}, {}]",
                            var.name,
                            var.min.unwrap_or(f64::NEG_INFINITY),
                            var.max.unwrap_or(f64::INFINITY)
                        ));
                    }
                }
                accepted.push((pos, value));
            }
            for (pos, value) in accepted {
                inst.store.put_at(pos, value);
            }
            Ok(OK)
        })
    }
}

/// fmi2DoStep: advances from `t` by `h` (> 0); `t` must be the instance's current time.
///
/// # Safety
/// As [`guard`].
pub unsafe fn do_step<M: Model>(c: ffi::fmi2Component, t: f64, h: f64) -> ffi::fmi2Status {
    unsafe {
        guard::<M>(c, Func::DoStep, |inst| {
            if !(h > 0.0) || !h.is_finite() {
                return Err(format!(
                    "communicationStepSize {h} must be positive and finite"
                ));
            }
            let tol = 1e-9 * inst.time.abs().max(1.0);
            if !((t - inst.time).abs() <= tol) {
                return Err(format!(
                    "currentCommunicationPoint {t} does not match the FMU time {} (restore an FMU state to go back)",
                    inst.time
                ));
            }
            if let Err(e) = inst.model.do_step(&mut inst.store, inst.time, h) {
                return Err(inst.model_failed(e));
            }
            inst.store.clear_changed();
            inst.time = t + h;
            Ok(inst.report_warnings())
        })
    }
}

/// fmi2GetFMUstate: a deep copy of the instance's evolving data.
///
/// # Safety
/// As [`guard`]; `out` valid for one write.
pub unsafe fn get_fmu_state<M: Model>(
    c: ffi::fmi2Component,
    out: *mut ffi::fmi2FMUstate,
) -> ffi::fmi2Status {
    unsafe {
        guard::<M>(c, Func::FmuState, |inst| {
            if out.is_null() {
                return Err("FMUstate pointer is null".into());
            }
            let snap = Box::new(Snapshot {
                state: inst.state,
                store: inst.store.clone(),
                model: inst.model.clone(),
                time: inst.time,
                outputs_current: inst.outputs_current,
            });
            if !(*out).is_null() {
                drop(Box::from_raw(*out as *mut Snapshot<M>));
            }
            *out = Box::into_raw(snap) as *mut c_void;
            Ok(OK)
        })
    }
}

/// fmi2SetFMUstate: restores a copy made by fmi2GetFMUstate (also leaves the Error state).
///
/// # Safety
/// As [`guard`]; `s` from [`get_fmu_state`] of the same FMU.
pub unsafe fn set_fmu_state<M: Model>(
    c: ffi::fmi2Component,
    s: ffi::fmi2FMUstate,
) -> ffi::fmi2Status {
    unsafe {
        guard::<M>(c, Func::FmuState, |inst| {
            if s.is_null() {
                return Err("FMUstate is null".into());
            }
            let snap = &*(s as *const Snapshot<M>);
            inst.state = snap.state;
            inst.store = snap.store.clone();
            inst.model = snap.model.clone();
            inst.time = snap.time;
            inst.outputs_current = snap.outputs_current;
            Ok(OK)
        })
    }
}

/// fmi2FreeFMUstate.
///
/// # Safety
/// As [`guard`]; `s` null or pointing to a state from [`get_fmu_state`].
pub unsafe fn free_fmu_state<M: Model>(
    c: ffi::fmi2Component,
    s: *mut ffi::fmi2FMUstate,
) -> ffi::fmi2Status {
    unsafe {
        guard::<M>(c, Func::FmuState, |_| {
            if !s.is_null() && !(*s).is_null() {
                drop(Box::from_raw(*s as *mut Snapshot<M>));
                *s = std::ptr::null_mut();
            }
            Ok(OK)
        })
    }
}

/// A function the model description declares unsupported: logged error.
///
/// # Safety
/// As [`guard`].
pub unsafe fn unsupported<M: Model>(
    c: ffi::fmi2Component,
    func: Func,
    what: &'static str,
) -> ffi::fmi2Status {
    unsafe {
        guard::<M>(c, func, |_| {
            Err(format!("{what} is not supported by this FMU"))
        })
    }
}

/// fmi2GetStatus family: steps are synchronous, so only `fmi2LastSuccessfulTime` (real)
/// and `fmi2Terminated` (boolean) have values; every other query returns fmi2Discard.
///
/// # Safety
/// As [`guard`]; `out` valid for one write.
pub unsafe fn get_status<M: Model, T>(
    c: ffi::fmi2Component,
    kind: ffi::fmi2StatusKind,
    out: *mut T,
    answer: impl Fn(ffi::fmi2StatusKind, f64) -> Option<T>,
) -> ffi::fmi2Status {
    unsafe {
        guard::<M>(c, Func::GetStatus, |inst| {
            if out.is_null() {
                return Err("status pointer is null".into());
            }
            Ok(match answer(kind, inst.time) {
                Some(v) => {
                    *out = v;
                    OK
                }
                None => DISCARD,
            })
        })
    }
}
