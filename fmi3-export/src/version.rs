//! FMI 3.0 as the shared instance shell sees it: its status codes, its state machine
//! ([`crate::state`]), the array table its instances hold and `fmi3LogMessageCallback`.

use crate::state::{allowed, Func, State};
use crate::variables::Index;
use fmi_sys::fmi3 as ffi;
use fmu_export::logger::to_cstring;
use fmu_export::Version;
use std::ffi::{c_void, CStr};

/// FMI 3.0 co-simulation, the [`Version`] of this layer's instances.
#[derive(Debug, Clone, Copy)]
pub struct Fmi3;

impl Version for Fmi3 {
    type Status = ffi::fmi3Status;
    const OK: ffi::fmi3Status = ffi::fmi3Status_fmi3OK;
    const WARNING: ffi::fmi3Status = ffi::fmi3Status_fmi3Warning;
    const ERROR: ffi::fmi3Status = ffi::fmi3Status_fmi3Error;
    const FATAL: ffi::fmi3Status = ffi::fmi3Status_fmi3Fatal;

    type State = State;
    const INSTANTIATED: State = State::Instantiated;
    const INITIALIZATION_MODE: State = State::InitializationMode;
    const STEPPING: State = State::StepMode;
    const TERMINATED: State = State::Terminated;
    const ERROR_STATE: State = State::Error;
    const FATAL_STATE: State = State::Fatal;

    type Func = Func;
    fn allowed(func: Func, state: State) -> bool {
        allowed(func, state)
    }

    /// The 3.0 variables resolved against the instance's store.
    type View = Index;

    type Callback = ffi::fmi3LogMessageCallback;
    /// A finished message (the instance name is not passed).
    unsafe fn send(
        callback: ffi::fmi3LogMessageCallback,
        environment: *mut c_void,
        _instance_name: &CStr,
        status: ffi::fmi3Status,
        category: &CStr,
        message: &str,
    ) {
        if let Some(callback) = callback {
            let message = to_cstring(message);
            // SAFETY: all strings are NUL-terminated and outlive the call; the callback
            // was given to fmi3InstantiateCoSimulation as logMessage for exactly this use.
            unsafe { callback(environment, status, category.as_ptr(), message.as_ptr()) }
        }
    }
}
