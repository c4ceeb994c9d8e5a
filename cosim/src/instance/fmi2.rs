//! FMI 2.0's translation of the import's calls ([`FmiImport`], [`FmiInstance`]): the
//! library loaded with every function the master calls, fmi2Instantiate with the log's
//! callbacks, one value per value reference of the four types FMI 2.0 has, and after an
//! fmi2Discard of fmi2DoStep the FMU's fmi2Terminated and fmi2LastSuccessfulTime.

// fmi2Status is a C enum: u32 where the host's C compiler makes it unsigned, i32 on
// Windows; the statuses are compared as u32 either way
#![allow(clippy::unnecessary_cast)]

use super::log::LogBuffer;
use super::version::{
    c_call, load_checked, strings, FmiImport, FmiInstance, Outcome, Refused, Status, Stepped,
};
use crate::error::{Error, Result};
use crate::values::Values;
use fmi_description::VarType;
use fmi_sys::fmi2 as ffi;
use fmi_sys::fmi2::Fmi2Binding;
use std::ffi::{c_char, c_void, CStr, CString};
use std::path::Path;
use std::sync::Arc;

/// A loaded FMI 2.0 library and the `fmuResourceLocation` URI its instances get.
pub(crate) struct Fmi2Import {
    binding: Arc<Fmi2Binding>,
    resources: String,
}

impl Fmi2Import {
    /// Loads the library at `lib`, checking that every function this master calls on a
    /// 2.0 FMU resolved (the state's three when `state`: canGetAndSetFMUstate); its
    /// instances get the resource URI `resources`.
    pub(crate) fn load(
        lib: &Path,
        state: bool,
        resources: String,
    ) -> std::result::Result<Fmi2Import, String> {
        let b = load_checked!(
            Fmi2Binding,
            lib,
            [
                fmi2GetTypesPlatform,
                fmi2GetVersion,
                fmi2SetDebugLogging,
                fmi2Instantiate,
                fmi2FreeInstance,
                fmi2SetupExperiment,
                fmi2EnterInitializationMode,
                fmi2ExitInitializationMode,
                fmi2Terminate,
                fmi2Reset,
                fmi2GetReal,
                fmi2GetInteger,
                fmi2GetBoolean,
                fmi2GetString,
                fmi2SetReal,
                fmi2SetInteger,
                fmi2SetBoolean,
                fmi2SetString,
                fmi2DoStep,
            ],
            [fmi2GetFMUstate, fmi2SetFMUstate, fmi2FreeFMUstate],
            state
        )?;
        Ok(Fmi2Import {
            binding: Arc::new(b),
            resources,
        })
    }
}

impl FmiImport for Fmi2Import {
    fn instantiate(
        &self,
        name: &CStr,
        token: &CStr,
        log: &LogBuffer,
    ) -> Result<std::result::Result<Box<dyn FmiInstance>, &'static str>> {
        let callbacks = Box::new(LogBuffer::callbacks(log));
        let resources = CString::new(self.resources.as_str())
            .map_err(|_| Error::InvalidArgument("path contains NUL".into()))?;
        // SAFETY: all pointers are valid for the call; callbacks and log outlive the
        // instance.
        let component = unsafe {
            self.binding.fmi2Instantiate(
                name.as_ptr(),
                ffi::fmi2Type_fmi2CoSimulation,
                token.as_ptr(),
                resources.as_ptr(),
                &*callbacks,
                0,
                0,
            )
        };
        if component.is_null() {
            return Ok(Err("fmi2Instantiate"));
        }
        Ok(Ok(Box::new(Fmi2Instance {
            binding: self.binding.clone(),
            component,
            _callbacks: callbacks,
        })))
    }
}

/// A live fmi2Component and the callbacks it was given (freed after it).
struct Fmi2Instance {
    binding: Arc<Fmi2Binding>,
    component: ffi::fmi2Component,
    _callbacks: Box<ffi::fmi2CallbackFunctions>,
}

// SAFETY: the component is used only through `&mut self` (the version-neutral instance
// serialises its calls); FMUs with canBeInstantiatedOnlyOncePerProcess=false keep their
// state in the instance.
unsafe impl Send for Fmi2Instance {}

