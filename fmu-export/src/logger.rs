//! Logging through the environment's callback (FMI 2.0's `fmi2CallbackLogger`, printf-like
//! with the instance name, or FMI 3.0's `fmi3LogMessageCallback`, a finished string; the
//! version's [`Version::send`] makes the call): which messages go out, and in which
//! category.

use crate::version::Version;
use std::ffi::{c_void, CString};

/// Log categories declared in every model description of the project.
pub const CATEGORY_ERROR: &str = "logStatusError";
/// Warnings.
pub const CATEGORY_WARNING: &str = "logStatusWarning";
/// Every call (only with debug logging on).
pub const CATEGORY_CALLS: &str = "logCalls";

/// Severity of a message.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Level {
    /// Trace of a call (category logCalls, only with debug logging on).
    Call,
    /// Warning.
    Warning,
    /// Error: the call returns the version's Error status.
    Error,
    /// Fatal: the call returns the version's Fatal status.
    Fatal,
}

/// The environment's logger and what it asked to see.
///
/// Errors and warnings are reported unless switched off (the environment needs them to say
/// why a call failed; in FMI 2.0 always, in FMI 3.0 unless the instance was created with
/// `loggingOn = false` or fmi3SetDebugLogging switched them off, since 3.0 then forbids the
/// callback); call traces only when debug logging is on for `logCalls` (or for all
/// categories).
pub struct Logger<V: Version> {
    callback: V::Callback,
    environment: *mut c_void,
    instance_name: CString,
    /// Without it no callback at all (FMI 3.0's loggingOn).
    enabled: bool,
    errors: bool,
    warnings: bool,
    debug_calls: bool,
}

// SAFETY: the environment pointer is only handed back to the environment's own logger,
// which the FMI standard requires to be callable from the thread that calls the FMU.
unsafe impl<V: Version> Send for Logger<V> {}

impl<V: Version> Logger<V> {
    /// An instance's logger; `callback` may be absent (messages are then dropped).
    /// `enabled` false sends nothing at all; otherwise errors and warnings go out, and call
    /// traces if `traces` is set. FMI 2.0 creates it enabled, tracing calls with
    /// `loggingOn`; FMI 3.0 enabled with `loggingOn`, without traces until
    /// fmi3SetDebugLogging asks for them (a trace of every call is for debugging, and would
    /// cost every call its formatting).
    pub fn new(
        callback: V::Callback,
        environment: *mut c_void,
        instance_name: &str,
        enabled: bool,
        traces: bool,
    ) -> Logger<V> {
        Logger {
            callback,
            environment,
            instance_name: to_cstring(instance_name),
            enabled,
            errors: true,
            warnings: true,
            debug_calls: traces,
        }
    }

    /// Switches every named category (fmi3SetDebugLogging). No categories: `on` switches
    /// logging as a whole (off: no callback at all; on: every category). With categories,
    /// each named one is switched (`logStatusError`, `logStatusWarning`, `logCalls`;
    /// `logAll` all three), and any switched on turns logging on; unknown categories are an
    /// error naming them.
    pub fn switch_categories(&mut self, on: bool, categories: &[String]) -> Result<(), String> {
        self.switch_call_traces(on, categories)?;
        let named = |c: &str| categories.iter().any(|x| x == c || x == "logAll");
        if categories.is_empty() {
            (self.enabled, self.errors, self.warnings) = (on, on, on);
        } else {
            if named(CATEGORY_ERROR) {
                self.errors = on;
            }
            if named(CATEGORY_WARNING) {
                self.warnings = on;
            }
            self.enabled |= on;
        }
        Ok(())
    }

    /// Switches call tracing only (fmi2SetDebugLogging): on for an empty category list,
    /// `logCalls` or `logAll`; unknown categories are an error naming them.
    pub fn switch_call_traces(&mut self, on: bool, categories: &[String]) -> Result<(), String> {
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
        self.enabled && self.debug_calls
    }

    /// Sends one message, if its level is switched on, in its category.
    pub fn log(&self, level: Level, message: &str) {
        if !self.enabled {
            return;
        }
        let (status, category) = match level {
            Level::Call if !self.debug_calls => return,
            Level::Warning if !self.warnings => return,
            Level::Error | Level::Fatal if !self.errors => return,
            Level::Call => (V::OK, CATEGORY_CALLS),
            Level::Warning => (V::WARNING, CATEGORY_WARNING),
            Level::Error => (V::ERROR, CATEGORY_ERROR),
            Level::Fatal => (V::FATAL, CATEGORY_ERROR),
        };
        let category = to_cstring(category);
        // SAFETY: the callback and environment were given at instantiation for this use.
        unsafe {
            V::send(
                self.callback,
                self.environment,
                &self.instance_name,
                status,
                &category,
                message,
            )
        }
    }
}

/// A C string from text, with any interior NUL replaced so nothing is lost silently.
pub fn to_cstring(s: &str) -> CString {
    CString::new(s.replace('\0', "\\0")).expect("NULs were replaced")
}
