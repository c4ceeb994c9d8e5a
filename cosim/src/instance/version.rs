//! The calls the master makes on an FMU, whatever its FMI version: [`FmiImport`] (a loaded
//! library, which instantiates) and [`FmiInstance`] (one C instance). An implementation
//! (`fmi2`, `fmi3`) only translates each call to its version's C function and reports
//! what that returned; what a status means, the errors and the log are the version-neutral
//! instance's.

use super::log::LogBuffer;
use crate::error::Result;
use crate::values::Values;
use fmi_description::VarType;
use std::ffi::{c_char, c_void, CStr};

/// The status a C function returned (fmi2Status, fmi3Status: the same numbers from OK to
/// Fatal), with the function's name.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Status {
    /// The function called.
    pub call: &'static str,
    /// Its status.
    pub code: u32,
}

/// Why a call was not made (each its own error, never mistaken for a status the FMU
/// returned).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Refused {
    /// The FMU does not export the function (a configuration-mode one).
    NotExported(&'static str),
    /// The function is FMI 3.0's configuration mode and the FMU is FMI 2.0.
    NoConfigurationMode(&'static str),
    /// FMI 2.0 transfers one value per value reference: `call` of `nvr` value references
    /// with `count` values.
    Count {
        /// The function that would have been called (`fmi2` for a type it has none of).
        call: &'static str,
        /// Value references.
        nvr: usize,
        /// Values.
        count: usize,
    },
    /// FMI 2.0 has no values of the type.
    Type(VarType),
}

/// A call's status, or why it was not made.
pub(crate) type Outcome = std::result::Result<Status, Refused>;

/// How fmi2DoStep or fmi3DoStep ended.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Stepped {
    /// The function returned `status` (not its Discard).
    Returned {
        /// The status.
        status: Status,
        /// FMI 3.0's terminateSimulation.
        terminate: bool,
        /// FMI 3.0's earlyReturn.
        early_return: bool,
        /// FMI 3.0's lastSuccessfulTime, when finite.
        last_successful_time: Option<f64>,
    },
    /// fmi2Discard: fmi2GetBooleanStatus(fmi2Terminated) (None: not reported) and, when
    /// true, fmi2GetRealStatus(fmi2LastSuccessfulTime) when reported and finite.
    Discarded {
        /// Whether the FMU asks to terminate.
        terminated: Option<bool>,
        /// The last successful time.
        last_successful_time: Option<f64>,
    },
    /// fmi3Discard: the step was not computed (its out-arguments undefined).
    NotComputed,
}

/// A loaded FMU library of one FMI version (every required symbol resolved).
pub(crate) trait FmiImport: Send + Sync {
    /// A co-simulation instance named `name` with the instantiation token `token`, logging
    /// into `log` (which must outlive it): fmi2Instantiate, or fmi3InstantiateCoSimulation
    /// without event mode or early return. `Ok(Err(call))` when `call` returned NULL.
    fn instantiate(
        &self,
        name: &CStr,
        token: &CStr,
        log: &LogBuffer,
    ) -> Result<std::result::Result<Box<dyn FmiInstance>, &'static str>>;
}

/// One C instance of an FMU (freed when dropped), each call its version's C function.
pub(crate) trait FmiInstance: Send {
    /// The names of the version's statuses, by number.
    fn status_names(&self) -> &'static [&'static str];
    /// fmi2SetupExperiment (no tolerance); None in FMI 3.0, which takes the experiment at
    /// [`FmiInstance::enter_initialization_mode`].
    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Option<Status>;
    /// fmi3EnterConfigurationMode.
    fn enter_configuration_mode(&mut self) -> Outcome;
    /// fmi3ExitConfigurationMode.
    fn exit_configuration_mode(&mut self) -> Outcome;
    /// fmi2EnterInitializationMode, or fmi3EnterInitializationMode with the experiment's
    /// start and stop time (no tolerance).
    fn enter_initialization_mode(&mut self, start: f64, stop: Option<f64>) -> Status;
    /// fmi2ExitInitializationMode, fmi3ExitInitializationMode.
    fn exit_initialization_mode(&mut self) -> Status;
    /// One communication step from `t` by `h`.
    fn do_step(&mut self, t: f64, h: f64) -> Stepped;
    /// fmi2Terminate, fmi3Terminate.
    fn terminate(&mut self) -> Status;
    /// fmi2Reset, fmi3Reset.
    fn reset(&mut self) -> Status;
    /// Float64 values of `vr` into `values` (fmi2GetReal, fmi3GetFloat64).
    fn get_float64(&mut self, vr: &[u32], values: &mut [f64]) -> Outcome;
    /// Sets Float64 values (fmi2SetReal, fmi3SetFloat64).
    fn set_float64(&mut self, vr: &[u32], values: &[f64]) -> Outcome;
    /// The values of `vr` into `out`, of its type and length, in one call.
    fn get(&mut self, vr: &[u32], out: &mut Values) -> Outcome;
    /// Sets `values` on `vr` in one call; a String's values are `strings`.
    fn set(&mut self, vr: &[u32], values: &Values, strings: &[std::ffi::CString]) -> Outcome;
    /// Saves the FMU state into `state`.
    fn get_state(&mut self, state: &mut *mut c_void) -> Status;
    /// Restores the FMU state `state`.
    ///
    /// # Safety
    /// `state` came from this instance's [`FmiInstance::get_state`] and was not freed.
    unsafe fn set_state(&mut self, state: *mut c_void) -> Status;
    /// Frees the FMU state `state` (set to NULL).
    ///
    /// # Safety
    /// As [`FmiInstance::set_state`].
    unsafe fn free_state(&mut self, state: &mut *mut c_void) -> Status;
}

/// The Rust strings of C strings an FMU returned (NULL as empty).
pub(crate) fn strings(p: &[*const c_char]) -> Vec<String> {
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

/// Loads the library at `$lib` as a `$binding` and checks that it resolved every function
/// of the first list, and of the second (the FMU state's) when `$state` is true; the error
/// lists the missing ones, in list order.
macro_rules! load_checked {
    ($binding:ty, $lib:expr, [$($f:ident),* $(,)?], [$($g:ident),* $(,)?], $state:expr) => {{
        // SAFETY: loading a shared library runs its initialisers; an FMU is trusted code.
        match unsafe { <$binding>::new($lib) } {
            Err(e) => Err(format!("cannot load: {e}")),
            Ok(b) => {
                let mut missing: Vec<&'static str> = Vec::new();
                $(if b.$f.is_err() {
                    missing.push(stringify!($f));
                })*
                if $state {
                    $(if b.$g.is_err() {
                        missing.push(stringify!($g));
                    })*
                }
                if missing.is_empty() {
                    Ok(b)
                } else {
                    Err(format!("missing required symbol(s): {}", missing.join(", ")))
                }
            }
        }
    }};
}
pub(crate) use load_checked;

/// The [`Status`] of the C function `$f` of `$self.binding`, called on `$self.component`
/// and the further arguments: an unsafe call, made in the caller's unsafe block.
macro_rules! c_call {
    ($self:ident.$f:ident($($arg:expr),* $(,)?)) => {{
        // fmi2Status is a C enum: u32 where the host's C compiler makes it unsigned, i32
        // on Windows; the statuses are compared as u32 either way
        #[allow(clippy::unnecessary_cast)]
        let code = $self.binding.$f($self.component $(, $arg)*) as u32;
        $crate::instance::version::Status {
            call: stringify!($f),
            code,
        }
    }};
}
pub(crate) use c_call;