impl Drop for Fmi2Instance {
    fn drop(&mut self) {
        // SAFETY: the component came from this library's instantiation; nothing refers to
        // it any more.
        unsafe { self.binding.fmi2FreeInstance(self.component) }
    }
}

/// The `fmi2Get<Type>`/`fmi2Set<Type>` names of a type FMI 2.0 has.
fn names(ty: VarType) -> Option<(&'static str, &'static str)> {
    Some(match ty {
        VarType::Float64 => ("fmi2GetReal", "fmi2SetReal"),
        VarType::Int32 => ("fmi2GetInteger", "fmi2SetInteger"),
        VarType::Boolean => ("fmi2GetBoolean", "fmi2SetBoolean"),
        VarType::String => ("fmi2GetString", "fmi2SetString"),
        _ => return None,
    })
}

/// Refused unless there is one value per value reference: the error names the get (`get`)
/// or set function of `ty` (`fmi2` for a type FMI 2.0 has none of).
fn one_per_reference(
    ty: VarType,
    get: bool,
    nvr: usize,
    count: usize,
) -> std::result::Result<(), Refused> {
    if nvr == count {
        return Ok(());
    }
    let call = names(ty).map_or("fmi2", |(g, s)| if get { g } else { s });
    Err(Refused::Count { call, nvr, count })
}

