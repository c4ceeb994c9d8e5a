//! `boomsim`: the command line. Every failure prints one line `boomsim: <cause>` on stderr
//! and exits with status 1; success exits with 0. Each command's work is in its module.

use clap::{Parser, Subcommand};
use orchestrator::report::StudyConfig;
use std::path::PathBuf;

#[derive(Parser)]
#[command(
    name = "boomsim",
    version,
    about = "FMI 2.0 and 3.0 co-simulation of concrete pump booms with guaranteed swing bounds"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run a system (.ssp, .ssd beside its FMUs, or a single .fmu; FMI 2.0 and 3.0 FMUs)
    /// and write a CSV.
    Run(orchestrator::run_cmd::RunArgs),
    /// The bounds study of a boom-pumping system (its FMUs FMI 2.0 or 3.0): bounds run,
    /// Monte Carlo, checks, Table 8, figures, the report (report.md, report.html, with --pdf
    /// report.pdf).
    Study {
        /// What to run.
        #[command(flatten)]
        case: StudyConfig,
        /// A study.toml with the same keys (the command line wins).
        #[arg(long)]
        config: Option<PathBuf>,
        /// Replace DIR even if it is not a previous study.
        #[arg(long)]
        force: bool,
        /// Output directory (written atomically).
        #[arg(long)]
        out: PathBuf,
    },
    /// The DEM excitation with LIGGGHTS: virtual slump test and Z-bend pipe forces.
    Dem {
        #[command(subcommand)]
        command: orchestrator::dem_cmd::DemCommand,
    },
    /// The steady pumping bound over the working range (a vibration reach diagram), a
    /// steady-state sweep or parameter box; sharded by index (`--shard`, Slurm arrays,
    /// Kubernetes indexed jobs) and merged with `envelope merge`.
    Envelope(orchestrator::envelope::EnvelopeArgs),
    /// The nonlinear reference chain (large rotations, gravity, preloaded springs, forces
    /// turning with the sections) and its linearisation, driven by a force table.
    Nonlinear(orchestrator::nonlinear_cmd::NonlinearArgs),
    /// A results folder's report.html written again from its report.md and figures, and
    /// with --pdf its report.pdf (headless Chromium).
    Report(orchestrator::report_cmd::ReportArgs),
    /// A truck's FMUs and systems from its boom file (FMI 2.0 and 3.0, start values from the
    /// file): DIR/fmu/, DIR/fmu3/, DIR/systems/.
    Package(orchestrator::package_cmd::PackageArgs),
    /// Show an FMU's (FMI 2.0 or 3.0) variables, causality, units and capabilities.
    Info {
        /// The FMU (with --xml-tree also a modelDescription.xml).
        fmu: PathBuf,
        /// Print the model description's element tree as JSON instead (for scripts: the
        /// project's one reader of model descriptions parses it).
        #[arg(long)]
        xml_tree: bool,
    },
    /// Structural checks of an FMU (FMI 2.0 or 3.0); one line per problem, non-zero exit
    /// if any.
    Check {
        /// The FMU.
        fmu: PathBuf,
    },
}

/// A closed stdout (`boomsim info X | head -1`) ends boomsim quietly, as it ends `cat` or
/// `grep`: SIGPIPE gets its default action back (Rust ignores it, which turns a write to a
/// closed pipe into a panic of `println!`). Windows has no SIGPIPE: there the panic of a
/// failed print to stdout ends the process with status 0 and no message.
fn quiet_on_closed_stdout() {
    #[cfg(windows)]
    {
        let default = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if info
                .payload_as_str()
                .is_some_and(|m| m.starts_with("failed printing to stdout"))
            {
                std::process::exit(0);
            }
            default(info);
        }));
    }
    #[cfg(unix)]
    {
        extern "C" {
            fn signal(signum: std::ffi::c_int, handler: usize) -> usize;
        }
        const SIGPIPE: std::ffi::c_int = 13;
        const SIG_DFL: usize = 0;
        // SAFETY: restoring the default action of SIGPIPE before any thread is started.
        unsafe { signal(SIGPIPE, SIG_DFL) };
    }
}

fn main() {
    quiet_on_closed_stdout();
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Run(args) => orchestrator::run_cmd::run(args),
        Command::Study {
            case,
            config,
            force,
            out,
        } => orchestrator::study_cmd::from_command_line(case, config, force, out),
        Command::Dem { command } => orchestrator::dem_cmd::execute(command),
        Command::Envelope(args) => orchestrator::envelope::from_command_line(&args),
        Command::Nonlinear(args) => orchestrator::nonlinear_cmd::execute(&args),
        Command::Report(args) => orchestrator::report_cmd::from_command_line(&args),
        Command::Package(args) => orchestrator::package_cmd::from_command_line(&args),
        Command::Info {
            fmu,
            xml_tree: false,
        } => orchestrator::run_cmd::info(fmu),
        Command::Info {
            fmu,
            xml_tree: true,
        } => orchestrator::run_cmd::xml_tree(&fmu),
        Command::Check { fmu } => orchestrator::run_cmd::check(fmu),
    };
    let code = match result {
        Ok(()) => 0,
        Err(e) => {
            eprintln!("boomsim: {}", e.chain());
            1
        }
    };
    leave(code)
}

#[cfg(unix)]
extern "C" {
    fn _exit(status: std::ffi::c_int) -> !;
}

/// Ends the process with `code`, everything of this program done: every FMU instance freed
/// (fmi2FreeInstance, fmi3FreeInstance), every result file complete, stdout and stderr
/// flushed. On Unix without running the exit-time destructors of the FMU libraries still
/// loaded (`_exit`): that teardown is outside the FMI calling sequence, and pythonfmu3
/// 0.3.4's resets its interpreter state after its static destructor has freed it (a use
/// after free that valgrind shows), which aborts the process after a complete run.
fn leave(code: i32) -> ! {
    use std::io::Write;
    let _ = std::io::stdout().flush();
    let _ = std::io::stderr().flush();
    #[cfg(unix)]
    // SAFETY: nothing of this process is needed any more; _exit ends it at once.
    unsafe {
        _exit(code)
    }
    #[cfg(not(unix))]
    std::process::exit(code)
}
