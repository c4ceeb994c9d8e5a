//! Stopping a run from outside (a Ctrl-C handler): a flag that long computations check
//! between their units of work, so that they end with an error and write no results.

use crate::error::{Error, Result};
use std::sync::atomic::{AtomicBool, Ordering};

/// Set (e.g. by a Ctrl-C handler) to stop running work at its next check.
pub static INTERRUPTED: AtomicBool = AtomicBool::new(false);

/// True once [`interrupt`] was called.
pub fn interrupted() -> bool {
    INTERRUPTED.load(Ordering::Relaxed)
}

/// Asks running work to stop (what a Ctrl-C handler calls).
pub fn interrupt() {
    INTERRUPTED.store(true, Ordering::Relaxed);
}

/// An error if the work was interrupted.
pub fn check() -> Result<()> {
    if interrupted() {
        Err(Error::Interrupted)
    } else {
        Ok(())
    }
}
