//! What boomsim does on a terminal: progress bars on stderr (only when it is a terminal)
//! and Ctrl-C turned into a clean stop.

use crate::error::{Error, Result};
use std::io::IsTerminal;
use std::time::{Duration, Instant};

/// Ctrl-C sets cosim's interrupt flag (runs stop cleanly and write nothing) instead of
/// killing boomsim.
pub fn catch_ctrl_c() -> Result<()> {
    ctrlc::set_handler(cosim::interrupt::interrupt).map_err(Error::CtrlC)
}

/// A progress bar with `template` on stderr, only on a terminal.
pub fn progress_bar(template: &str) -> Option<indicatif::ProgressBar> {
    std::io::stderr().is_terminal().then(|| {
        let b = indicatif::ProgressBar::new(0);
        b.set_style(
            indicatif::ProgressStyle::with_template(template)
                .expect("valid template")
                .progress_chars("=> "),
        );
        b
    })
}

/// A progress bar of communication steps for runs over a second, only on a terminal.
pub struct StepProgress {
    started: Instant,
    bar: Option<indicatif::ProgressBar>,
    enabled: bool,
}

impl Default for StepProgress {
    fn default() -> StepProgress {
        StepProgress {
            started: Instant::now(),
            bar: None,
            enabled: std::io::stderr().is_terminal(),
        }
    }
}

impl StepProgress {
    /// Step `k` of `n` is done.
    pub fn update(&mut self, k: usize, n: usize) {
        if !self.enabled {
            return;
        }
        if self.bar.is_none() && self.started.elapsed() > Duration::from_secs(1) {
            let bar = progress_bar("{elapsed_precise} [{bar:40}] {pos}/{len} steps, eta {eta}");
            if let Some(b) = &bar {
                b.set_length(n as u64);
            }
            self.bar = bar;
        }
        if let Some(b) = &self.bar {
            b.set_position(k as u64);
        }
    }

    /// Clears the bar.
    pub fn finish(&self) {
        if let Some(b) = &self.bar {
            b.finish_and_clear();
        }
    }
}
