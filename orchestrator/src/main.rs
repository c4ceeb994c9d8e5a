//! `boomsim`: the command line. Every failure prints one line `boomsim: <cause>` on stderr
//! and exits with status 1; success exits with 0.

use anyhow::{bail, Context, Result};
use clap::{Parser, Subcommand, ValueEnum};
use orchestrator::archive::entry_text;
use orchestrator::dem;
use orchestrator::fmu::Fmu;
use orchestrator::master::{self, Algorithm, CsvRecorder, RunOptions, Simulation};
use orchestrator::model_description::ModelDescription;
use orchestrator::report::StudyConfig;
use orchestrator::study_cmd;
use orchestrator::system::{open_system, overrides as system_overrides};
use std::io::IsTerminal;
use std::path::PathBuf;
use std::time::{Duration, Instant};

#[derive(Parser)]
#[command(
    name = "boomsim",
    version,
    about = "FMI 2.0 co-simulation of concrete pump booms with guaranteed swing bounds"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Clone, Copy, ValueEnum)]
enum AlgorithmArg {
    /// All components step from the values exchanged at the same point.
    Jacobi,
    /// Components step in the order of the connection graph.
    GaussSeidel,
}

#[derive(Subcommand)]
enum Command {
    /// Run a system (.ssp, .ssd beside its FMUs, or a single .fmu) and write a CSV.
    Run {
        /// The system.
        system: PathBuf,
        /// Stop time (s); default: the DefaultExperiment.
        #[arg(long, allow_negative_numbers = true)]
        stop_time: Option<f64>,
        /// Start time (s); default: the DefaultExperiment or 0.
        #[arg(long, allow_negative_numbers = true)]
        start_time: Option<f64>,
        /// Communication step (s); default: the SSD's OSP base step or a single FMU's stepSize.
        #[arg(long, allow_negative_numbers = true)]
        step: Option<f64>,
        /// Master algorithm.
        #[arg(long, value_enum, default_value = "jacobi")]
        algorithm: AlgorithmArg,
        /// Parameter setting component.variable=value (repeatable; wins over --param-set).
        #[arg(long = "param")]
        params: Vec<String>,
        /// A parameter set: the name of one the system ships (e.g. paper-literal) or a .ssv
        /// file with component.variable names (repeatable, applied in order).
        #[arg(long = "param-set")]
        param_sets: Vec<String>,
        /// Comma-separated component.variable list to record (default: every output).
        #[arg(long, value_delimiter = ',')]
        output: Vec<String>,
        /// Result CSV (written atomically).
        #[arg(long)]
        out: PathBuf,
    },
    /// The bounds study: bounds run, Monte Carlo, checks, Table 8, figures, report.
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
        command: DemCommand,
    },
    /// The steady pumping bound over the working range (a vibration reach diagram), a
    /// steady-state sweep or parameter box; sharded by index (`--shard`, Slurm arrays,
    /// Kubernetes indexed jobs) and merged with `envelope merge`.
    Envelope(orchestrator::envelope::EnvelopeArgs),
    /// The nonlinear reference chain (large rotations, gravity, preloaded springs, forces
    /// turning with the sections) and its linearisation, driven by a force table.
    Nonlinear(orchestrator::nonlinear_cmd::NonlinearArgs),
    /// Show an FMU's variables, causality, units and capabilities.
    Info {
        /// The FMU.
        fmu: PathBuf,
    },
    /// Structural checks of an FMU; one line per problem, non-zero exit if any.
    Check {
        /// The FMU.
        fmu: PathBuf,
    },
}

#[derive(Subcommand)]
enum DemCommand {
    /// Virtual slump test (Abrams cone) over several seeds; --calibrate adjusts kappa to
    /// the target slump and writes a Table 7.
    Slump(dem::command::SlumpArgs),
    /// Concrete pumped through a Z-bend pipe: bend force histories over several seeds, the
    /// PipelineForce force table and the identified interval process.
    Pipe(dem::command::PipeArgs),
}

/// A progress bar on stderr for runs over a second, only on a terminal.
struct Progress {
    started: Instant,
    bar: Option<indicatif::ProgressBar>,
    enabled: bool,
}

