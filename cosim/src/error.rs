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
        /// The fmi2 function.
        call: &'static str,
        /// Status name.
        status: &'static str,
        /// Simulation time of the call.
        time: f64,
        /// The FMU's last error messages, formatted as ": msg | msg".
        log: String,
    },
    /// A problem with the system or the command (unknown component, bad connection, ...).
    #[error("{0}")]
    System(String),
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
