//! One instance of a loaded FMU: safe calls, each checked, errors carrying the FMU's own
//! log messages.
//!
//! The C component lives in a shared [`Handle`] that the instance and its saved FMU
//! states hold: a [`SavedState`] frees itself (fmi2FreeFMUstate) when dropped, and the
//! component is freed (fmi2FreeInstance) after the instance and all its states are gone.
//! Every call goes through the handle's lock, so a state dropped on another thread never
//! races a call of the instance.

use crate::error::{Error, Result};
use crate::fmu::Fmu;
use fmi_sys::fmi2 as ffi;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::sync::{Arc, Mutex};

/// Messages an instance logged: (status, category, text).
#[derive(Debug, Default)]
pub struct LogBuffer {
    messages: Mutex<Vec<(u32, String, String)>>,
}

impl LogBuffer {
    /// The fmi2CallbackFunctions of an instance that logs into `buffer` (through the C shim
    /// `csrc/logger.c`, which formats the variadic message) and allocates with calloc/free;
    /// `buffer` must outlive the instance.
    pub fn callbacks(buffer: &LogBuffer) -> ffi::fmi2CallbackFunctions {
        type Variadic = unsafe extern "C" fn(
            *mut c_void,
            *const c_char,
            ffi::fmi2Status,
            *const c_char,
            *const c_char,
            ...
        );
        // SAFETY: fmi2Status is a C int: the two types are the same C function type.
        let logger: Variadic = unsafe {
            std::mem::transmute::<
                unsafe extern "C" fn(
                    *mut c_void,
                    *const c_char,
                    c_int,
                    *const c_char,
                    *const c_char,
                    ...
                ),
                Variadic,
            >(cosim_logger)
        };
        ffi::fmi2CallbackFunctions {
            logger: Some(logger),
            allocateMemory: Some(calloc_cb),
            freeMemory: Some(free_cb),
            stepFinished: None,
            componentEnvironment: buffer as *const LogBuffer as *mut c_void,
        }
    }

    /// Every message logged so far (status, category, text).
    pub fn messages(&self) -> Vec<(u32, String, String)> {
        self.messages.lock().map(|m| m.clone()).unwrap_or_default()
    }
}

extern "C" {
    fn cosim_logger(
        env: *mut c_void,
        instance: *const c_char,
        status: c_int,
        category: *const c_char,
        format: *const c_char,
        ...
    );
}

