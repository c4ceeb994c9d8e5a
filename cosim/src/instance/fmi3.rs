//! FMI 3.0's translation of the import's calls ([`FmiImport`], [`FmiInstance`]): the
//! library loaded with every function the master calls; the instantiation token and the
//! resource path (a folder path, not a URI) at fmi3InstantiateCoSimulation, with event mode
//! and early return not requested, logging on, the log callback receiving a finished
//! message; the experiment's start and stop time at fmi3EnterInitializationMode;
//! fmi3DoStep's four out-arguments; values counted in total (`nValues`), arrays included;
//! booleans read as bytes.

use super::log::{cosim_log_sink, LogBuffer};
use super::version::{
    c_call, load_checked, strings, FmiImport, FmiInstance, Outcome, Refused, Status, Stepped,
};
use crate::error::{Error, Result};
use crate::values::Values;
use fmi_sys::fmi3 as ffi3;
use fmi_sys::fmi3::Fmi3Binding;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::path::Path;
use std::sync::Arc;

/// A loaded FMI 3.0 library and the resource path its instances get.
pub(crate) struct Fmi3Import {
    binding: Arc<Fmi3Binding>,
    resources: String,
}

impl Fmi3Import {
    /// Loads the library at `lib`, checking that every function of fmi3Functions.h this
    /// master calls resolved (the standard requires an FMU to export every one; the
    /// configuration mode's pair is checked when a structural parameter is set), the
    /// state's three when `state` (canGetAndSetFMUState); its instances get the resource
    /// path `resources`.
    pub(crate) fn load(
        lib: &Path,
        state: bool,
        resources: String,
    ) -> std::result::Result<Fmi3Import, String> {
        let b = load_checked!(
            Fmi3Binding,
            lib,
            [
                fmi3GetVersion,
                fmi3SetDebugLogging,
                fmi3InstantiateCoSimulation,
                fmi3FreeInstance,
                fmi3EnterInitializationMode,
                fmi3ExitInitializationMode,
                fmi3Terminate,
                fmi3Reset,
                fmi3GetFloat32,
                fmi3GetFloat64,
                fmi3GetInt8,
                fmi3GetUInt8,
                fmi3GetInt16,
                fmi3GetUInt16,
                fmi3GetInt32,
                fmi3GetUInt32,
                fmi3GetInt64,
                fmi3GetUInt64,
                fmi3GetBoolean,
                fmi3GetString,
                fmi3GetBinary,
                fmi3SetFloat32,
                fmi3SetFloat64,
                fmi3SetInt8,
                fmi3SetUInt8,
                fmi3SetInt16,
                fmi3SetUInt16,
                fmi3SetInt32,
                fmi3SetUInt32,
                fmi3SetInt64,
                fmi3SetUInt64,
                fmi3SetBoolean,
                fmi3SetString,
                fmi3SetBinary,
                fmi3DoStep,
            ],
            [fmi3GetFMUState, fmi3SetFMUState, fmi3FreeFMUState],
            state
        )?;
        Ok(Fmi3Import {
            binding: Arc::new(b),
            resources,
        })
    }
}

/// Receives one message of an FMI 3.0 instance (its `fmi3LogMessageCallback`); messages
/// of status fmi3OK (the instance logs with logging on) are not kept.
///
/// # Safety
/// Called by the FMU with `env` the instance's [`LogBuffer`] and NUL-terminated strings.
unsafe extern "C" fn log_3(
    env: ffi3::fmi3InstanceEnvironment,
    status: ffi3::fmi3Status,
    category: ffi3::fmi3String,
    message: ffi3::fmi3String,
) {
    if status == ffi3::fmi3Status_fmi3OK {
        return;
    }
    // SAFETY: as the sink of the 2.0 shim: the same buffer, the same strings.
    unsafe { cosim_log_sink(env, std::ptr::null(), status as c_int, category, message) }
}

