//! `boomsim dem`: the commands of the `dem-excitation` crate on the command line, with a
//! progress bar (steps of the engine runs, from the thermo output); Ctrl-C stops the engine
//! and marks its run folder failed.

use crate::error::Result;
use dem_excitation::command::{self, PipeArgs, SlumpArgs};

/// The two DEM commands.
#[derive(clap::Subcommand)]
pub enum DemCommand {
    /// Virtual slump test (Abrams cone) over several seeds; --calibrate adjusts kappa to
    /// the target slump and writes a Table 7.
    Slump(SlumpArgs),
    /// Concrete pumped through a Z-bend pipe: bend force histories over several seeds, the
    /// PipelineForce force table and the identified interval process.
    Pipe(PipeArgs),
}

/// Runs a DEM command and prints its summary.
pub fn execute(command: DemCommand) -> Result<()> {
    crate::terminal::catch_ctrl_c()?;
    let bar = crate::terminal::progress_bar(
        "{elapsed_precise} [{bar:30}] {pos}/{len} steps, eta {eta} {msg}",
    );
    let progress = |label: &str, done: u64, total: u64| {
        if let Some(b) = &bar {
            b.set_message(label.to_string());
            b.set_length(total);
            b.set_position(done);
        }
    };
    let finish = || {
        if let Some(b) = &bar {
            b.finish_and_clear();
        }
    };
    match command {
        DemCommand::Slump(args) => {
            let outcome = command::slump(&args, &progress);
            finish();
            let outcome = outcome?;
            println!("{}", outcome.summary);
            if !outcome.reached {
                return Err(dem_excitation::error::Error::NotCalibrated {
                    target_mm: args.target_mm,
                    tolerance: args.tolerance,
                    iterations: args.max_iterations,
                    out: args.common.out.clone(),
                }
                .into());
            }
        }
        DemCommand::Pipe(args) => {
            let outcome = command::pipe(&args, &progress);
            finish();
            println!("{}", outcome?.summary);
        }
    }
    Ok(())
}
