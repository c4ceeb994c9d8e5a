//! FMI 2.0 as the shared instance shell sees it: its status codes, its state machine
//! ([`crate::state`]) and `fmi2CallbackLogger`.

use crate::state::{allowed, Func, State};
use fmi_sys::fmi2 as ffi;
use fmu_export::logger::to_cstring;
use fmu_export::Version;
use std::ffi::{c_void, CStr};

/// FMI 2.0 co-simulation, the [`Version`] of this layer's instances.
#[derive(Debug, Clone, Copy)]
pub struct Fmi2;

impl Version for Fmi2 {
    type Status = ffi::fmi2Status;
    const OK: ffi::fmi2Status = ffi::fmi2Status_fmi2OK;
    const WARNING: ffi::fmi2Status = ffi::fmi2Status_fmi2Warning;
    const ERROR: ffi::fmi2Status = ffi::fmi2Status_fmi2Error;
    const FATAL: ffi::fmi2Status = ffi::fmi2Status_fmi2Fatal;

    type State = State;
    const INSTANTIATED: State = State::Instantiated;
    const INITIALIZATION_MODE: State = State::InitializationMode;
    const STEPPING: State = State::StepComplete;
    const TERMINATED: State = State::Terminated;
    const ERROR_STATE: State = State::Error;
    const FATAL_STATE: State = State::Fatal;

    type Func = Func;
    fn allowed(func: Func, state: State) -> bool {
        allowed(func, state)
    }

    type View = ();

    type Callback = ffi::fmi2CallbackLogger;
    /// printf-like, given the instance name: `%` is escaped.
    unsafe fn send(
        callback: ffi::fmi2CallbackLogger,
        environment: *mut c_void,
        instance_name: &CStr,
        status: ffi::fmi2Status,
        category: &CStr,
        message: &str,
    ) {
        if let Some(callback) = callback {
            let message = to_cstring(&message.replace('%', "%%"));
            // SAFETY: all strings are NUL-terminated and outlive the call; the callback
            // was given to fmi2Instantiate for exactly this use.
            unsafe {
                callback(
                    environment,
                    instance_name.as_ptr(),
                    status,
                    category.as_ptr(),
                    message.as_ptr(),
                );
            }
        }
    }
}
