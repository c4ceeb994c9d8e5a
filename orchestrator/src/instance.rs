//! One instance of a loaded FMU: safe calls, each checked, errors carrying the FMU's own
//! log messages.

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

extern "C" {
    fn boomsim_logger(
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
pub unsafe extern "C" fn boomsim_log_sink(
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

/// A live FMU instance (freed on drop).
pub struct Instance {
    fmu: Arc<Fmu>,
    name: String,
    component: ffi::fmi2Component,
    log: Box<LogBuffer>,
    _callbacks: Box<ffi::fmi2CallbackFunctions>,
    _name_c: CString,
    time: f64,
}

// SAFETY: an instance is used from one thread at a time (it is moved, not shared), and
// FMUs with canBeInstantiatedOnlyOncePerProcess=false keep their state in the instance.
unsafe impl Send for Instance {}

impl std::fmt::Debug for Instance {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Instance")
            .field("name", &self.name)
            .finish()
    }
}

/// A saved FMU state of an instance.
#[derive(Debug)]
pub struct SavedState(ffi::fmi2FMUstate);

// SAFETY: the state is an opaque block owned by the instance's FMU, freed by that instance.
unsafe impl Send for SavedState {}

impl Instance {
    pub(crate) fn new(fmu: Arc<Fmu>, name: &str) -> Result<Instance> {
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
        type Variadic = unsafe extern "C" fn(
            *mut c_void,
            *const c_char,
            ffi::fmi2Status,
            *const c_char,
            *const c_char,
            ...
        );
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
            >(boomsim_logger)
        };
        let callbacks = Box::new(ffi::fmi2CallbackFunctions {
            logger: Some(logger),
            allocateMemory: Some(calloc_cb),
            freeMemory: Some(free_cb),
            stepFinished: None,
            componentEnvironment: &*log as *const LogBuffer as *mut c_void,
        });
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
        let mut inst = Instance {
            fmu,
            name: name.to_string(),
            component,
            log,
            _callbacks: callbacks,
            _name_c: name_c,
            time: 0.0,
        };
        if inst.component.is_null() {
            let log = inst.error_log();
            inst.component = std::ptr::null_mut();
            return Err(Error::Fmu {
                component: name.to_string(),
                call: "fmi2Instantiate",
                status: "NULL",
                time: 0.0,
                log,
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
        &self.fmu
    }

    /// Every message logged so far (status, category, text).
    pub fn messages(&self) -> Vec<(u32, String, String)> {
        self.log
            .messages
            .lock()
            .map(|m| m.clone())
            .unwrap_or_default()
    }

    fn error_log(&self) -> String {
        let m = self
            .log
            .messages
            .lock()
            .map(|m| m.clone())
            .unwrap_or_default();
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

    fn b(&self) -> &ffi::Fmi2Binding {
        &self.fmu.binding
    }

    /// fmi2SetupExperiment (no tolerance).
    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<()> {
        self.time = start;
        let s = unsafe {
            self.b().fmi2SetupExperiment(
                self.component,
                0,
                0.0,
                start,
                stop.is_some() as i32,
                stop.unwrap_or(0.0),
            )
        };
        self.check("fmi2SetupExperiment", s)
    }

    /// fmi2EnterInitializationMode.
    pub fn enter_initialization_mode(&mut self) -> Result<()> {
        let s = unsafe { self.b().fmi2EnterInitializationMode(self.component) };
        self.check("fmi2EnterInitializationMode", s)
    }

    /// fmi2ExitInitializationMode.
    pub fn exit_initialization_mode(&mut self) -> Result<()> {
        let s = unsafe { self.b().fmi2ExitInitializationMode(self.component) };
        self.check("fmi2ExitInitializationMode", s)
    }

    /// fmi2DoStep from `t` by `h`.
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<()> {
        self.time = t;
        let s = unsafe { self.b().fmi2DoStep(self.component, t, h, 1) };
        self.check("fmi2DoStep", s)?;
        self.time = t + h;
        Ok(())
    }

    /// fmi2Terminate.
    pub fn terminate(&mut self) -> Result<()> {
        let s = unsafe { self.b().fmi2Terminate(self.component) };
        self.check("fmi2Terminate", s)
    }

    /// fmi2Reset.
    pub fn reset(&mut self) -> Result<()> {
        let s = unsafe { self.b().fmi2Reset(self.component) };
        self.check("fmi2Reset", s)
    }

    /// fmi2SetReal.
    pub fn set_real(&mut self, vr: &[u32], values: &[f64]) -> Result<()> {
        assert_eq!(vr.len(), values.len());
        let s = unsafe {
            self.b()
                .fmi2SetReal(self.component, vr.as_ptr(), vr.len(), values.as_ptr())
        };
        self.check("fmi2SetReal", s)
    }

    /// fmi2GetReal.
    pub fn get_real(&mut self, vr: &[u32], values: &mut [f64]) -> Result<()> {
        assert_eq!(vr.len(), values.len());
        let s = unsafe {
            self.b()
                .fmi2GetReal(self.component, vr.as_ptr(), vr.len(), values.as_mut_ptr())
        };
        self.check("fmi2GetReal", s)
    }

    /// fmi2SetInteger.
    pub fn set_integer(&mut self, vr: &[u32], values: &[i32]) -> Result<()> {
        assert_eq!(vr.len(), values.len());
        let s = unsafe {
            self.b()
                .fmi2SetInteger(self.component, vr.as_ptr(), vr.len(), values.as_ptr())
        };
        self.check("fmi2SetInteger", s)
    }

    /// fmi2GetInteger.
    pub fn get_integer(&mut self, vr: &[u32], values: &mut [i32]) -> Result<()> {
        assert_eq!(vr.len(), values.len());
        let s = unsafe {
            self.b()
                .fmi2GetInteger(self.component, vr.as_ptr(), vr.len(), values.as_mut_ptr())
        };
        self.check("fmi2GetInteger", s)
    }

    /// fmi2SetBoolean.
    pub fn set_boolean(&mut self, vr: &[u32], values: &[bool]) -> Result<()> {
        assert_eq!(vr.len(), values.len());
        let v: Vec<i32> = values.iter().map(|&b| b as i32).collect();
        let s = unsafe {
            self.b()
                .fmi2SetBoolean(self.component, vr.as_ptr(), vr.len(), v.as_ptr())
        };
        self.check("fmi2SetBoolean", s)
    }

    /// fmi2GetBoolean.
    pub fn get_boolean(&mut self, vr: &[u32], values: &mut [bool]) -> Result<()> {
        assert_eq!(vr.len(), values.len());
        let mut v = vec![0i32; vr.len()];
        let s = unsafe {
            self.b()
                .fmi2GetBoolean(self.component, vr.as_ptr(), vr.len(), v.as_mut_ptr())
        };
        self.check("fmi2GetBoolean", s)?;
        for (o, x) in values.iter_mut().zip(v) {
            *o = x != 0;
        }
        Ok(())
    }

    /// fmi2SetString.
    pub fn set_string(&mut self, vr: &[u32], values: &[String]) -> Result<()> {
        assert_eq!(vr.len(), values.len());
        let c: Vec<CString> = values
            .iter()
            .map(|s| {
                CString::new(s.as_str())
                    .map_err(|_| Error::System(format!("string value {s:?} contains NUL")))
            })
            .collect::<Result<_>>()?;
        let p: Vec<*const c_char> = c.iter().map(|s| s.as_ptr()).collect();
        let s = unsafe {
            self.b()
                .fmi2SetString(self.component, vr.as_ptr(), vr.len(), p.as_ptr())
        };
        self.check("fmi2SetString", s)
    }

    /// fmi2GetString.
    pub fn get_string(&mut self, vr: &[u32]) -> Result<Vec<String>> {
        let mut p: Vec<*const c_char> = vec![std::ptr::null(); vr.len()];
        let s = unsafe {
            self.b()
                .fmi2GetString(self.component, vr.as_ptr(), vr.len(), p.as_mut_ptr())
        };
        self.check("fmi2GetString", s)?;
        Ok(p.iter()
            .map(|&q| {
                if q.is_null() {
                    String::new()
                } else {
                    unsafe { CStr::from_ptr(q) }.to_string_lossy().into_owned()
                }
            })
            .collect())
    }

    /// fmi2GetFMUstate (needs canGetAndSetFMUstate).
    pub fn get_state(&mut self) -> Result<SavedState> {
        if !self.fmu.md.can_get_and_set_state {
            return Err(Error::System(format!(
                "{}: the FMU cannot get and set its state",
                self.name
            )));
        }
        let mut state: ffi::fmi2FMUstate = std::ptr::null_mut();
        let s = unsafe { self.b().fmi2GetFMUstate(self.component, &mut state) };
        self.check("fmi2GetFMUstate", s)?;
        Ok(SavedState(state))
    }

    /// fmi2SetFMUstate; `time` is the time the state was saved at.
    pub fn set_state(&mut self, state: &SavedState, time: f64) -> Result<()> {
        let s = unsafe { self.b().fmi2SetFMUstate(self.component, state.0) };
        self.check("fmi2SetFMUstate", s)?;
        self.time = time;
        Ok(())
    }

    /// fmi2FreeFMUstate.
    pub fn free_state(&mut self, mut state: SavedState) -> Result<()> {
        let s = unsafe { self.b().fmi2FreeFMUstate(self.component, &mut state.0) };
        self.check("fmi2FreeFMUstate", s)
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        if self.fmu.md.only_once_per_process {
            self.fmu
                .instances
                .fetch_sub(1, std::sync::atomic::Ordering::SeqCst);
        }
        if !self.component.is_null() {
            // SAFETY: the component came from fmi2Instantiate of this binding.
            unsafe { self.fmu.binding.fmi2FreeInstance(self.component) };
        }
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
