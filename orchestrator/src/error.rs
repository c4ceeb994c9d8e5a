//! The orchestrator's errors: the cases its commands report, each one line for the command
//! line, beside the engine's own.

use std::fmt::Display;

/// An error of a `boomsim` command.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The engine's error (a file, an FMU call, the system).
    #[error(transparent)]
    Cosim(#[from] cosim::error::Error),
    /// A DEM command's error (a parameter, the engine LIGGGHTS, its runs).
    #[error(transparent)]
    Dem(#[from] dem_excitation::error::Error),
    /// An option, a setting or an input's content the command refuses (the message names
    /// the option, file, line or parameter).
    #[error("{0}")]
    Input(String),
    /// A component's parameters its model library refuses.
    #[error("{component}: {message}")]
    Parameters {
        /// The component (`boom`, `pf`).
        component: String,
        /// What the model library says.
        message: String,
    },
    /// A model the physics cannot treat (no modes, no steady state, an unphysical
    /// structure, ...), as the model library says it.
    #[error("{0}")]
    Model(String),
    /// A check of the computed results that failed (a tail above its limit, runs on
    /// different grids, a replay that recorded nothing, ...).
    #[error("{0}")]
    Check(String),
    /// One run of several that failed.
    #[error("{run}: {message}")]
    Run {
        /// Which run (`box check, …`, `point 3`, …).
        run: String,
        /// Its error.
        message: String,
    },
    /// The worker threads could not be started.
    #[error("cannot start {jobs} threads: {reason}")]
    Threads {
        /// The threads asked for.
        jobs: usize,
        /// Why they could not start (rayon's message; in the text, not a source, so that
        /// [`Error::chain`] says it once).
        reason: String,
    },
    /// A figure, report or temporary file that could not be made.
    #[error("{0}")]
    Output(String),
    /// Ctrl-C could not be caught.
    #[error("cannot install the Ctrl-C handler: {0}")]
    CtrlC(ctrlc::Error),
    /// The command was interrupted before it wrote any result.
    #[error("interrupted: no results were written")]
    Interrupted,
}

/// Result with [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    /// A component's parameters refused by its model library.
    pub fn parameters(component: &str, message: impl Display) -> Self {
        Error::Parameters {
            component: component.to_string(),
            message: message.to_string(),
        }
    }

    /// The message with its causes after it, `outer: inner`, as the command line prints
    /// it.
    pub fn chain(&self) -> String {
        let mut text = self.to_string();
        let mut cause = std::error::Error::source(self);
        while let Some(c) = cause {
            text.push_str(&format!(": {c}"));
            cause = c.source();
        }
        text
    }

    /// The error of one run of several, named.
    pub fn run(run: impl Into<String>, message: impl Display) -> Self {
        Error::Run {
            run: run.into(),
            message: message.to_string(),
        }
    }
}

/// A pool of `jobs` worker threads, or the error that says why there is none.
pub fn thread_pool(jobs: usize) -> Result<rayon::ThreadPool> {
    rayon::ThreadPoolBuilder::new()
        .num_threads(jobs)
        .build()
        .map_err(|e| Error::Threads {
            jobs,
            reason: e.to_string(),
        })
}

/// A file error (the engine's, naming the file).
pub fn file_error(path: impl AsRef<std::path::Path>, message: impl Into<String>) -> Error {
    cosim::error::file_error(path, message).into()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_chain_says_each_cause_once() {
        let threads = Error::Threads {
            jobs: 3,
            reason: "no memory".into(),
        };
        assert_eq!(threads.chain(), "cannot start 3 threads: no memory");
        let engine: Error = cosim::error::Error::Interrupted.into();
        assert_eq!(engine.chain(), "interrupted: no results were written");
        assert_eq!(
            thread_pool(2).map(|p| p.current_num_threads()).ok(),
            Some(2)
        );
    }
}
