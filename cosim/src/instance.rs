//! One instance of a loaded FMU, FMI 2.0 or 3.0 behind one interface: safe calls, each
//! checked, errors carrying the FMU's own log messages.
//!
//! The C component lives in a shared [`Handle`] that the instance and its saved FMU
//! states hold: a [`SavedState`] frees itself (fmi2FreeFMUstate, fmi3FreeFMUState) when
//! dropped, and the component is freed (fmi2FreeInstance, fmi3FreeInstance) after the
//! instance and all its states are gone. Every call goes through the handle's lock, so a
//! state dropped on another thread never races a call of the instance.
//!
//! FMI 3.0 differences handled here: the instantiation token and the resource path (a
//! folder path, not a URI) at fmi3InstantiateCoSimulation, with event mode and early return
//! not requested, logging on; the experiment's start and stop time go to
//! fmi3EnterInitializationMode; fmi3DoStep's four out-arguments (a request to terminate
//! ends the run after the complete step; fmi3Discard, whose out-arguments the standard
//! leaves undefined, and an early return, which was not allowed, are errors); values
//! counted in total (`nValues`), arrays included; booleans read as bytes; the log callback
//! receives a finished message.

// fmi2Status is a C enum: u32 where the host's C compiler makes it unsigned, i32 on
// Windows; the statuses are compared as u32 either way
#![allow(clippy::unnecessary_cast)]

use crate::error::{Error, Result};
use crate::fmu::{Fmu, Library};
use crate::values::Values;
use fmi_description::{FmiVersion, VarType};
use fmi_sys::fmi2 as ffi;
use fmi_sys::fmi3 as ffi3;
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

/// The name of status `s` of an FMU of `version`.
fn status_name(version: FmiVersion, s: u32) -> &'static str {
    const V2: [&str; 6] = [
        "fmi2OK",
        "fmi2Warning",
        "fmi2Discard",
        "fmi2Error",
        "fmi2Fatal",
        "fmi2Pending",
    ];
    const V3: [&str; 5] = [
        "fmi3OK",
        "fmi3Warning",
        "fmi3Discard",
        "fmi3Error",
        "fmi3Fatal",
    ];
    let names: &[&str] = match version {
        FmiVersion::V2 => &V2,
        FmiVersion::V3 => &V3,
    };
    names
        .get(s as usize)
        .copied()
        .unwrap_or("an unknown status")
}

/// The C component and what must outlive it (logger buffer, callbacks, name), shared by
/// an instance and its saved states; the instance is freed when the last holder is gone.
struct Handle {
    fmu: Arc<Fmu>,
    component: Mutex<*mut c_void>,
    log: Box<LogBuffer>,
    _callbacks: Option<Box<ffi::fmi2CallbackFunctions>>,
    _name_c: CString,
}

// SAFETY: every use of the component pointer holds the mutex, so calls into the FMU are
// serialised; FMUs with canBeInstantiatedOnlyOncePerProcess=false keep their state in the
// instance, and the log buffer is itself a mutex.
unsafe impl Send for Handle {}
unsafe impl Sync for Handle {}

