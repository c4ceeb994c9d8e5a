//! The DEM commands' errors: each one line for the command line, naming the parameter, the
//! engine's trouble or the deck it is about, beside the co-simulation engine's file errors.

use std::path::PathBuf;

/// An error of a DEM command.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The co-simulation engine's error (a file that cannot be read or written).
    #[error(transparent)]
    Cosim(#[from] cosim::error::Error),
    /// An option, a parameter or a materials file the command refuses (the message names
    /// it and the rule it breaks).
    #[error("{0}")]
    Input(String),
    /// LIGGGHTS (or `mpirun` for several processes) not found or not started.
    #[error("{0}")]
    EngineMissing(String),
    /// LIGGGHTS stopped with an error, exited with a failure or reported a time step it
    /// should not run (the message names the deck).
    #[error("{0}")]
    EngineFailed(String),
    /// Ctrl-C stopped the engine, or came before it started.
    #[error(
        "interrupted (Ctrl-C){} (deck: {})",
        if *.started { "" } else { " before the run started" },
        .deck.display()
    )]
    Interrupted {
        /// The run's deck.
        deck: PathBuf,
        /// Whether the engine had started.
        started: bool,
    },
    /// What the runs produced cannot serve (particles lost, an empty cone, runs without
    /// spread or too short to identify a process).
    #[error("{0}")]
    Results(String),
    /// A run that failed, its message naming the `.failed` folder it was moved to.
    #[error("{0}")]
    Failed(String),
    /// The worker threads could not be started.
    #[error("cannot start {jobs} threads: {reason}")]
    Threads {
        /// The threads asked for.
        jobs: usize,
        /// Why they could not start.
        reason: String,
    },
    /// A slump calibration that did not reach its target within the tolerance.
    #[error(
        "the calibration did not reach {target_mm} mm within {} % in {iterations} iterations: see {}/table7.md",
        100.0 * .tolerance,
        .out.display()
    )]
    NotCalibrated {
        /// The target slump (mm).
        target_mm: f64,
        /// The relative tolerance.
        tolerance: f64,
        /// The iterations made.
        iterations: usize,
        /// The results directory.
        out: PathBuf,
    },
}

/// Result with [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

/// A file error (the co-simulation engine's, naming the file).
pub fn file_error(path: impl AsRef<std::path::Path>, message: impl Into<String>) -> Error {
    cosim::error::file_error(path, message).into()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_composed_messages_read_as_one_line() {
        let deck = PathBuf::from("runs/r1.partial/deck.in");
        let before = Error::Interrupted {
            deck: deck.clone(),
            started: false,
        };
        assert_eq!(
            before.to_string(),
            "interrupted (Ctrl-C) before the run started (deck: runs/r1.partial/deck.in)"
        );
        let during = Error::Interrupted {
            deck,
            started: true,
        };
        assert_eq!(
            during.to_string(),
            "interrupted (Ctrl-C) (deck: runs/r1.partial/deck.in)"
        );
        let calibration = Error::NotCalibrated {
            target_mm: 120.0,
            tolerance: 0.05,
            iterations: 8,
            out: PathBuf::from("slump"),
        };
        assert_eq!(
            calibration.to_string(),
            "the calibration did not reach 120 mm within 5 % in 8 iterations: see slump/table7.md"
        );
        let threads = Error::Threads {
            jobs: 3,
            reason: "no".into(),
        };
        assert_eq!(threads.to_string(), "cannot start 3 threads: no");
    }
}