impl FmiImport for Fmi3Import {
    fn instantiate(
        &self,
        name: &CStr,
        token: &CStr,
        log: &LogBuffer,
    ) -> Result<std::result::Result<Box<dyn FmiInstance>, &'static str>> {
        let env = log as *const LogBuffer as *mut c_void;
        let resources = CString::new(self.resources.as_str())
            .map_err(|_| Error::InvalidArgument("path contains NUL".into()))?;
        // SAFETY: all pointers are valid for the call; the log buffer, the instance
        // environment, outlives the instance.
        let component = unsafe {
            self.binding.fmi3InstantiateCoSimulation(
                name.as_ptr(),
                token.as_ptr(),
                resources.as_ptr(),
                false,
                // logging on: with it off an FMI 3.0 FMU must not call the callback
                // at all, errors included (the buffer keeps warnings and worse)
                true,
                false,
                false,
                std::ptr::null(),
                0,
                env,
                Some(log_3),
                None,
            )
        };
        if component.is_null() {
            return Ok(Err("fmi3InstantiateCoSimulation"));
        }
        Ok(Ok(Box::new(Fmi3Instance {
            binding: self.binding.clone(),
            component,
        })))
    }
}

/// A live fmi3Instance.
struct Fmi3Instance {
    binding: Arc<Fmi3Binding>,
    component: ffi3::fmi3Instance,
}

// SAFETY: the instance is used only through `&mut self` (the version-neutral instance
// serialises its calls); FMUs with canBeInstantiatedOnlyOncePerProcess=false keep their
// state in the instance.
unsafe impl Send for Fmi3Instance {}

impl Drop for Fmi3Instance {
    fn drop(&mut self) {
        // SAFETY: the instance came from this library's instantiation; nothing refers to
        // it any more.
        unsafe { self.binding.fmi3FreeInstance(self.component) }
    }
}

impl Fmi3Instance {
    /// The configuration-mode function `f` (named `call`), if the FMU exports it.
    fn configuration(
        &mut self,
        call: &'static str,
        f: Option<unsafe extern "C" fn(ffi3::fmi3Instance) -> ffi3::fmi3Status>,
    ) -> Outcome {
        let f = f.ok_or(Refused::NotExported(call))?;
        // SAFETY: a live instance.
        let code = unsafe { f(self.component) };
        Ok(Status { call, code })
    }
}

