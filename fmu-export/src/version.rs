//! What differs between the FMI versions, as far as the shared instance shell
//! ([`crate::instance`]) and logger ([`crate::logger`]) are concerned: the C status type, the
//! states of the version's state machine and which calls they admit, and how the
//! environment's logger callback is called. Each per-version layer implements [`Version`]
//! once, on a marker type.

use std::ffi::{c_void, CStr};
use std::fmt::Debug;

/// One FMI version's status codes, state machine and logger callback.
pub trait Version: 'static {
    /// The C status type (`fmi2Status`, `fmi3Status`).
    type Status: Copy;
    /// The status of a call that succeeded.
    const OK: Self::Status;
    /// The status of a call that succeeded with warnings.
    const WARNING: Self::Status;
    /// The status of a refused or failed call.
    const ERROR: Self::Status;
    /// The status of a call that panicked.
    const FATAL: Self::Status;

    /// The states of the version's instance state machine.
    type State: Copy + PartialEq + Debug;
    /// After instantiation or reset.
    const INSTANTIATED: Self::State;
    /// Between entering and leaving initialisation mode.
    const INITIALIZATION_MODE: Self::State;
    /// Initialised, ready for a communication step.
    const STEPPING: Self::State;
    /// After terminate.
    const TERMINATED: Self::State;
    /// After a failure inside the model.
    const ERROR_STATE: Self::State;
    /// After a caught panic: only freeing the instance is allowed.
    const FATAL_STATE: Self::State;

    /// The exported functions, grouped by the states that admit them.
    type Func: Copy;
    /// True if the standard allows calling `func` in `state`.
    fn allowed(func: Self::Func, state: Self::State) -> bool;

    /// What an instance of this version holds besides the shared parts (the FMI 3.0 array
    /// table; nothing in FMI 2.0).
    type View;

    /// The environment's logger callback (`fmi2CallbackLogger`, `fmi3LogMessageCallback`).
    type Callback: Copy;
    /// Sends one message through `callback` (nothing if it is absent).
    ///
    /// # Safety
    /// `callback` and `environment` as the environment gave them at instantiation.
    unsafe fn send(
        callback: Self::Callback,
        environment: *mut c_void,
        instance_name: &CStr,
        status: Self::Status,
        category: &CStr,
        message: &str,
    );
}