impl Progress {
    fn new() -> Progress {
        Progress {
            started: Instant::now(),
            bar: None,
            enabled: std::io::stderr().is_terminal(),
        }
    }

    fn update(&mut self, k: usize, n: usize) {
        if !self.enabled {
            return;
        }
        if self.bar.is_none() && self.started.elapsed() > Duration::from_secs(1) {
            let bar = indicatif::ProgressBar::new(n as u64);
            bar.set_style(
                indicatif::ProgressStyle::with_template(
                    "{elapsed_precise} [{bar:40}] {pos}/{len} steps, eta {eta}",
                )
                .expect("valid template")
                .progress_chars("=> "),
            );
            self.bar = Some(bar);
        }
        if let Some(b) = &self.bar {
            b.set_position(k as u64);
        }
    }

    fn finish(&self) {
        if let Some(b) = &self.bar {
            b.finish_and_clear();
        }
    }
}

#[allow(clippy::too_many_arguments)]
fn run(
    system: PathBuf,
    stop_time: Option<f64>,
    start_time: Option<f64>,
    step: Option<f64>,
    algorithm: AlgorithmArg,
    params: Vec<String>,
    param_sets: Vec<String>,
    output: Vec<String>,
    out: PathBuf,
) -> Result<()> {
    let opened = open_system(&system)?;
    let spec = &opened.spec;
    let overrides = system_overrides(&opened, &param_sets, &params)?;
    let mut cache = master::FmuCache::default();
    let mut sim = Simulation::new(spec, &mut cache, &overrides)?;
    let Some(step) = step.or(spec.step) else {
        bail!("--step is required: the system defines no communication step");
    };
    let start = start_time.or(spec.start_time).unwrap_or(0.0);
    let Some(stop) = stop_time.or(spec.stop_time) else {
        bail!("--stop-time is required: the system defines no stop time");
    };
    master::check_times(start, stop, step)?;
    let probes = if output.is_empty() {
        sim.all_outputs()
    } else {
        sim.probes(&output)?
    };
    let opts = RunOptions {
        start,
        stop,
        step,
        algorithm: match algorithm {
            AlgorithmArg::Jacobi => Algorithm::Jacobi,
            AlgorithmArg::GaussSeidel => Algorithm::GaussSeidel,
        },
    };
    let mut csv = CsvRecorder::create(&sim, &probes, &out)?;
    let mut progress = Progress::new();
    let result = master::run(
        &mut sim,
        &opts,
        |t, sim| csv.record(t, sim),
        |k, n| progress.update(k, n),
    );
    progress.finish();
    for w in sim.warnings() {
        eprintln!("boomsim: warning: {w}");
    }
    if let Some(end) = result? {
        eprintln!("boomsim: note: {}", end.note());
    }
    csv.finish()?;
    Ok(())
}

/// Ctrl-C sets the study's interrupt flag (runs stop cleanly) instead of killing boomsim.
fn catch_ctrl_c() -> Result<()> {
    ctrlc::set_handler(|| {
        orchestrator::study::INTERRUPTED.store(true, std::sync::atomic::Ordering::Relaxed)
    })
    .context("cannot install the Ctrl-C handler")
}

