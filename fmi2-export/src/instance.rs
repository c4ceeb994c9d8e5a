//! The bodies of the exported `fmi2*` functions that FMI 2.0 has in its own way, over the
//! shared instance shell (`fmu_export::instance`).
//!
//! The [`crate::export_fmu`] macro defines the C symbols and forwards to these functions,
//! or to the shell's for the calls alike in both versions. Every body runs inside the
//! shell's guard, which checks the component pointer and the state machine and catches
//! panics: a panic is logged and returned as `fmi2Fatal`, and the instance then only
//! accepts `fmi2FreeInstance`.

use crate::state::{Func, State};
use crate::version::Fmi2;
use fmi_sys::fmi2 as ffi;
use fmu_export::instance::{self as shell, Outcome};
use fmu_export::logger::{Level, Logger};
use fmu_export::packaged::starts_for;
use fmu_export::session::{catch_panic, Session};
use fmu_export::variables::{c_str, Kind, Value};
use fmu_export::{Context, Model, Version};
use std::ffi::CString;

const OK: ffi::fmi2Status = Fmi2::OK;
const DISCARD: ffi::fmi2Status = ffi::fmi2Status_fmi2Discard;

/// An FMI 2.0 instance; `fmi2Component` points to one of these.
pub type Instance<M> = shell::Instance<M, Fmi2>;

/// Runs `body` for the instance behind `c` if `func` is allowed in its state (the shell's
/// guard, with the function's C name).
///
/// # Safety
/// `c` must be null or a pointer returned by [`instantiate`] for the same `M` and not freed.
pub unsafe fn guard<M: Model>(
    c: ffi::fmi2Component,
    func: Func,
    body: impl FnOnce(&mut Instance<M>) -> Outcome<Fmi2>,
) -> ffi::fmi2Status {
    unsafe { shell::guard::<M, Fmi2>(c, func.call(), body) }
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
    let result = catch_panic(|| {
        let (callback, environment) = if functions.is_null() {
            (None, std::ptr::null_mut())
        } else {
            // SAFETY: non-null, valid for this call per the standard.
            let f = unsafe { &*functions };
            (f.logger, f.componentEnvironment)
        };
        let name = unsafe { c_str(instance_name) }.unwrap_or("").to_string();
        // errors and warnings always go out; loggingOn turns call traces on
        let logger = Logger::<Fmi2>::new(callback, environment, &name, true, logging_on != 0);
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
        let resource_location = unsafe { c_str(resource_location) }.map(str::to_string);
        let (description, start_values) = match starts_for::<M>(
            "fmuGUID",
            unsafe { c_str(guid) },
            resource_location.as_deref(),
        ) {
            Ok(s) => s,
            Err(e) => return refuse(e),
        };
        let context = Context {
            instance_name: name,
            resource_location,
            start_values,
            description,
        };
        let session = match Session::<M>::new(context) {
            Ok(s) => s,
            Err(e) => return refuse(e),
        };
        Instance::<M>::into_pointer(logger, session, ())
    });
    result.unwrap_or(std::ptr::null_mut())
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
            let stop = (stop_time_defined != 0).then_some(stop_time);
            inst.session.set_experiment(start_time, stop)?;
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
                return Err("null array with nvr > 0".to_string().into());
            }
            // outputs read during initialisation are brought up to date first
            if inst.state == State::InitializationMode {
                inst.session.refresh_outputs()?;
            }
            inst.strings.clear();
            let store = &inst.session.store;
            for i in 0..n {
                let r = *vr.add(i);
                let pos = store
                    .position(kind, r)
                    .ok_or_else(|| format!("unknown {kind:?} value reference {r}"))?;
                *out.add(i) = convert(store.value_at(pos), &mut inst.strings);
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
                return Err("null array with nvr > 0".to_string().into());
            }
            let store = &inst.session.store;
            let mut accepted = Vec::with_capacity(n);
            for i in 0..n {
                let r = *vr.add(i);
                let pos = store
                    .position(kind, r)
                    .ok_or_else(|| format!("unknown {kind:?} value reference {r}"))?;
                let value = convert(*values.add(i))
                    .map_err(|e| format!("{} {e}", store.variables()[pos].name))?;
                accepted.push((pos, value));
            }
            let (phase, state) = (inst.phase(), inst.state);
            let vars = inst.session.store.variables();
            let name = |i: usize| vars[accepted[i].0].name.to_string();
            inst.session.set(&accepted, phase, name, &state)?;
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
            Err(format!("{what} is not supported by this FMU").into())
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
                return Err("status pointer is null".to_string().into());
            }
            Ok(match answer(kind, inst.session.time) {
                Some(v) => {
                    *out = v;
                    OK
                }
                None => DISCARD,
            })
        })
    }
}
