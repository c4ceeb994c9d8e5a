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
    Pipe(PipeCommand),
}

/// `dem pipe`'s arguments with the truck they are for.
#[derive(clap::Args)]
pub struct PipeCommand {
    /// The DEM run.
    #[command(flatten)]
    pub args: PipeArgs,
    /// A boom file (docs/boom-file.md): the force table scaled to its sections' pipe
    /// lengths, the bend forces to its working pose (instead of --pose).
    #[arg(long)]
    pub boom: Option<std::path::PathBuf>,
}

impl PipeCommand {
    /// The DEM arguments with the boom file's pose and section lengths, if one is given.
    pub fn resolved(mut self) -> Result<PipeArgs> {
        let Some(file) = &self.boom else {
            return Ok(self.args);
        };
        if !self.args.pose.is_empty() {
            return Err(crate::error::Error::Input(format!(
                "--pose and --boom {}: give one (the boom file has its working pose)",
                file.display()
            )));
        }
        let boom = crate::boom_file::BoomFile::load(file)?;
        let value = |values: &[(String, f64)], name: &str| {
            values.iter().find(|(n, _)| n == name).map(|(_, x)| *x)
        };
        let n = boom.sections.len();
        let lengths: Option<Vec<f64>> = (2..=n + 1)
            .map(|j| value(boom.pipeline_values(), &format!("l[{j}]")))
            .collect();
        let pose: Option<Vec<f64>> = (1..=n + 1)
            .map(|j| value(boom.boom_values(), &format!("pose[{j}]")))
            .collect();
        let (Some(lengths), Some(pose)) = (lengths, pose) else {
            return Err(crate::error::file_error(
                file,
                "the boom file gives no pose or section length of some section",
            ));
        };
        self.args.pose = pose;
        self.args.section_lengths = Some(lengths);
        Ok(self.args)
    }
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
        DemCommand::Pipe(pipe) => {
            let args = pipe.resolved()?;
            let outcome = command::pipe(&args, &progress);
            finish();
            println!("{}", outcome?.summary);
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use clap::Parser;

    /// `dem pipe`'s options alone.
    #[derive(Parser)]
    struct Pipe {
        #[command(flatten)]
        command: super::PipeCommand,
    }

    const FIVE: &str = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../booms/illustrative-5-section-42m.toml"
    );

    #[test]
    fn a_boom_file_gives_its_pose_and_section_lengths_for_any_count() {
        let parsed = Pipe::try_parse_from(["pipe", "--out", "o", "--boom", FIVE]).unwrap();
        let args = parsed.command.resolved().unwrap();
        let boom = crate::boom_file::BoomFile::load(std::path::Path::new(FIVE)).unwrap();
        let lengths: Vec<f64> = boom.sections.iter().map(|s| s.length).collect();
        assert_eq!(args.section_lengths, Some(lengths));
        assert_eq!(args.pose.len(), 6, "the turret's joint and five sections'");
        assert_eq!(&args.pose[1..], [50.0, -30.0, -30.0, -10.0, -35.0]);
        let both = Pipe::try_parse_from(["pipe", "--out", "o", "--boom", FIVE, "--pose", "0,1"]);
        let e = both.unwrap().command.resolved().err().unwrap().to_string();
        assert!(e.contains("--pose and --boom"), "{e}");
    }
}