impl Handle {
    /// Runs `f` with the library and the component, holding the lock.
    fn call<T>(&self, f: impl FnOnce(&Library, *mut c_void) -> T) -> T {
        let c = self.component.lock().unwrap_or_else(|e| e.into_inner());
        f(&self.fmu.library, *c)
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
            // SAFETY: the component came from this library's instantiation; no instance or
            // state refers to it any more.
            match &self.fmu.library {
                Library::V2(b) => unsafe { b.fmi2FreeInstance(c) },
                Library::V3(b) => unsafe { b.fmi3FreeInstance(c) },
            }
        }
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
    /// Frees the state now; the status.
    fn release(&mut self) -> u32 {
        if self.state.is_null() {
            return 0;
        }
        let state = &mut self.state;
        // SAFETY: the state came from this component's get-state function.
        let s = self.handle.call(|lib, c| match lib {
            Library::V2(b) => unsafe { b.fmi2FreeFMUstate(c, state) as u32 },
            Library::V3(b) => unsafe { b.fmi3FreeFMUState(c, state) },
        });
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

/// Why a call was not made (each its own error, never mistaken for a status the FMU
/// returned).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Refused {
    /// The FMU does not export the function.
    NotExported,
    /// The function is FMI 3.0's and the FMU is FMI 2.0.
    Version2,
    /// FMI 2.0 transfers one value per value reference.
    Count,
    /// FMI 2.0 has no values of the type.
    Type,
}

/// The `fmi3Get<Type>`/`fmi3Set<Type>` names of a type.
fn names_3(ty: VarType) -> (&'static str, &'static str) {
    match ty {
        VarType::Float64 => ("fmi3GetFloat64", "fmi3SetFloat64"),
        VarType::Float32 => ("fmi3GetFloat32", "fmi3SetFloat32"),
        VarType::Int8 => ("fmi3GetInt8", "fmi3SetInt8"),
        VarType::UInt8 => ("fmi3GetUInt8", "fmi3SetUInt8"),
        VarType::Int16 => ("fmi3GetInt16", "fmi3SetInt16"),
        VarType::UInt16 => ("fmi3GetUInt16", "fmi3SetUInt16"),
        VarType::Int32 => ("fmi3GetInt32", "fmi3SetInt32"),
        VarType::UInt32 => ("fmi3GetUInt32", "fmi3SetUInt32"),
        VarType::Int64 => ("fmi3GetInt64", "fmi3SetInt64"),
        VarType::UInt64 => ("fmi3GetUInt64", "fmi3SetUInt64"),
        VarType::Boolean => ("fmi3GetBoolean", "fmi3SetBoolean"),
        VarType::String => ("fmi3GetString", "fmi3SetString"),
        VarType::Binary => ("fmi3GetBinary", "fmi3SetBinary"),
    }
}

/// The `fmi2Get<Type>`/`fmi2Set<Type>` names of a type FMI 2.0 has.
fn names_2(ty: VarType) -> Option<(&'static str, &'static str)> {
    Some(match ty {
        VarType::Float64 => ("fmi2GetReal", "fmi2SetReal"),
        VarType::Int32 => ("fmi2GetInteger", "fmi2SetInteger"),
        VarType::Boolean => ("fmi2GetBoolean", "fmi2SetBoolean"),
        VarType::String => ("fmi2GetString", "fmi2SetString"),
        _ => return None,
    })
}

/// The Rust strings of C strings (NULL as empty).
fn strings(p: &[*const c_char]) -> Vec<String> {
    p.iter()
        .map(|&q| {
            if q.is_null() {
                String::new()
            } else {
                // SAFETY: the FMU returned NUL-terminated strings, valid until its next call.
                unsafe { CStr::from_ptr(q) }.to_string_lossy().into_owned()
            }
        })
        .collect()
}

/// C strings of `values`; the error names a value with a NUL.
fn c_strings(values: &[String]) -> Result<Vec<CString>> {
    values
        .iter()
        .map(|s| {
            CString::new(s.as_str())
                .map_err(|_| Error::System(format!("string value {s:?} contains NUL")))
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
            fmu.instances
                .fetch_sub(1, std::sync::atomic::Ordering::SeqCst);
            return Err(Error::System(format!(
                "{}: the FMU declares canBeInstantiatedOnlyOncePerProcess and already has an instance",
                fmu.path.display()
            )));
        }
        let log = Box::<LogBuffer>::default();
        let name_c = CString::new(name)
            .map_err(|_| Error::System(format!("instance name {name:?} contains NUL")))?;
        let token = CString::new(fmu.md.guid.clone())
            .map_err(|_| Error::System("guid contains NUL".into()))?;
        let env = &*log as *const LogBuffer as *mut c_void;
        let (component, callbacks, call) = match &fmu.library {
            Library::V2(b) => {
                let callbacks = Box::new(LogBuffer::callbacks(&log));
                let resources = CString::new(fmu.resource_uri())
                    .map_err(|_| Error::System("path contains NUL".into()))?;
                // SAFETY: all pointers are valid for the call; callbacks and log outlive the
                // instance.
                let c = unsafe {
                    b.fmi2Instantiate(
                        name_c.as_ptr(),
                        ffi::fmi2Type_fmi2CoSimulation,
                        token.as_ptr(),
                        resources.as_ptr(),
                        &*callbacks,
                        0,
                        0,
                    )
                };
                (c, Some(callbacks), "fmi2Instantiate")
            }
            Library::V3(b) => {
                let resources = CString::new(fmu.resource_path())
                    .map_err(|_| Error::System("path contains NUL".into()))?;
                // SAFETY: as above; the log buffer is the instance environment.
                let c = unsafe {
                    b.fmi3InstantiateCoSimulation(
                        name_c.as_ptr(),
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
                (c, None, "fmi3InstantiateCoSimulation")
            }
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
            experiment: (0.0, None),
        };
        if component.is_null() {
            return Err(Error::Fmu {
                component: name.to_string(),
                call,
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

    /// The FMI version of its FMU.
    pub fn version(&self) -> FmiVersion {
        self.handle.fmu.md.fmi_version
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

    /// Ok for OK and Warning (the same numbers in both versions), else the error of `call`.
    fn check(&self, call: &'static str, status: u32) -> Result<()> {
        if status <= 1 {
            Ok(())
        } else {
            Err(Error::Fmu {
                component: self.name.clone(),
                call,
                status: status_name(self.version(), status),
                time: self.time,
                log: self.error_log(),
            })
        }
    }

    /// Runs `f` with the library and the component (under the handle's lock).
    fn call<T>(&self, f: impl FnOnce(&Library, *mut c_void) -> T) -> T {
        self.handle.call(f)
    }

    /// `call` (named `names.0` in 2.0, `names.1` in 3.0) and its check.
    fn lifecycle(
        &mut self,
        names: (&'static str, &'static str),
        f: impl FnOnce(&Library, *mut c_void) -> u32,
    ) -> Result<()> {
        let s = self.call(f);
        let name = match self.version() {
            FmiVersion::V2 => names.0,
            FmiVersion::V3 => names.1,
        };
        self.check(name, s)
    }

    /// The experiment: fmi2SetupExperiment (no tolerance) in FMI 2.0; in FMI 3.0 the start
    /// and stop time are kept for fmi3EnterInitializationMode.
    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<()> {
        self.time = start;
        self.experiment = (start, stop);
        match self.version() {
            FmiVersion::V2 => self.lifecycle(("fmi2SetupExperiment", ""), |lib, c| match lib {
                // SAFETY: a live component.
                Library::V2(b) => unsafe {
                    b.fmi2SetupExperiment(
                        c,
                        0,
                        0.0,
                        start,
                        stop.is_some() as i32,
                        stop.unwrap_or(0.0),
                    ) as u32
                },
                Library::V3(_) => unreachable!("version checked"),
            }),
            FmiVersion::V3 => Ok(()),
        }
    }

    /// fmi3EnterConfigurationMode (FMI 3.0, from the instantiated state: structural
    /// parameters may then be set).
    pub fn enter_configuration_mode(&mut self) -> Result<()> {
        self.configuration("fmi3EnterConfigurationMode", |b, c| {
            match &b.fmi3EnterConfigurationMode {
                // SAFETY: a live component.
                Ok(f) => Ok(unsafe { f(c) }),
                Err(_) => Err(Refused::NotExported),
            }
        })
    }

    /// fmi3ExitConfigurationMode (back to the instantiated state).
    pub fn exit_configuration_mode(&mut self) -> Result<()> {
        self.configuration("fmi3ExitConfigurationMode", |b, c| {
            match &b.fmi3ExitConfigurationMode {
                // SAFETY: a live component.
                Ok(f) => Ok(unsafe { f(c) }),
                Err(_) => Err(Refused::NotExported),
            }
        })
    }

    /// A configuration-mode call `name` of an FMI 3.0 instance.
    fn configuration(
        &mut self,
        name: &'static str,
        f: impl FnOnce(&ffi3::Fmi3Binding, *mut c_void) -> std::result::Result<u32, Refused>,
    ) -> Result<()> {
        let s = self.call(|lib, c| match lib {
            Library::V3(b) => f(b, c),
            Library::V2(_) => Err(Refused::Version2),
        });
        match s {
            Ok(s) => self.check(name, s),
            Err(Refused::Version2) => Err(Error::System(format!(
                "{}: FMI 2.0 has no configuration mode ({name})",
                self.name
            ))),
            Err(_) => Err(Error::System(format!(
                "{}: the FMU does not export {name}, needed to set a structural parameter",
                self.name
            ))),
        }
    }

    /// fmi2EnterInitializationMode, or fmi3EnterInitializationMode with the experiment's
    /// start and stop time (no tolerance).
    pub fn enter_initialization_mode(&mut self) -> Result<()> {
        let (start, stop) = self.experiment;
        self.lifecycle(
            ("fmi2EnterInitializationMode", "fmi3EnterInitializationMode"),
            |lib, c| match lib {
                // SAFETY: a live component.
                Library::V2(b) => unsafe { b.fmi2EnterInitializationMode(c) as u32 },
                Library::V3(b) => unsafe {
                    b.fmi3EnterInitializationMode(
                        c,
                        false,
                        0.0,
                        start,
                        stop.is_some(),
                        stop.unwrap_or(0.0),
                    )
                },
            },
        )
    }

    /// fmi2ExitInitializationMode, fmi3ExitInitializationMode (to step mode: no event mode).
    pub fn exit_initialization_mode(&mut self) -> Result<()> {
        self.lifecycle(
            ("fmi2ExitInitializationMode", "fmi3ExitInitializationMode"),
            |lib, c| match lib {
                // SAFETY: a live component.
                Library::V2(b) => unsafe { b.fmi2ExitInitializationMode(c) as u32 },
                Library::V3(b) => unsafe { b.fmi3ExitInitializationMode(c) },
            },
        )
    }

    /// One communication step from `t` by `h`. A request to terminate ends the step as
    /// [`StepEnd::Terminated`]; a discarded step without one is an error (a fixed-step
    /// master cannot retry it with a smaller step).
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<StepEnd> {
        self.time = t;
        if self.version() == FmiVersion::V3 {
            return self.do_step_3(t, h);
        }
        let s = self.call(|lib, c| match lib {
            // SAFETY: a live component.
            Library::V2(b) => unsafe { b.fmi2DoStep(c, t, h, 1) as u32 },
            Library::V3(_) => unreachable!("version checked"),
        });
        if s == ffi::fmi2Status_fmi2Discard as u32 {
            return self.discarded(t);
        }
        self.check("fmi2DoStep", s)?;
        self.time = t + h;
        Ok(StepEnd::Completed)
    }

    /// fmi3DoStep, its four out-arguments honoured: with fmi3OK or fmi3Warning a request to
    /// terminate ends the run after this complete step; fmi3Discard is an error (the
    /// standard leaves the out-arguments undefined then, and a fixed-step master cannot
    /// retry the step), an early return (not allowed) too.
    fn do_step_3(&mut self, t: f64, h: f64) -> Result<StepEnd> {
        // the flags read as bytes: a byte other than 0 or 1 from the FMU is no Rust bool
        let (mut event, mut terminate, mut early, mut last) = (0u8, 0u8, 0u8, f64::NAN);
        let flag = |x: &mut u8| (x as *mut u8).cast::<bool>();
        let s = self.call(|lib, c| match lib {
            // SAFETY: a live component; the four out-arguments are valid (one byte each for
            // the fmi3Booleans).
            Library::V3(b) => unsafe {
                b.fmi3DoStep(
                    c,
                    t,
                    h,
                    false,
                    flag(&mut event),
                    flag(&mut terminate),
                    flag(&mut early),
                    &mut last,
                )
            },
            Library::V2(_) => unreachable!("version checked"),
        });
        if s == ffi3::fmi3Status_fmi3Discard {
            return Err(Error::System(format!(
                "{}: fmi3DoStep returned fmi3Discard at t = {t} s: the step was not computed, and the fixed-step master cannot retry it with a smaller one; try a smaller --step{}",
                self.name,
                self.error_log()
            )));
        }
        self.check("fmi3DoStep", s)?;
        let last_successful_time = last.is_finite().then_some(last);
        if early != 0 {
            return Err(Error::System(format!(
                "{}: fmi3DoStep returned early at t = {} s although early return was not allowed (earlyReturnAllowed = false)",
                self.name,
                last_successful_time.unwrap_or(t)
            )));
        }
        self.time = t + h;
        Ok(if terminate != 0 {
            StepEnd::Terminated {
                completed: true,
                last_successful_time,
            }
        } else {
            StepEnd::Completed
        })
    }

    /// After a discarded FMI 2.0 step from `t`: the terminated status and the last
    /// successful time.
    fn discarded(&mut self, t: f64) -> Result<StepEnd> {
        let mut terminated: ffi::fmi2Boolean = 0;
        let asked = self.call(|lib, c| match lib {
            Library::V2(b) => match &b.fmi2GetBooleanStatus {
                // SAFETY: one output value.
                Ok(f) => unsafe { f(c, ffi::fmi2StatusKind_fmi2Terminated, &mut terminated) },
                Err(_) => ffi::fmi2Status_fmi2Error,
            },
            Library::V3(_) => ffi::fmi2Status_fmi2Error,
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
        let reported = self.call(|lib, c| match lib {
            Library::V2(b) => match &b.fmi2GetRealStatus {
                // SAFETY: one output value.
                Ok(f) => unsafe { f(c, ffi::fmi2StatusKind_fmi2LastSuccessfulTime, &mut last) },
                Err(_) => ffi::fmi2Status_fmi2Error,
            },
            Library::V3(_) => ffi::fmi2Status_fmi2Error,
        });
        let last_successful_time =
            (reported == ffi::fmi2Status_fmi2OK && last.is_finite()).then_some(last);
        Ok(StepEnd::Terminated {
            completed: false,
            last_successful_time,
        })
    }

    /// fmi2Terminate, fmi3Terminate.
    pub fn terminate(&mut self) -> Result<()> {
        self.lifecycle(("fmi2Terminate", "fmi3Terminate"), |lib, c| match lib {
            // SAFETY: a live component.
            Library::V2(b) => unsafe { b.fmi2Terminate(c) as u32 },
            Library::V3(b) => unsafe { b.fmi3Terminate(c) },
        })
    }

    /// fmi2Reset, fmi3Reset.
    pub fn reset(&mut self) -> Result<()> {
        self.lifecycle(("fmi2Reset", "fmi3Reset"), |lib, c| match lib {
            // SAFETY: a live component.
            Library::V2(b) => unsafe { b.fmi2Reset(c) as u32 },
            Library::V3(b) => unsafe { b.fmi3Reset(c) },
        })
    }

    /// The error of a value count that does not fit the call.
    fn count_error(&self, call: &str, nvr: usize, n: usize) -> Error {
        Error::System(format!(
            "{}: {call} of {nvr} value reference(s) with {n} value(s): FMI 2.0 transfers one value per value reference",
            self.name
        ))
    }

    /// Float64 values (fmi2GetReal, fmi3GetFloat64): `values` holds them all, an array's
    /// in row-major order (in 2.0 one per value reference).
    pub fn get_real(&mut self, vr: &[u32], values: &mut [f64]) -> Result<()> {
        let (nvr, n) = (vr.len(), values.len());
        let s = self.call(|lib, c| match lib {
            // SAFETY: nvr value references, n values.
            Library::V2(b) if nvr == n => {
                Ok(unsafe { b.fmi2GetReal(c, vr.as_ptr(), nvr, values.as_mut_ptr()) as u32 })
            }
            Library::V2(_) => Err(Refused::Count),
            Library::V3(b) => {
                Ok(unsafe { b.fmi3GetFloat64(c, vr.as_ptr(), nvr, values.as_mut_ptr(), n) })
            }
        });
        self.checked_transfer(VarType::Float64, true, s, nvr, n)
    }

    /// Sets Float64 values (fmi2SetReal, fmi3SetFloat64), counted as in [`Instance::get_real`].
    pub fn set_real(&mut self, vr: &[u32], values: &[f64]) -> Result<()> {
        let (nvr, n) = (vr.len(), values.len());
        let s = self.call(|lib, c| match lib {
            // SAFETY: nvr value references, n values.
            Library::V2(b) if nvr == n => {
                Ok(unsafe { b.fmi2SetReal(c, vr.as_ptr(), nvr, values.as_ptr()) as u32 })
            }
            Library::V2(_) => Err(Refused::Count),
            Library::V3(b) => {
                Ok(unsafe { b.fmi3SetFloat64(c, vr.as_ptr(), nvr, values.as_ptr(), n) })
            }
        });
        self.checked_transfer(VarType::Float64, false, s, nvr, n)
    }

    /// The check of a get (`get`) or set of `ty`: its status, or why it was not made.
    fn checked_transfer(
        &self,
        ty: VarType,
        get: bool,
        s: std::result::Result<u32, Refused>,
        nvr: usize,
        n: usize,
    ) -> Result<()> {
        let pick = |(g, st): (&'static str, &'static str)| if get { g } else { st };
        let call = match self.version() {
            FmiVersion::V2 => names_2(ty).map_or("fmi2", pick),
            FmiVersion::V3 => pick(names_3(ty)),
        };
        match s {
            Ok(s) => self.check(call, s),
            Err(Refused::Count) => Err(self.count_error(call, nvr, n)),
            Err(_) => Err(Error::System(format!(
                "{}: FMI 2.0 has no {} values",
                self.name,
                ty.name()
            ))),
        }
    }

    /// `count` values of type `ty` of the variables `vr` (their sizes summed), read in
    /// one call.
    pub fn get_values(&mut self, ty: VarType, vr: &[u32], count: usize) -> Result<Values> {
        let nvr = vr.len();
        let mut out = Values::zeros(ty, count);
        macro_rules! get3 {
            ($b:expr, $c:expr, $f:ident, $v:expr) => {
                // SAFETY: nvr value references, count values.
                unsafe { $b.$f($c, vr.as_ptr(), nvr, $v.as_mut_ptr(), count) }
            };
        }
        let s = self.call(|lib, c| {
            Ok(match (lib, &mut out) {
                (Library::V3(b), Values::Float64(v)) => get3!(b, c, fmi3GetFloat64, v),
                (Library::V3(b), Values::Float32(v)) => get3!(b, c, fmi3GetFloat32, v),
                (Library::V3(b), Values::Int8(v)) => get3!(b, c, fmi3GetInt8, v),
                (Library::V3(b), Values::UInt8(v)) => get3!(b, c, fmi3GetUInt8, v),
                (Library::V3(b), Values::Int16(v)) => get3!(b, c, fmi3GetInt16, v),
                (Library::V3(b), Values::UInt16(v)) => get3!(b, c, fmi3GetUInt16, v),
                (Library::V3(b), Values::Int32(v)) => get3!(b, c, fmi3GetInt32, v),
                (Library::V3(b), Values::UInt32(v)) => get3!(b, c, fmi3GetUInt32, v),
                (Library::V3(b), Values::Int64(v)) => get3!(b, c, fmi3GetInt64, v),
                (Library::V3(b), Values::UInt64(v)) => get3!(b, c, fmi3GetUInt64, v),
                (Library::V3(b), Values::Boolean(v)) => {
                    // read as bytes: a byte other than 0 or 1 from the FMU is no Rust bool
                    let mut bytes = vec![0u8; count];
                    // SAFETY: count one-byte values (fmi3Boolean is C bool, one byte).
                    let s = unsafe {
                        b.fmi3GetBoolean(
                            c,
                            vr.as_ptr(),
                            nvr,
                            bytes.as_mut_ptr().cast::<bool>(),
                            count,
                        )
                    };
                    *v = bytes.iter().map(|&x| x != 0).collect();
                    s
                }
                (Library::V3(b), Values::String(v)) => {
                    let mut p: Vec<*const c_char> = vec![std::ptr::null(); count];
                    let s = get3!(b, c, fmi3GetString, p);
                    // copied under the lock: the strings are valid until the next call
                    *v = strings(&p);
                    s
                }
                (Library::V3(b), Values::Binary(v)) => {
                    let mut sizes = vec![0usize; count];
                    let mut p: Vec<*const u8> = vec![std::ptr::null(); count];
                    // SAFETY: nvr value references, count sizes and pointers.
                    let s = unsafe {
                        b.fmi3GetBinary(
                            c,
                            vr.as_ptr(),
                            nvr,
                            sizes.as_mut_ptr(),
                            p.as_mut_ptr(),
                            count,
                        )
                    };
                    if s <= 1 {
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
                (Library::V2(_), _) if nvr != count => return Err(Refused::Count),
                (Library::V2(b), Values::Float64(v)) => unsafe {
                    // SAFETY: nvr values.
                    b.fmi2GetReal(c, vr.as_ptr(), nvr, v.as_mut_ptr()) as u32
                },
                (Library::V2(b), Values::Int32(v)) => unsafe {
                    // SAFETY: nvr values.
                    b.fmi2GetInteger(c, vr.as_ptr(), nvr, v.as_mut_ptr()) as u32
                },
                (Library::V2(b), Values::Boolean(v)) => {
                    let mut i = vec![0i32; nvr];
                    // SAFETY: nvr values.
                    let s = unsafe { b.fmi2GetBoolean(c, vr.as_ptr(), nvr, i.as_mut_ptr()) } as u32;
                    *v = i.iter().map(|&x| x != 0).collect();
                    s
                }
                (Library::V2(b), Values::String(v)) => {
                    let mut p: Vec<*const c_char> = vec![std::ptr::null(); nvr];
                    // SAFETY: nvr values.
                    let s = unsafe { b.fmi2GetString(c, vr.as_ptr(), nvr, p.as_mut_ptr()) } as u32;
                    *v = strings(&p);
                    s
                }
                (Library::V2(_), _) => return Err(Refused::Type),
            })
        });
        self.checked_transfer(ty, true, s, nvr, count)?;
        Ok(out)
    }

    /// Sets `values` on the variables `vr` (their sizes summed), in one call.
    pub fn set_values(&mut self, vr: &[u32], values: &Values) -> Result<()> {
        let (nvr, count) = (vr.len(), values.len());
        macro_rules! set3 {
            ($b:expr, $c:expr, $f:ident, $v:expr) => {
                // SAFETY: nvr value references, count values.
                unsafe { $b.$f($c, vr.as_ptr(), nvr, $v.as_ptr(), count) }
            };
        }
        let c_strs = match values {
            Values::String(v) => c_strings(v)?,
            _ => vec![],
        };
        let s = self.call(|lib, c| {
            Ok(match (lib, values) {
                (Library::V3(b), Values::Float64(v)) => set3!(b, c, fmi3SetFloat64, v),
                (Library::V3(b), Values::Float32(v)) => set3!(b, c, fmi3SetFloat32, v),
                (Library::V3(b), Values::Int8(v)) => set3!(b, c, fmi3SetInt8, v),
                (Library::V3(b), Values::UInt8(v)) => set3!(b, c, fmi3SetUInt8, v),
                (Library::V3(b), Values::Int16(v)) => set3!(b, c, fmi3SetInt16, v),
                (Library::V3(b), Values::UInt16(v)) => set3!(b, c, fmi3SetUInt16, v),
                (Library::V3(b), Values::Int32(v)) => set3!(b, c, fmi3SetInt32, v),
                (Library::V3(b), Values::UInt32(v)) => set3!(b, c, fmi3SetUInt32, v),
                (Library::V3(b), Values::Int64(v)) => set3!(b, c, fmi3SetInt64, v),
                (Library::V3(b), Values::UInt64(v)) => set3!(b, c, fmi3SetUInt64, v),
                (Library::V3(b), Values::Boolean(v)) => set3!(b, c, fmi3SetBoolean, v),
                (Library::V3(b), Values::String(_)) => {
                    let p: Vec<*const c_char> = c_strs.iter().map(|s| s.as_ptr()).collect();
                    set3!(b, c, fmi3SetString, p)
                }
                (Library::V3(b), Values::Binary(v)) => {
                    let sizes: Vec<usize> = v.iter().map(Vec::len).collect();
                    let p: Vec<*const u8> = v.iter().map(|x| x.as_ptr()).collect();
                    // SAFETY: nvr value references, count sizes and pointers.
                    unsafe {
                        b.fmi3SetBinary(c, vr.as_ptr(), nvr, sizes.as_ptr(), p.as_ptr(), count)
                    }
                }
                (Library::V2(_), _) if nvr != count => return Err(Refused::Count),
                (Library::V2(b), Values::Float64(v)) => unsafe {
                    // SAFETY: nvr values.
                    b.fmi2SetReal(c, vr.as_ptr(), nvr, v.as_ptr()) as u32
                },
                (Library::V2(b), Values::Int32(v)) => unsafe {
                    // SAFETY: nvr values.
                    b.fmi2SetInteger(c, vr.as_ptr(), nvr, v.as_ptr()) as u32
                },
                (Library::V2(b), Values::Boolean(v)) => {
                    let i: Vec<i32> = v.iter().map(|&x| x as i32).collect();
                    // SAFETY: nvr values.
                    unsafe { b.fmi2SetBoolean(c, vr.as_ptr(), nvr, i.as_ptr()) as u32 }
                }
                (Library::V2(b), Values::String(_)) => {
                    let p: Vec<*const c_char> = c_strs.iter().map(|s| s.as_ptr()).collect();
                    // SAFETY: nvr values.
                    unsafe { b.fmi2SetString(c, vr.as_ptr(), nvr, p.as_ptr()) as u32 }
                }
                (Library::V2(_), _) => return Err(Refused::Type),
            })
        });
        self.checked_transfer(values.var_type(), false, s, nvr, count)
    }

    /// Saves the FMU state (needs canGetAndSetFMUstate/canGetAndSetFMUState): a state of
    /// this instance, freed when dropped.
    pub fn get_state(&mut self) -> Result<SavedState> {
        if !self.fmu().md.can_get_and_set_state {
            return Err(Error::System(format!(
                "{}: the FMU cannot get and set its state",
                self.name
            )));
        }
        let mut state: *mut c_void = std::ptr::null_mut();
        self.lifecycle(("fmi2GetFMUstate", "fmi3GetFMUState"), |lib, c| match lib {
            // SAFETY: a live component, one out-pointer.
            Library::V2(b) => unsafe { b.fmi2GetFMUstate(c, &mut state) as u32 },
            Library::V3(b) => unsafe { b.fmi3GetFMUState(c, &mut state) },
        })?;
        Ok(SavedState {
            handle: self.handle.clone(),
            state,
        })
    }

    /// Restores a saved state; `time` is the time it was saved at.
    pub fn set_state(&mut self, state: &SavedState, time: f64) -> Result<()> {
        if !Arc::ptr_eq(&state.handle, &self.handle) || state.state.is_null() {
            return Err(Error::System(format!(
                "{}: the FMU state belongs to another instance or was freed",
                self.name
            )));
        }
        let st = state.state;
        self.lifecycle(("fmi2SetFMUstate", "fmi3SetFMUState"), |lib, c| match lib {
            // SAFETY: a state of this component.
            Library::V2(b) => unsafe { b.fmi2SetFMUstate(c, st) as u32 },
            Library::V3(b) => unsafe { b.fmi3SetFMUState(c, st) },
        })?;
        self.time = time;
        Ok(())
    }

    /// Frees a saved state now, reporting its status (dropping the state frees it too).
    pub fn free_state(&mut self, mut state: SavedState) -> Result<()> {
        let s = state.release();
        let name = match self.version() {
            FmiVersion::V2 => "fmi2FreeFMUstate",
            FmiVersion::V3 => "fmi3FreeFMUState",
        };
        self.check(name, s)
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