/// Receives one formatted message from the C shim (`csrc/logger.c`).
///
/// # Safety
/// Called by the shim with `env` the instance's [`LogBuffer`] and NUL-terminated strings.
#[no_mangle]
pub unsafe extern "C" fn cosim_log_sink(
    env: *mut c_void,
    _instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    if env.is_null() {
        return;
    }
    let text = |p: *const c_char| {
        if p.is_null() {
            String::new()
        } else {
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    // SAFETY: env points to the LogBuffer boxed in the Instance, alive while it exists.
    let buffer = unsafe { &*(env as *const LogBuffer) };
    if let Ok(mut m) = buffer.messages.lock() {
        m.push((status as u32, text(category), text(message)));
    }
}

fn status_name(s: ffi::fmi2Status) -> &'static str {
    match s {
        ffi::fmi2Status_fmi2OK => "fmi2OK",
        ffi::fmi2Status_fmi2Warning => "fmi2Warning",
        ffi::fmi2Status_fmi2Discard => "fmi2Discard",
        ffi::fmi2Status_fmi2Error => "fmi2Error",
        ffi::fmi2Status_fmi2Fatal => "fmi2Fatal",
        ffi::fmi2Status_fmi2Pending => "fmi2Pending",
        _ => "an unknown status",
    }
}

/// The C component and what must outlive it (logger buffer, callbacks, name), shared by
/// an instance and its saved states; fmi2FreeInstance runs when the last holder is gone.
struct Handle {
    fmu: Arc<Fmu>,
    component: Mutex<ffi::fmi2Component>,
    log: Box<LogBuffer>,
    _callbacks: Box<ffi::fmi2CallbackFunctions>,
    _name_c: CString,
}

// SAFETY: every use of the component pointer holds the mutex, so calls into the FMU are
// serialised; FMUs with canBeInstantiatedOnlyOncePerProcess=false keep their state in the
// instance, and the log buffer is itself a mutex.
unsafe impl Send for Handle {}
unsafe impl Sync for Handle {}

impl Handle {
    /// Runs `f` with the binding and the component, holding the lock.
    fn call<T>(&self, f: impl FnOnce(&ffi::Fmi2Binding, ffi::fmi2Component) -> T) -> T {
        let c = self.component.lock().unwrap_or_else(|e| e.into_inner());
        f(&self.fmu.binding, *c)
    }
}

impl Drop for Handle {
    fn drop(&mut self) {
        if self.fmu.md.only_once_per_process {
            self.fmu
                .instances
                .fetch_sub(1, std::sync::atomic::Ordering::SeqCst);
        }
        let c = *self.component.get_mut().unwrap_or_else(|e| e.into_inner());
        if !c.is_null() {
            // SAFETY: the component came from fmi2Instantiate of this binding; no instance
            // or state refers to it any more.
            unsafe { self.fmu.binding.fmi2FreeInstance(c) };
        }
    }
}

/// A live FMU instance (freed when it and its saved states are dropped).
pub struct Instance {
    handle: Arc<Handle>,
    name: String,
    time: f64,
}

/// How a communication step ended.
#[must_use]
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StepEnd {
    /// The step completed (fmi2OK or fmi2Warning).
    Completed,
    /// fmi2DoStep returned fmi2Discard and the FMU asks to terminate
    /// (fmi2GetBooleanStatus(fmi2Terminated) is true): the step is incomplete.
    Terminated {
        /// fmi2GetRealStatus(fmi2LastSuccessfulTime), when the FMU reports it.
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
/// (fmi2FreeFMUstate) when dropped.
pub struct SavedState {
    handle: Arc<Handle>,
    state: ffi::fmi2FMUstate,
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
    /// fmi2FreeFMUstate now; the status.
    fn release(&mut self) -> ffi::fmi2Status {
        if self.state.is_null() {
            return ffi::fmi2Status_fmi2OK;
        }
        let state = &mut self.state;
        // SAFETY: the state came from fmi2GetFMUstate of this component.
        let s = self
            .handle
            .call(|b, c| unsafe { b.fmi2FreeFMUstate(c, state) });
        self.state = std::ptr::null_mut();
        s
    }
}

impl Drop for SavedState {
    fn drop(&mut self) {
        // a failure is in the instance's log; there is nobody to return it to
        let _ = self.release();
    }
}

impl Instance {
    /// A new instance of `fmu` named `name` (fmi2Instantiate for co-simulation, its log
    /// messages collected).
    pub fn new(fmu: &Arc<Fmu>, name: &str) -> Result<Instance> {
        let fmu = fmu.clone();
        if fmu.md.only_once_per_process
            && fmu
                .instances
                .fetch_add(1, std::sync::atomic::Ordering::SeqCst)
                > 0
        {
            fmu.instances
                .fetch_sub(1, std::sync::atomic::Ordering::SeqCst);
            return Err(Error::System(format!(
                "{}: the FMU declares canBeInstantiatedOnlyOncePerProcess and already has an instance",
                fmu.path.display()
            )));
        }
        let log = Box::<LogBuffer>::default();
        let callbacks = Box::new(LogBuffer::callbacks(&log));
        let name_c = CString::new(name)
            .map_err(|_| Error::System(format!("instance name {name:?} contains NUL")))?;
        let guid = CString::new(fmu.md.guid.clone())
            .map_err(|_| Error::System("guid contains NUL".into()))?;
        let resources = CString::new(fmu.resource_uri())
            .map_err(|_| Error::System("path contains NUL".into()))?;
        // SAFETY: all pointers are valid for the call; callbacks and log outlive the instance.
        let component = unsafe {
            fmu.binding.fmi2Instantiate(
                name_c.as_ptr(),
                ffi::fmi2Type_fmi2CoSimulation,
                guid.as_ptr(),
                resources.as_ptr(),
                &*callbacks,
                0,
                0,
            )
        };
        let inst = Instance {
            handle: Arc::new(Handle {
                fmu,
                component: Mutex::new(component),
                log,
                _callbacks: callbacks,
                _name_c: name_c,
            }),
            name: name.to_string(),
            time: 0.0,
        };
        if component.is_null() {
            return Err(Error::Fmu {
                component: name.to_string(),
                call: "fmi2Instantiate",
                status: "NULL",
                time: 0.0,
                log: inst.error_log(),
            });
        }
        Ok(inst)
    }

    /// Instance name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The FMU this is an instance of.
    pub fn fmu(&self) -> &Arc<Fmu> {
        &self.handle.fmu
    }

    /// Every message logged so far (status, category, text).
    pub fn messages(&self) -> Vec<(u32, String, String)> {
        self.handle.log.messages()
    }

    fn error_log(&self) -> String {
        let m = self.messages();
        let errors: Vec<String> = m
            .iter()
            .rev()
            .filter(|(s, _, _)| *s >= 2)
            .take(3)
            .map(|(_, _, t)| t.clone())
            .collect();
        if errors.is_empty() {
            String::new()
        } else {
            format!(
                ": {}",
                errors.into_iter().rev().collect::<Vec<_>>().join(" | ")
            )
        }
    }

    fn check(&self, call: &'static str, status: ffi::fmi2Status) -> Result<()> {
        if status <= ffi::fmi2Status_fmi2Warning {
            Ok(())
        } else {
            Err(Error::Fmu {
                component: self.name.clone(),
                call,
                status: status_name(status),
                time: self.time,
                log: self.error_log(),
            })
        }
    }

    /// Runs `f` with the binding and the component (under the handle's lock).
    fn call<T>(&self, f: impl FnOnce(&ffi::Fmi2Binding, ffi::fmi2Component) -> T) -> T {
        self.handle.call(f)
    }

    /// fmi2SetupExperiment (no tolerance).
    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<()> {
        self.time = start;
        let s = self.call(|b, c| unsafe {
            b.fmi2SetupExperiment(c, 0, 0.0, start, stop.is_some() as i32, stop.unwrap_or(0.0))
        });
        self.check("fmi2SetupExperiment", s)
    }

    /// fmi2EnterInitializationMode.
    pub fn enter_initialization_mode(&mut self) -> Result<()> {
        let s = self.call(|b, c| unsafe { b.fmi2EnterInitializationMode(c) });
        self.check("fmi2EnterInitializationMode", s)
    }

    /// fmi2ExitInitializationMode.
    pub fn exit_initialization_mode(&mut self) -> Result<()> {
        let s = self.call(|b, c| unsafe { b.fmi2ExitInitializationMode(c) });
        self.check("fmi2ExitInitializationMode", s)
    }

    /// fmi2DoStep from `t` by `h`. On fmi2Discard the FMU's fmi2Terminated status decides:
    /// a terminating FMU ends the step as [`StepEnd::Terminated`]; otherwise the discarded
    /// step is an error (a fixed-step master cannot retry it with a smaller step).
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<StepEnd> {
        self.time = t;
        let s = self.call(|b, c| unsafe { b.fmi2DoStep(c, t, h, 1) });
        if s == ffi::fmi2Status_fmi2Discard {
            return self.discarded(t);
        }
        self.check("fmi2DoStep", s)?;
        self.time = t + h;
        Ok(StepEnd::Completed)
    }

    /// After a discarded step from `t`: the terminated status and the last successful time.
    fn discarded(&mut self, t: f64) -> Result<StepEnd> {
        let mut terminated: ffi::fmi2Boolean = 0;
        let asked = self.call(|b, c| match &b.fmi2GetBooleanStatus {
            // SAFETY: one output value.
            Ok(f) => unsafe { f(c, ffi::fmi2StatusKind_fmi2Terminated, &mut terminated) },
            Err(_) => ffi::fmi2Status_fmi2Error,
        });
        if asked != ffi::fmi2Status_fmi2OK || terminated == 0 {
            return Err(Error::System(format!(
                "{}: fmi2DoStep returned fmi2Discard at t = {t} s without asking to terminate (fmi2Terminated {}): the fixed-step master cannot retry the step with a smaller one; try a smaller --step{}",
                self.name,
                if asked == ffi::fmi2Status_fmi2OK { "false" } else { "not reported" },
                self.error_log()
            )));
        }
        let mut last = f64::NAN;
        let reported = self.call(|b, c| match &b.fmi2GetRealStatus {
            // SAFETY: one output value.
            Ok(f) => unsafe { f(c, ffi::fmi2StatusKind_fmi2LastSuccessfulTime, &mut last) },
            Err(_) => ffi::fmi2Status_fmi2Error,
        });
        let last_successful_time =
            (reported == ffi::fmi2Status_fmi2OK && last.is_finite()).then_some(last);
        Ok(StepEnd::Terminated {
            last_successful_time,
        })
    }

    /// fmi2Terminate.
    pub fn terminate(&mut self) -> Result<()> {
        let s = self.call(|b, c| unsafe { b.fmi2Terminate(c) });
        self.check("fmi2Terminate", s)
    }

    /// fmi2Reset.
    pub fn reset(&mut self) -> Result<()> {
        let s = self.call(|b, c| unsafe { b.fmi2Reset(c) });
        self.check("fmi2Reset", s)
    }

    /// fmi2SetReal.
    pub fn set_real(&mut self, vr: &[u32], values: &[f64]) -> Result<()> {
        assert_eq!(vr.len(), values.len());
        let s =
            self.call(|b, c| unsafe { b.fmi2SetReal(c, vr.as_ptr(), vr.len(), values.as_ptr()) });
        self.check("fmi2SetReal", s)
    }

    /// fmi2GetReal.
    pub fn get_real(&mut self, vr: &[u32], values: &mut [f64]) -> Result<()> {
        assert_eq!(vr.len(), values.len());
        let s = self
            .call(|b, c| unsafe { b.fmi2GetReal(c, vr.as_ptr(), vr.len(), values.as_mut_ptr()) });
        self.check("fmi2GetReal", s)
    }

    /// fmi2SetInteger.
    pub fn set_integer(&mut self, vr: &[u32], values: &[i32]) -> Result<()> {
        assert_eq!(vr.len(), values.len());
        let s = self
            .call(|b, c| unsafe { b.fmi2SetInteger(c, vr.as_ptr(), vr.len(), values.as_ptr()) });
        self.check("fmi2SetInteger", s)
    }

    /// fmi2GetInteger.
    pub fn get_integer(&mut self, vr: &[u32], values: &mut [i32]) -> Result<()> {
        assert_eq!(vr.len(), values.len());
        let s = self.call(|b, c| unsafe {
            b.fmi2GetInteger(c, vr.as_ptr(), vr.len(), values.as_mut_ptr())
        });
        self.check("fmi2GetInteger", s)
    }

    /// fmi2SetBoolean.
    pub fn set_boolean(&mut self, vr: &[u32], values: &[bool]) -> Result<()> {
        assert_eq!(vr.len(), values.len());
        let v: Vec<i32> = values.iter().map(|&b| b as i32).collect();
        let s = self.call(|b, c| unsafe { b.fmi2SetBoolean(c, vr.as_ptr(), vr.len(), v.as_ptr()) });
        self.check("fmi2SetBoolean", s)
    }

    /// fmi2GetBoolean.
    pub fn get_boolean(&mut self, vr: &[u32], values: &mut [bool]) -> Result<()> {
        assert_eq!(vr.len(), values.len());
        let mut v = vec![0i32; vr.len()];
        let s =
            self.call(|b, c| unsafe { b.fmi2GetBoolean(c, vr.as_ptr(), vr.len(), v.as_mut_ptr()) });
        self.check("fmi2GetBoolean", s)?;
        for (o, x) in values.iter_mut().zip(v) {
            *o = x != 0;
        }
        Ok(())
    }

    /// fmi2SetString.
    pub fn set_string(&mut self, vr: &[u32], values: &[String]) -> Result<()> {
        assert_eq!(vr.len(), values.len());
        let strings: Vec<CString> = values
            .iter()
            .map(|s| {
                CString::new(s.as_str())
                    .map_err(|_| Error::System(format!("string value {s:?} contains NUL")))
            })
            .collect::<Result<_>>()?;
        let p: Vec<*const c_char> = strings.iter().map(|s| s.as_ptr()).collect();
        let s = self.call(|b, c| unsafe { b.fmi2SetString(c, vr.as_ptr(), vr.len(), p.as_ptr()) });
        self.check("fmi2SetString", s)
    }

    /// fmi2GetString.
    pub fn get_string(&mut self, vr: &[u32]) -> Result<Vec<String>> {
        let mut p: Vec<*const c_char> = vec![std::ptr::null(); vr.len()];
        // the strings are copied under the lock: they are valid until the next call
        let (s, out) = self.call(|b, c| {
            let s = unsafe { b.fmi2GetString(c, vr.as_ptr(), vr.len(), p.as_mut_ptr()) };
            let out: Vec<String> = p
                .iter()
                .map(|&q| {
                    if q.is_null() {
                        String::new()
                    } else {
                        unsafe { CStr::from_ptr(q) }.to_string_lossy().into_owned()
                    }
                })
                .collect();
            (s, out)
        });
        self.check("fmi2GetString", s)?;
        Ok(out)
    }

    /// fmi2GetFMUstate (needs canGetAndSetFMUstate): a state of this instance, freed when
    /// dropped.
    pub fn get_state(&mut self) -> Result<SavedState> {
        if !self.fmu().md.can_get_and_set_state {
            return Err(Error::System(format!(
                "{}: the FMU cannot get and set its state",
                self.name
            )));
        }
        let mut state: ffi::fmi2FMUstate = std::ptr::null_mut();
        let s = self.call(|b, c| unsafe { b.fmi2GetFMUstate(c, &mut state) });
        self.check("fmi2GetFMUstate", s)?;
        Ok(SavedState {
            handle: self.handle.clone(),
            state,
        })
    }

    /// fmi2SetFMUstate; `time` is the time the state was saved at.
    pub fn set_state(&mut self, state: &SavedState, time: f64) -> Result<()> {
        if !Arc::ptr_eq(&state.handle, &self.handle) || state.state.is_null() {
            return Err(Error::System(format!(
                "{}: the FMU state belongs to another instance or was freed",
                self.name
            )));
        }
        let s = self.call(|b, c| unsafe { b.fmi2SetFMUstate(c, state.state) });
        self.check("fmi2SetFMUstate", s)?;
        self.time = time;
        Ok(())
    }

    /// fmi2FreeFMUstate now, reporting its status (dropping the state frees it too).
    pub fn free_state(&mut self, mut state: SavedState) -> Result<()> {
        let s = state.release();
        self.check("fmi2FreeFMUstate", s)
    }
}

unsafe extern "C" fn calloc_cb(n: usize, size: usize) -> *mut c_void {
    unsafe { libc_calloc(n, size) }
}

unsafe extern "C" fn free_cb(p: *mut c_void) {
    unsafe { libc_free(p) }
}

extern "C" {
    #[link_name = "calloc"]
    fn libc_calloc(n: usize, size: usize) -> *mut c_void;
    #[link_name = "free"]
    fn libc_free(p: *mut c_void);
}