impl FmiInstance for Fmi3Instance {
    fn status_names(&self) -> &'static [&'static str] {
        &[
            "fmi3OK",
            "fmi3Warning",
            "fmi3Discard",
            "fmi3Error",
            "fmi3Fatal",
        ]
    }

    fn setup_experiment(&mut self, _start: f64, _stop: Option<f64>) -> Option<Status> {
        None
    }

    fn enter_configuration_mode(&mut self) -> Outcome {
        let f = self
            .binding
            .fmi3EnterConfigurationMode
            .as_ref()
            .ok()
            .copied();
        self.configuration("fmi3EnterConfigurationMode", f)
    }

    fn exit_configuration_mode(&mut self) -> Outcome {
        let f = self
            .binding
            .fmi3ExitConfigurationMode
            .as_ref()
            .ok()
            .copied();
        self.configuration("fmi3ExitConfigurationMode", f)
    }

    fn enter_initialization_mode(&mut self, start: f64, stop: Option<f64>) -> Status {
        let (has_stop, stop) = (stop.is_some(), stop.unwrap_or(0.0));
        // SAFETY: a live instance.
        unsafe { c_call!(self.fmi3EnterInitializationMode(false, 0.0, start, has_stop, stop)) }
    }

    fn exit_initialization_mode(&mut self) -> Status {
        // SAFETY: a live instance.
        unsafe { c_call!(self.fmi3ExitInitializationMode()) }
    }

    fn do_step(&mut self, t: f64, h: f64) -> Stepped {
        // the flags read as bytes: a byte other than 0 or 1 from the FMU is no Rust bool
        let (mut event, mut terminate, mut early, mut last) = (0u8, 0u8, 0u8, f64::NAN);
        let flag = |x: &mut u8| (x as *mut u8).cast::<bool>();
        let (event_ptr, terminate_ptr, early_ptr) =
            (flag(&mut event), flag(&mut terminate), flag(&mut early));
        // SAFETY: a live instance; the four out-arguments are valid (one byte each for
        // the fmi3Booleans).
        let status = unsafe {
            c_call!(self.fmi3DoStep(t, h, false, event_ptr, terminate_ptr, early_ptr, &mut last))
        };
        if status.code == ffi3::fmi3Status_fmi3Discard {
            return Stepped::NotComputed;
        }
        Stepped::Returned {
            status,
            terminate: terminate != 0,
            early_return: early != 0,
            last_successful_time: last.is_finite().then_some(last),
        }
    }

    fn terminate(&mut self) -> Status {
        // SAFETY: a live instance.
        unsafe { c_call!(self.fmi3Terminate()) }
    }

    fn reset(&mut self) -> Status {
        // SAFETY: a live instance.
        unsafe { c_call!(self.fmi3Reset()) }
    }

    fn get_float64(&mut self, vr: &[u32], values: &mut [f64]) -> Outcome {
        let (r, nvr, n) = (vr.as_ptr(), vr.len(), values.len());
        // SAFETY: nvr value references, n values.
        Ok(unsafe { c_call!(self.fmi3GetFloat64(r, nvr, values.as_mut_ptr(), n)) })
    }

    fn set_float64(&mut self, vr: &[u32], values: &[f64]) -> Outcome {
        let (r, nvr, n) = (vr.as_ptr(), vr.len(), values.len());
        // SAFETY: nvr value references, n values.
        Ok(unsafe { c_call!(self.fmi3SetFloat64(r, nvr, values.as_ptr(), n)) })
    }

    fn get(&mut self, vr: &[u32], out: &mut Values) -> Outcome {
        let (r, nvr, count) = (vr.as_ptr(), vr.len(), out.len());
        // SAFETY (each call): nvr value references, count values (and sizes).
        Ok(match out {
            Values::Float64(v) => unsafe {
                c_call!(self.fmi3GetFloat64(r, nvr, v.as_mut_ptr(), count))
            },
            Values::Float32(v) => unsafe {
                c_call!(self.fmi3GetFloat32(r, nvr, v.as_mut_ptr(), count))
            },
            Values::Int8(v) => unsafe { c_call!(self.fmi3GetInt8(r, nvr, v.as_mut_ptr(), count)) },
            Values::UInt8(v) => unsafe {
                c_call!(self.fmi3GetUInt8(r, nvr, v.as_mut_ptr(), count))
            },
            Values::Int16(v) => unsafe {
                c_call!(self.fmi3GetInt16(r, nvr, v.as_mut_ptr(), count))
            },
            Values::UInt16(v) => unsafe {
                c_call!(self.fmi3GetUInt16(r, nvr, v.as_mut_ptr(), count))
            },
            Values::Int32(v) => unsafe {
                c_call!(self.fmi3GetInt32(r, nvr, v.as_mut_ptr(), count))
            },
            Values::UInt32(v) => unsafe {
                c_call!(self.fmi3GetUInt32(r, nvr, v.as_mut_ptr(), count))
            },
            Values::Int64(v) => unsafe {
                c_call!(self.fmi3GetInt64(r, nvr, v.as_mut_ptr(), count))
            },
            Values::UInt64(v) => unsafe {
                c_call!(self.fmi3GetUInt64(r, nvr, v.as_mut_ptr(), count))
            },
            Values::Boolean(v) => {
                // read as bytes: a byte other than 0 or 1 from the FMU is no Rust bool
                // (fmi3Boolean is C bool, one byte)
                let mut bytes = vec![0u8; count];
                let p = bytes.as_mut_ptr().cast::<bool>();
                let s = unsafe { c_call!(self.fmi3GetBoolean(r, nvr, p, count)) };
                *v = bytes.iter().map(|&x| x != 0).collect();
                s
            }
            Values::String(v) => {
                let mut p: Vec<*const c_char> = vec![std::ptr::null(); count];
                let s = unsafe { c_call!(self.fmi3GetString(r, nvr, p.as_mut_ptr(), count)) };
                // copied at once: the strings are valid until the next call
                *v = strings(&p);
                s
            }
            Values::Binary(v) => {
                let mut sizes = vec![0usize; count];
                let mut p: Vec<*const u8> = vec![std::ptr::null(); count];
                let (n, q) = (sizes.as_mut_ptr(), p.as_mut_ptr());
                let s = unsafe { c_call!(self.fmi3GetBinary(r, nvr, n, q, count)) };
                if s.code <= 1 {
                    *v = p
                        .iter()
                        .zip(&sizes)
                        .map(|(&q, &n)| {
                            if q.is_null() || n == 0 {
                                vec![]
                            } else {
                                // SAFETY: the FMU returned n bytes at q, valid until its next call.
                                unsafe { std::slice::from_raw_parts(q, n) }.to_vec()
                            }
                        })
                        .collect();
                }
                s
            }
        })
    }

    fn set(&mut self, vr: &[u32], values: &Values, strings: &[CString]) -> Outcome {
        let (r, nvr, count) = (vr.as_ptr(), vr.len(), values.len());
        // SAFETY (each call): nvr value references, count values (and sizes).
        Ok(match values {
            Values::Float64(v) => unsafe {
                c_call!(self.fmi3SetFloat64(r, nvr, v.as_ptr(), count))
            },
            Values::Float32(v) => unsafe {
                c_call!(self.fmi3SetFloat32(r, nvr, v.as_ptr(), count))
            },
            Values::Int8(v) => unsafe { c_call!(self.fmi3SetInt8(r, nvr, v.as_ptr(), count)) },
            Values::UInt8(v) => unsafe { c_call!(self.fmi3SetUInt8(r, nvr, v.as_ptr(), count)) },
            Values::Int16(v) => unsafe { c_call!(self.fmi3SetInt16(r, nvr, v.as_ptr(), count)) },
            Values::UInt16(v) => unsafe { c_call!(self.fmi3SetUInt16(r, nvr, v.as_ptr(), count)) },
            Values::Int32(v) => unsafe { c_call!(self.fmi3SetInt32(r, nvr, v.as_ptr(), count)) },
            Values::UInt32(v) => unsafe { c_call!(self.fmi3SetUInt32(r, nvr, v.as_ptr(), count)) },
            Values::Int64(v) => unsafe { c_call!(self.fmi3SetInt64(r, nvr, v.as_ptr(), count)) },
            Values::UInt64(v) => unsafe { c_call!(self.fmi3SetUInt64(r, nvr, v.as_ptr(), count)) },
            Values::Boolean(v) => unsafe {
                c_call!(self.fmi3SetBoolean(r, nvr, v.as_ptr(), count))
            },
            Values::String(_) => {
                let p: Vec<*const c_char> = strings.iter().map(|s| s.as_ptr()).collect();
                unsafe { c_call!(self.fmi3SetString(r, nvr, p.as_ptr(), count)) }
            }
            Values::Binary(v) => {
                let sizes: Vec<usize> = v.iter().map(Vec::len).collect();
                let p: Vec<*const u8> = v.iter().map(|x| x.as_ptr()).collect();
                let (n, q) = (sizes.as_ptr(), p.as_ptr());
                unsafe { c_call!(self.fmi3SetBinary(r, nvr, n, q, count)) }
            }
        })
    }

    fn get_state(&mut self, state: &mut *mut c_void) -> Status {
        // SAFETY: a live instance, one out-pointer.
        unsafe { c_call!(self.fmi3GetFMUState(state)) }
    }

    unsafe fn set_state(&mut self, state: *mut c_void) -> Status {
        // SAFETY: a state of this instance (the caller's promise).
        unsafe { c_call!(self.fmi3SetFMUState(state)) }
    }

    unsafe fn free_state(&mut self, state: &mut *mut c_void) -> Status {
        // SAFETY: as above.
        unsafe { c_call!(self.fmi3FreeFMUState(state)) }
    }
}
