//! The engine's errors: each names the file, component, variable or call it is about.

/// An error of the co-simulation engine (one line, suitable for the command line).
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A problem with a file (missing, not a zip, malformed XML, ...).
    #[error("{path}: {message}")]
    File {
        /// The file.
        path: String,
        /// What is wrong.
        message: String,
    },
    /// An FMU call returned an error status.
    #[error("{component}: {call} returned {status} at t = {time} s{log}")]
    Fmu {
        /// Instance name.
        component: String,
        /// The fmi2 or fmi3 function.
        call: &'static str,
        /// Status name.
        status: &'static str,
        /// Simulation time of the call.
        time: f64,
        /// The FMU's last error messages, formatted as ": msg | msg".
        log: String,
    },
    /// A communication step the fixed-step master cannot use (discarded without a request
    /// to terminate, or returned early).
    #[error("{component}: {message}")]
    Step {
        /// Instance name.
        component: String,
        /// What happened, the FMU's last error messages included.
        message: String,
    },
    /// What the FMU or its FMI version does not offer (a function, a type, a mode, a second
    /// instance, its state).
    #[error("{component}: {message}")]
    Unsupported {
        /// Instance name, or the FMU's file.
        component: String,
        /// What is missing.
        message: String,
    },
    /// A component asked to terminate before the end of a run that needs all of it.
    #[error("{component} asked to terminate at t = {time} s: {what} needs the whole run")]
    Terminated {
        /// Instance name.
        component: String,
        /// When it asked.
        time: f64,
        /// What needed the whole run.
        what: String,
    },
    /// A variable the FMU does not have.
    #[error("{fmu}: no variable named {variable:?}")]
    NoVariable {
        /// The FMU's file.
        fmu: String,
        /// The name asked for.
        variable: String,
    },
    /// A component the system does not have.
    #[error("the system has no component {0:?}")]
    NoComponent(String),
    /// A variable, array element or recorded output addressed in a way its component or
    /// the recording does not allow.
    #[error("{0}")]
    Variable(String),
    /// A setting that cannot be used: of the command (`--param`, `--param-set`,
    /// `--output`, `--step`, `--stop-time`), of a parameter set, or a value set between
    /// steps (its component, variable or value text).
    #[error("{0}")]
    Setting(String),
    /// A connection of the system that cannot be made.
    #[error("{0}")]
    Connection(String),
    /// An algebraic loop of the initialisation that did not settle.
    #[error("initialisation: an algebraic loop did not settle in {passes} passes (still changing: {still})")]
    NotSettled {
        /// The passes made.
        passes: usize,
        /// The inputs still changing, comma-separated.
        still: String,
    },
    /// Recorded inputs of a replay that do not fit its component.
    #[error("{0}")]
    Replay(String),
    /// The run was interrupted before its results were written.
    #[error("interrupted: no results were written")]
    Interrupted,
    /// An argument a call cannot take (a text with NUL, a state of another instance).
    #[error("{0}")]
    InvalidArgument(String),
    /// An FMU asked of the cache that it did not load (its file).
    #[error("{0}: FMU was not loaded")]
    NotLoaded(String),
}

/// Result with [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

/// A file error.
pub fn file_error(path: impl AsRef<std::path::Path>, message: impl Into<String>) -> Error {
    Error::File {
        path: path.as_ref().display().to_string(),
        message: message.into(),
    }
}