/// A progress bar with `template` on stderr, only on a terminal.
fn progress_bar(template: &str) -> Option<indicatif::ProgressBar> {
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

fn study(cli: StudyConfig, config: Option<PathBuf>, force: bool, out: PathBuf) -> Result<()> {
    let cfg = match &config {
        Some(p) => cli.over(StudyConfig::load(p)?),
        None => cli,
    };
    catch_ctrl_c()?;
    let command = std::env::args().collect::<Vec<_>>().join(" ");
    let bar = progress_bar("{elapsed_precise} [{bar:40}] {pos}/{len} samples, eta {eta}");
    let outcome = study_cmd::execute(cfg, &out, force, &command, |k, n| {
        if let Some(b) = &bar {
            b.set_length(n as u64);
            b.set_position(k as u64);
        }
    });
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    let outcome = outcome?;
    println!("{}\n{}", outcome.checks, outcome.summary);
    if !outcome.passed {
        bail!(
            "study check failed ({}): see {}/report.md",
            outcome.failed,
            out.display()
        );
    }
    Ok(())
}

/// Runs `boomsim envelope` (Ctrl-C stops between points and writes nothing).
fn envelope(args: orchestrator::envelope::EnvelopeArgs) -> Result<()> {
    catch_ctrl_c()?;
    let outcome = orchestrator::envelope::execute(&args)?;
    println!("{}", outcome.summary);
    Ok(())
}

/// Runs a `dem` command with a progress bar (steps of the engine runs, from the thermo
/// output); Ctrl-C stops the engine and marks its run folder failed.
fn dem_command(command: DemCommand) -> Result<()> {
    catch_ctrl_c()?;
    let bar = progress_bar("{elapsed_precise} [{bar:30}] {pos}/{len} steps, eta {eta} {msg}");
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
            let outcome = dem::command::slump(&args, &progress);
            finish();
            let outcome = outcome?;
            println!("{}", outcome.summary);
            if !outcome.reached {
                bail!(
                    "the calibration did not reach {} mm within {} % in {} iterations: see {}/table7.md",
                    args.target_mm,
                    100.0 * args.tolerance,
                    args.max_iterations,
                    args.common.out.display()
                );
            }
        }
        DemCommand::Pipe(args) => {
            let outcome = dem::command::pipe(&args, &progress);
            finish();
            println!("{}", outcome?.summary);
        }
    }
    Ok(())
}

fn info(path: PathBuf) -> Result<()> {
    let fmu = Fmu::open(&path)?;
    let md = &fmu.md;
    println!("model:       {}", md.model_name);
    println!("description: {}", md.description);
    println!(
        "identifier:  {} (FMI 2.0 co-simulation)",
        md.model_identifier
    );
    println!("guid:        {}", md.guid);
    println!(
        "capabilities: canGetAndSetFMUstate={} canHandleVariableCommunicationStepSize={} canBeInstantiatedOnlyOncePerProcess={}",
        md.can_get_and_set_state, md.variable_step, md.only_once_per_process
    );
    let (s, e, h) = md.default_experiment;
    let show = |x: Option<f64>| x.map(|v| v.to_string()).unwrap_or_else(|| "-".into());
    println!(
        "default experiment: start {} stop {} step {}",
        show(s),
        show(e),
        show(h)
    );
    println!(
        "{:<28} {:>6} {:<11} {:<11} {:<8} {:<10} {:<12} description",
        "name", "vr", "causality", "variability", "type", "unit", "start"
    );
    for v in &md.variables {
        println!(
            "{:<28} {:>6} {:<11} {:<11} {:<8} {:<10} {:<12} {}",
            v.name,
            v.vr,
            v.causality,
            v.variability,
            v.var_type.name(),
            v.unit.as_deref().unwrap_or(""),
            v.start.as_deref().unwrap_or(""),
            v.description
        );
    }
    Ok(())
}

fn check(path: PathBuf) -> Result<()> {
    if !path.exists() {
        bail!("{}: no such file", path.display());
    }
    let text = entry_text(&path, "modelDescription.xml")?;
    let problems = ModelDescription::problems_in(&text);
    if !problems.is_empty() {
        for p in &problems {
            eprintln!("{}: {p}", path.display());
        }
        bail!("{}: {} problem(s)", path.display(), problems.len());
    }
    let fmu = Fmu::open(&path)?;
    drop(fmu.instantiate("check")?);
    println!(
        "{}: ok ({} variables)",
        path.display(),
        fmu.md.variables.len()
    );
    Ok(())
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
        Command::Run {
            system,
            stop_time,
            start_time,
            step,
            algorithm,
            params,
            param_sets,
            output,
            out,
        } => run(
            system, stop_time, start_time, step, algorithm, params, param_sets, output, out,
        ),
        Command::Study {
            case,
            config,
            force,
            out,
        } => study(case, config, force, out),
        Command::Dem { command } => dem_command(command),
        Command::Envelope(args) => envelope(args),
        Command::Nonlinear(args) => {
            orchestrator::nonlinear_cmd::execute(&args).map_err(anyhow::Error::from)
        }
        Command::Info { fmu } => info(fmu),
        Command::Check { fmu } => check(fmu),
    };
    if let Err(e) = result {
        eprintln!("boomsim: {e:#}");
        std::process::exit(1);
    }
}