impl FmiInstance for Fmi2Instance {
    fn status_names(&self) -> &'static [&'static str] {
        &[
            "fmi2OK",
            "fmi2Warning",
            "fmi2Discard",
            "fmi2Error",
            "fmi2Fatal",
            "fmi2Pending",
        ]
    }

    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Option<Status> {
        let (has_stop, stop) = (stop.is_some() as i32, stop.unwrap_or(0.0));
        // SAFETY: a live component.
        Some(unsafe { c_call!(self.fmi2SetupExperiment(0, 0.0, start, has_stop, stop)) })
    }

    fn enter_configuration_mode(&mut self) -> Outcome {
        Err(Refused::NoConfigurationMode("fmi3EnterConfigurationMode"))
    }

    fn exit_configuration_mode(&mut self) -> Outcome {
        Err(Refused::NoConfigurationMode("fmi3ExitConfigurationMode"))
    }

    fn enter_initialization_mode(&mut self, _start: f64, _stop: Option<f64>) -> Status {
        // SAFETY: a live component.
        unsafe { c_call!(self.fmi2EnterInitializationMode()) }
    }

    fn exit_initialization_mode(&mut self) -> Status {
        // SAFETY: a live component.
        unsafe { c_call!(self.fmi2ExitInitializationMode()) }
    }

    fn do_step(&mut self, t: f64, h: f64) -> Stepped {
        // SAFETY: a live component.
        let status = unsafe { c_call!(self.fmi2DoStep(t, h, 1)) };
        if status.code != ffi::fmi2Status_fmi2Discard as u32 {
            return Stepped::Returned {
                status,
                terminate: false,
                early_return: false,
                last_successful_time: None,
            };
        }
        let c = self.component;
        let mut terminated: ffi::fmi2Boolean = 0;
        let asked = match &self.binding.fmi2GetBooleanStatus {
            // SAFETY: one output value.
            Ok(f) => unsafe { f(c, ffi::fmi2StatusKind_fmi2Terminated, &mut terminated) },
            Err(_) => ffi::fmi2Status_fmi2Error,
        };
        let terminated = (asked == ffi::fmi2Status_fmi2OK).then_some(terminated != 0);
        let mut last_successful_time = None;
        if terminated == Some(true) {
            let mut last = f64::NAN;
            let reported = match &self.binding.fmi2GetRealStatus {
                // SAFETY: one output value.
                Ok(f) => unsafe { f(c, ffi::fmi2StatusKind_fmi2LastSuccessfulTime, &mut last) },
                Err(_) => ffi::fmi2Status_fmi2Error,
            };
            last_successful_time =
                (reported == ffi::fmi2Status_fmi2OK && last.is_finite()).then_some(last);
        }
        Stepped::Discarded {
            terminated,
            last_successful_time,
        }
    }

    fn terminate(&mut self) -> Status {
        // SAFETY: a live component.
        unsafe { c_call!(self.fmi2Terminate()) }
    }

    fn reset(&mut self) -> Status {
        // SAFETY: a live component.
        unsafe { c_call!(self.fmi2Reset()) }
    }

    fn get_float64(&mut self, vr: &[u32], values: &mut [f64]) -> Outcome {
        let nvr = vr.len();
        one_per_reference(VarType::Float64, true, nvr, values.len())?;
        // SAFETY: nvr value references, as many values.
        Ok(unsafe { c_call!(self.fmi2GetReal(vr.as_ptr(), nvr, values.as_mut_ptr())) })
    }

    fn set_float64(&mut self, vr: &[u32], values: &[f64]) -> Outcome {
        let nvr = vr.len();
        one_per_reference(VarType::Float64, false, nvr, values.len())?;
        // SAFETY: nvr value references, as many values.
        Ok(unsafe { c_call!(self.fmi2SetReal(vr.as_ptr(), nvr, values.as_ptr())) })
    }

    fn get(&mut self, vr: &[u32], out: &mut Values) -> Outcome {
        let (r, nvr) = (vr.as_ptr(), vr.len());
        one_per_reference(out.var_type(), true, nvr, out.len())?;
        // SAFETY (each call): nvr value references, as many values.
        Ok(match out {
            Values::Float64(v) => unsafe { c_call!(self.fmi2GetReal(r, nvr, v.as_mut_ptr())) },
            Values::Int32(v) => unsafe { c_call!(self.fmi2GetInteger(r, nvr, v.as_mut_ptr())) },
            Values::Boolean(v) => {
                let mut i = vec![0i32; nvr];
                let s = unsafe { c_call!(self.fmi2GetBoolean(r, nvr, i.as_mut_ptr())) };
                *v = i.iter().map(|&x| x != 0).collect();
                s
            }
            Values::String(v) => {
                let mut p: Vec<*const c_char> = vec![std::ptr::null(); nvr];
                let s = unsafe { c_call!(self.fmi2GetString(r, nvr, p.as_mut_ptr())) };
                *v = strings(&p);
                s
            }
            other => return Err(Refused::Type(other.var_type())),
        })
    }

    fn set(&mut self, vr: &[u32], values: &Values, strings: &[CString]) -> Outcome {
        let (r, nvr) = (vr.as_ptr(), vr.len());
        one_per_reference(values.var_type(), false, nvr, values.len())?;
        // SAFETY (each call): nvr value references, as many values.
        Ok(match values {
            Values::Float64(v) => unsafe { c_call!(self.fmi2SetReal(r, nvr, v.as_ptr())) },
            Values::Int32(v) => unsafe { c_call!(self.fmi2SetInteger(r, nvr, v.as_ptr())) },
            Values::Boolean(v) => {
                let i: Vec<i32> = v.iter().map(|&x| x as i32).collect();
                unsafe { c_call!(self.fmi2SetBoolean(r, nvr, i.as_ptr())) }
            }
            Values::String(_) => {
                let p: Vec<*const c_char> = strings.iter().map(|s| s.as_ptr()).collect();
                unsafe { c_call!(self.fmi2SetString(r, nvr, p.as_ptr())) }
            }
            other => return Err(Refused::Type(other.var_type())),
        })
    }

    fn get_state(&mut self, state: &mut *mut c_void) -> Status {
        // SAFETY: a live component, one out-pointer.
        unsafe { c_call!(self.fmi2GetFMUstate(state)) }
    }

    unsafe fn set_state(&mut self, state: *mut c_void) -> Status {
        // SAFETY: a state of this component (the caller's promise).
        unsafe { c_call!(self.fmi2SetFMUstate(state)) }
    }

    unsafe fn free_state(&mut self, state: &mut *mut c_void) -> Status {
        // SAFETY: as above.
        unsafe { c_call!(self.fmi2FreeFMUstate(state)) }
    }
}
