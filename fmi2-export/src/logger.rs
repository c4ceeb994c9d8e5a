//! Logging through the environment's `fmi2CallbackLogger`.

use fmi_sys::fmi2 as ffi;
use std::ffi::CString;

/// Log categories declared in every model description of the project.
pub const CATEGORY_ERROR: &str = "logStatusError";
/// Warnings.
pub const CATEGORY_WARNING: &str = "logStatusWarning";
/// Every fmi2 call (only with debug logging on).
pub const CATEGORY_CALLS: &str = "logCalls";

/// Severity of a message.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Level {
    /// Trace of a call (category logCalls, only with debug logging on).
    Call,
    /// Warning.
    Warning,
    /// Error: the call returns fmi2Error.
    Error,
    /// Fatal: the call returns fmi2Fatal.
    Fatal,
}

/// The environment's logger and what it asked to see.
///
/// Errors and warnings are always reported (the environment needs them to say why a call
/// failed); call traces only when debug logging is on for `logCalls` (or for all categories).
#[derive(Debug, Clone)]
pub struct Logger {
    callback: ffi::fmi2CallbackLogger,
    environment: ffi::fmi2ComponentEnvironment,
    instance_name: CString,
    debug_calls: bool,
}

// SAFETY: the environment pointer is only handed back to the environment's own logger,
// which the FMI standard requires to be callable from the thread that calls the FMU.
unsafe impl Send for Logger {}

impl Logger {
    /// A logger for an instance; `callback` may be absent (messages are then dropped).
    pub fn new(
        callback: ffi::fmi2CallbackLogger,
        environment: ffi::fmi2ComponentEnvironment,
        instance_name: &str,
        debug: bool,
    ) -> Logger {
        Logger {
            callback,
            environment,
            instance_name: to_cstring(instance_name),
            debug_calls: debug,
        }
    }

    /// Switches call tracing (fmi2SetDebugLogging): on for an empty category list, `logCalls`
    /// or `logAll`; unknown categories are an error naming them.
    pub fn set_debug(&mut self, on: bool, categories: &[String]) -> Result<(), String> {
        let known = [CATEGORY_ERROR, CATEGORY_WARNING, CATEGORY_CALLS, "logAll"];
        if let Some(bad) = categories.iter().find(|c| !known.contains(&c.as_str())) {
            return Err(format!(
                "unknown log category {bad:?} (known: {})",
                known.join(", ")
            ));
        }
        let traces = categories.is_empty()
            || categories
                .iter()
                .any(|c| c == CATEGORY_CALLS || c == "logAll");
        if traces {
            self.debug_calls = on;
        }
        Ok(())
    }

    /// True if call traces are wanted (callers can skip formatting otherwise).
    pub fn traces_calls(&self) -> bool {
        self.debug_calls
    }

    /// Sends one message. `%` is escaped, since the environment's logger is printf-like.
    pub fn log(&self, level: Level, message: &str) {
        let (status, category) = match level {
            Level::Call if !self.debug_calls => return,
            Level::Call => (ffi::fmi2Status_fmi2OK, CATEGORY_CALLS),
            Level::Warning => (ffi::fmi2Status_fmi2Warning, CATEGORY_WARNING),
            Level::Error => (ffi::fmi2Status_fmi2Error, CATEGORY_ERROR),
            Level::Fatal => (ffi::fmi2Status_fmi2Fatal, CATEGORY_ERROR),
        };
        let Some(callback) = self.callback else {
            return;
        };
        let category = to_cstring(category);
        let message = to_cstring(&message.replace('%', "%%"));
        // SAFETY: all strings are NUL-terminated and outlive the call; the callback was
        // given to fmi2Instantiate for exactly this use.
        unsafe {
            callback(
                self.environment,
                self.instance_name.as_ptr(),
                status,
                category.as_ptr(),
                message.as_ptr(),
            );
        }
    }
}

/// A C string from text, with any interior NUL replaced so nothing is lost silently.
pub fn to_cstring(s: &str) -> CString {
    CString::new(s.replace('\0', "\\0")).expect("NULs were replaced")
}
