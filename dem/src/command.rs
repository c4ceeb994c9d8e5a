//! The `boomsim dem slump` and `boomsim dem pipe` commands: arguments, the runs over
//! several seeds (in parallel), and the result files of the output directory.
//!
//! Layout of `--out DIR`: `DIR/runs/<run>/` one folder per engine run (complete, or
//! `<run>.failed/` with `FAILED.txt`), and the results written atomically into DIR:
//! slump: `table7.md`, `table7.csv`, `slump.toml` (with `--calibrate` also
//! `calibration.csv`, and `slump.toml` holds the calibrated κ); pipe: `force_table.csv`
//! (PipelineForce format, the DEM section's load fluctuation scaled to the boom sections),
//! `section_force.csv` (the DEM section against the physics plug inertia),
//! `bend_forces.csv` (the DEM bends), `balance.csv`, `process.toml`, `process.ssv`,
//! `pf_table.ssv`, `report.md`.

use super::engine::{Engine, Launch};
use super::error::{file_error, Error, Result};
use super::material::Concrete;
use super::mesh::ZBend;
use super::pipe::{self, PipeCase, PipeRun};
use super::slump::{self, SlumpCase, SlumpResult};
use cosim::output::write_atomically;
use rayon::prelude::*;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// Largest seed (LIGGGHTS gets the seed-th prime above 10000).
pub const MAX_SEED: u64 = 100_000;

/// The result files a command writes into `--out`; a new run removes them (and `runs/`)
/// first, so no file of an earlier run survives beside a new one.
pub const RESULT_FILES: [&str; 13] = [
    "table7.md",
    "table7.csv",
    "calibration.csv",
    "slump.toml",
    "force_table.csv",
    "bend_forces.csv",
    "section_force.csv",
    "balance.csv",
    "process.toml",
    "process.ssv",
    "pf_table.ssv",
    "report.md",
    ".boomsim-dem",
];

/// Progress of a batch of runs: (label, steps done over all runs, total steps).
pub type Progress<'a> = &'a (dyn Fn(&str, u64, u64) + Sync);

/// Arguments common to both commands.
#[derive(Debug, Clone, clap::Args)]
pub struct CommonArgs {
    /// Number of runs (seeds seed, seed+1, …).
    #[arg(long, default_value_t = 3)]
    pub seeds: usize,
    /// First seed.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Cohesion scale κ (1/m): cohesion energy density = κ × the surface energy of Table 5.
    #[arg(long)]
    pub kappa: Option<f64>,
    /// Divisor of the shear moduli (a longer time step; 1 = the paper's moduli).
    #[arg(long, default_value_t = 100.0)]
    pub softening: f64,
    /// Particle radius multiplier (coarse-graining; 1 = Table 6; default 1 for the slump,
    /// 2 for the pipe: a DN125 pipe of real particles is ~32 000 of them, ~50 min a run).
    #[arg(long)]
    pub radius_scale: Option<f64>,
    /// A TOML file overriding Tables 5–6 (see dem/decks/README.md).
    #[arg(long)]
    pub materials: Option<PathBuf>,
    /// Aggregate share of the particle mass.
    #[arg(long, default_value_t = 0.45)]
    pub aggregate_fraction: f64,
    /// Time step as a fraction of the Rayleigh time (at most 0.3).
    #[arg(long, default_value_t = 0.15)]
    pub dt_fraction: f64,
    /// Runs at the same time (default: cores / processes, at most the number of runs).
    #[arg(long)]
    pub jobs: Option<usize>,
    /// MPI processes per run (mpirun; 1 runs the engine directly).
    #[arg(long, default_value_t = 1)]
    pub processes: usize,
    /// Use this deck body instead of the built-in one (a modified copy of
    /// dem/decks/slump.lmp or pipe.lmp; the generated variable header is kept).
    #[arg(long)]
    pub deck: Option<PathBuf>,
    /// Output directory (created if missing; runs go to DIR/runs/).
    #[arg(long)]
    pub out: PathBuf,
}

impl CommonArgs {
    fn concrete(&self, kappa: f64, default_radius_scale: f64) -> Result<Concrete> {
        let base = Concrete {
            softening: self.softening,
            cohesion_scale: kappa,
            radius_scale: self.radius_scale.unwrap_or(default_radius_scale),
            aggregate_mass_fraction: self.aggregate_fraction,
            ..Concrete::paper()
        };
        match &self.materials {
            None => Ok(base),
            Some(p) => {
                let text = std::fs::read_to_string(p)
                    .map_err(|e| file_error(p, format!("cannot read: {e}")))?;
                base.with_file(&text, &p.display().to_string())
            }
        }
    }

    fn jobs(&self, engine: &Engine) -> usize {
        let cores = std::thread::available_parallelism()
            .map(|n| n.get())
            .unwrap_or(1);
        self.jobs
            .unwrap_or((cores / engine.processes).max(1))
            .clamp(1, self.seeds.max(1))
    }

    /// The deck body: `--deck` or the built-in `default`.
    fn body(&self, default: &str) -> Result<String> {
        match &self.deck {
            None => Ok(default.to_string()),
            Some(p) => std::fs::read_to_string(p)
                .map_err(|e| file_error(p, format!("cannot read the deck: {e}"))),
        }
    }

    fn prepare(&self) -> Result<(Engine, PathBuf)> {
        if self.seeds == 0 {
            return Err(Error::Input("--seeds must be at least 1".into()));
        }
        if self.seed + self.seeds as u64 > MAX_SEED {
            return Err(Error::Input(format!(
                "--seed {} with --seeds {}: seeds go up to {MAX_SEED}",
                self.seed, self.seeds
            )));
        }
        let engine = Engine::locate(self.processes)?;
        // a previous run's results must not sit beside this one's: remove them first
        let runs = self.out.join("runs");
        for name in RESULT_FILES {
            let p = self.out.join(name);
            if p.is_file() {
                std::fs::remove_file(&p)
                    .map_err(|e| file_error(&p, format!("cannot remove the old result: {e}")))?;
            }
        }
        if runs.is_dir() {
            std::fs::remove_dir_all(&runs)
                .map_err(|e| file_error(&runs, format!("cannot remove the old runs: {e}")))?;
        }
        std::fs::create_dir_all(&runs)
            .map_err(|e| file_error(&runs, format!("cannot create the output directory: {e}")))?;
        Ok((engine, runs))
    }
}

/// Runs `one(seed, progress)` for every seed on `jobs` threads, reporting the summed
/// progress under `label`; the first failure is returned after all runs ended.
fn for_seeds<T: Send>(
    common: &CommonArgs,
    jobs: usize,
    label: &str,
    progress: Progress,
    one: impl Fn(u64, &(dyn Fn(u64, u64) + Sync)) -> Result<T> + Sync,
) -> Result<Vec<T>> {
    let steps = Mutex::new(vec![(0u64, 0u64); common.seeds]);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs)
        .build()
        .map_err(|e| Error::Threads {
            jobs,
            reason: e.to_string(),
        })?;
    let results: Vec<Result<T>> = pool.install(|| {
        (0..common.seeds)
            .into_par_iter()
            .map(|k| {
                let report = |done: u64, total: u64| {
                    let mut s = steps.lock().expect("progress lock");
                    s[k] = (done, total);
                    let (d, t) = s.iter().fold((0, 0), |a, b| (a.0 + b.0, a.1 + b.1));
                    progress(label, d, t);
                };
                one(common.seed + k as u64, &report)
            })
            .collect()
    });
    results.into_iter().collect()
}

/// One κ of a slump calibration (or the single κ of a plain run) and its runs.
#[derive(Debug, Clone)]
struct Evaluation {
    iteration: usize,
    kappa: f64,
    results: Vec<(u64, SlumpResult)>,
}

/// `boomsim dem slump` arguments.
#[derive(Debug, Clone, clap::Args)]
pub struct SlumpArgs {
    /// Common run settings.
    #[command(flatten)]
    pub common: CommonArgs,
    /// Geometry scale of the cone (1 = Abrams: 200/100 mm diameters, 300 mm high).
    #[arg(long, default_value_t = 1.0)]
    pub scale: f64,
    /// Lift speed of the cone (m/s).
    #[arg(long, default_value_t = 0.2)]
    pub lift_speed: f64,
    /// Settling time of the filled column (s).
    #[arg(long, default_value_t = 0.6)]
    pub fill_time: f64,
    /// Flow time after the lift (s).
    #[arg(long, default_value_t = 0.6)]
    pub flow_time: f64,
    /// Adjust κ until the mean slump over the seeds is within the tolerance of the target.
    #[arg(long)]
    pub calibrate: bool,
    /// Target slump (mm) of the full-size cone: the paper's experimental mean; a cone
    /// scaled by --scale aims at target × scale.
    #[arg(long, default_value_t = 197.5)]
    pub target_mm: f64,
    /// Relative tolerance of the calibration.
    #[arg(long, default_value_t = 0.03)]
    pub tolerance: f64,
    /// Largest number of κ values tried by the calibration.
    #[arg(long, default_value_t = 8)]
    pub max_iterations: usize,
}

/// What `dem slump` produced.
#[derive(Debug, Clone)]
pub struct SlumpOutcome {
    /// The summary printed at the end.
    pub summary: String,
    /// False when a calibration did not reach its target.
    pub reached: bool,
}

/// Runs `dem slump`: the arguments checked, the runs at one κ or a calibration's, the results
/// of the chosen κ written, the summary.
pub fn slump(args: &SlumpArgs, progress: Progress) -> Result<SlumpOutcome> {
    let c = &args.common;
    let kappa0 = c.kappa.unwrap_or(Concrete::paper().cohesion_scale);
    let concrete = c.concrete(kappa0, 1.0)?;
    slump_case(args, &concrete, kappa0).validate()?;
    check_slump_args(args, kappa0)?;
    let body = c.body(slump::DECK)?;
    let (engine, runs_dir) = c.prepare()?;
    let jobs = c.jobs(&engine);
    let launch = Launch {
        engine: &engine,
        parent: &runs_dir,
        body: &body,
    };
    let evaluations = Mutex::new(Vec::<Evaluation>::new());
    let evaluate = |kappa: f64| -> Result<f64> {
        let case = slump_case(args, &concrete, kappa);
        let iteration = evaluations.lock().expect("lock").len() + 1;
        let label = if args.calibrate {
            format!("calibration {iteration}, kappa {kappa:.4e} 1/m")
        } else {
            format!("slump, kappa {kappa:.4e} 1/m")
        };
        let results = for_seeds(c, jobs, &label, progress, |seed, report| {
            let name = if args.calibrate {
                format!("iter{iteration:02}-seed{seed}")
            } else {
                format!("seed{seed}")
            };
            slump::run_one(&launch, &case, &name, seed, report).map(|(r, _)| (seed, r))
        })?;
        let mean = results.iter().map(|(_, r)| r.slump).sum::<f64>() / results.len() as f64;
        evaluations.lock().expect("lock").push(Evaluation {
            iteration,
            kappa,
            results,
        });
        Ok(mean)
    };
    let target = args.target_mm * 1e-3 * args.scale;
    let (reached, kappa, mean) = find_kappa(args, &concrete, kappa0, target, evaluate)?;
    let evaluations = evaluations.into_inner().expect("lock");
    let chosen = &evaluations
        .iter()
        .find(|e| e.kappa == kappa)
        .expect("the chosen kappa was evaluated")
        .results;
    let case = slump_case(args, &concrete, kappa);
    write_slump_results(args, &case, &evaluations, chosen, kappa, mean, reached)?;
    let summary = slump_summary(args, &evaluations, chosen, (kappa, mean, target), reached);
    Ok(SlumpOutcome { summary, reached })
}

/// The slump case of the arguments with the cohesion scale `kappa` (1/m) on `concrete`.
fn slump_case(args: &SlumpArgs, concrete: &Concrete, kappa: f64) -> SlumpCase {
    let concrete = Concrete {
        cohesion_scale: kappa,
        ..concrete.clone()
    };
    let mut case = SlumpCase::abrams(concrete, args.scale);
    case.lift_speed = args.lift_speed;
    case.fill_time = args.fill_time;
    case.flow_time = args.flow_time;
    case.dt_fraction = args.common.dt_fraction;
    case
}

/// Checks the target, the calibration's start and its tolerance; the error names the option.
fn check_slump_args(args: &SlumpArgs, kappa0: f64) -> Result<()> {
    if !(args.target_mm > 0.0 && args.target_mm < 300.0) {
        return Err(Error::Input(format!(
            "--target-mm {}: must be in (0, 300 mm), the full-size cone height",
            args.target_mm
        )));
    }
    if args.calibrate && !(kappa0 > 0.0) {
        return Err(Error::Input(format!(
            "--kappa {kappa0}: a calibration starts from kappa > 0 (it searches on log kappa)"
        )));
    }
    if !(args.tolerance > 0.0 && args.tolerance < 1.0) {
        return Err(Error::Input(format!(
            "--tolerance {}: must be in (0, 1)",
            args.tolerance
        )));
    }
    Ok(())
}

/// (reached, κ, mean slump): the calibration's closest κ to `target` (m) from `kappa0`, or
/// `kappa0` itself without a calibration; `evaluate` runs the seeds at a κ.
fn find_kappa(
    args: &SlumpArgs,
    concrete: &Concrete,
    kappa0: f64,
    target: f64,
    mut evaluate: impl FnMut(f64) -> Result<f64>,
) -> Result<(bool, f64, f64)> {
    Ok(if args.calibrate {
        let kappa_max = concrete.max_cohesion_scale();
        let cal = slump::calibrate(
            evaluate,
            kappa0,
            kappa_max,
            target,
            args.tolerance,
            args.max_iterations,
        )?;
        let best = cal.closest(target);
        (cal.reached, best.kappa, best.slump)
    } else {
        let mean = evaluate(kappa0)?;
        (true, kappa0, mean)
    })
}

/// The summary line of a slump run (`(kappa, mean, target)`: the chosen κ in 1/m, its mean
/// slump and the target in m).
fn slump_summary(
    args: &SlumpArgs,
    evaluations: &[Evaluation],
    chosen: &[(u64, SlumpResult)],
    (kappa, mean, target): (f64, f64, f64),
    reached: bool,
) -> String {
    let error = (mean - target) / target;
    format!(
        "slump: mean {:.1} mm over {} seeds at kappa {:.4e} 1/m (target {:.1} mm, error {:+.1} %){}; {} particles per run; results in {}",
        mean * 1e3,
        chosen.len(),
        kappa,
        target * 1e3,
        100.0 * error,
        if args.calibrate {
            if reached {
                format!(", calibrated in {} iterations", evaluations.len())
            } else {
                format!(
                    ", NOT calibrated: the closest of {} iterations is shown",
                    evaluations.len()
                )
            }
        } else {
            String::new()
        },
        chosen.first().map(|(_, r)| r.particles).unwrap_or(0),
        args.common.out.display()
    )
}

fn write_slump_results(
    args: &SlumpArgs,
    case: &SlumpCase,
    evaluations: &[Evaluation],
    chosen: &[(u64, SlumpResult)],
    kappa: f64,
    mean: f64,
    reached: bool,
) -> Result<()> {
    let out = &args.common.out;
    let target = args.target_mm * args.scale;
    let mut md = format!(
        "# Virtual slump test (Table 7 of the paper)\n\nCone {:.0}/{:.0} mm, {:.0} mm high; kappa = {:.4e} 1/m (cohesion energy density = kappa × Table 5 surface energy); {} particles; lift {} m/s; simulated {:.2} s per run at dt = {:.3e} s.\n\n| simulation identifier | seed | degree of collapse (slump) / mm | spread / mm | mean of the experiment (× cone scale) / mm | error |\n|---|---|---|---|---|---|\n",
        2e3 * case.cone[0],
        2e3 * case.cone[1],
        1e3 * case.cone[2],
        kappa,
        chosen.first().map(|(_, r)| r.particles).unwrap_or(0),
        case.lift_speed,
        case.phase_steps().iter().sum::<u64>() as f64 * case.dt(),
        case.dt()
    );
    let mut csv = String::from(
        "identifier,seed,kappa_per_m,slump_mm,spread_mm,experiment_mean_mm,particles,aggregate_mass_fraction\n",
    );
    for (k, (seed, r)) in chosen.iter().enumerate() {
        md.push_str(&format!(
            "| {} | {seed} | {:.1} | {:.0} | {target} | {:+.1} % |\n",
            k + 1,
            r.slump * 1e3,
            r.spread * 1e3,
            100.0 * (r.slump * 1e3 - target) / target
        ));
        csv.push_str(&format!(
            "{},{seed},{kappa:e},{},{},{target},{},{}\n",
            k + 1,
            r.slump * 1e3,
            r.spread * 1e3,
            r.particles,
            r.aggregate_mass_fraction
        ));
    }
    let fill_top =
        chosen.iter().map(|(_, r)| r.initial_top).sum::<f64>() / chosen.len().max(1) as f64;
    md.push_str(&format!(
        "| mean | | {:.1} | | {target} | {:+.1} % |\n\nSlump = mould height − pile top within {:.0} mm of the axis; the cut fill's top there was {:.1} mm before the lift (mould {:.0} mm).\n\nThe paper's virtual runs: 201.2, 203.69, 201, 201.6, 199.61, 200.13, 201.49 mm against 197.5 mm (about 3 % error).\n",
        mean * 1e3,
        100.0 * (mean * 1e3 - target) / target,
        case.axis_radius() * 1e3,
        fill_top * 1e3,
        case.cone[2] * 1e3
    ));
    if args.calibrate {
        md.push_str(&format!(
            "\n## Calibration ({})\n\n| iteration | kappa / (1/m) | mean slump / mm |\n|---|---|---|\n",
            if reached {
                format!("reached within {:.1} %", 100.0 * args.tolerance)
            } else {
                format!(
                    "NOT reached within {:.1} % in {} iterations: the closest value is shown above",
                    100.0 * args.tolerance,
                    evaluations.len()
                )
            }
        ));
        let mut cal = String::from("iteration,kappa_per_m,mean_slump_mm\n");
        for Evaluation {
            iteration: i,
            kappa: k,
            results: rs,
        } in evaluations
        {
            let m = rs.iter().map(|(_, r)| r.slump).sum::<f64>() / rs.len() as f64 * 1e3;
            md.push_str(&format!("| {i} | {k:.4e} | {m:.1} |\n"));
            cal.push_str(&format!("{i},{k:e},{m}\n"));
        }
        write_atomically(&out.join("calibration.csv"), cal.as_bytes())?;
    }
    let toml = format!(
        "# boomsim dem slump result (bind with `boomsim dem pipe --calibration FILE`)\ncohesion_scale = {kappa:e}  # kappa, 1/m\nmean_slump_mm = {}\ntarget_mm = {target}\ncalibrated = {}\nreached = {reached}\nseeds = {}\nparticles = {}\nsoftening = {}\nradius_scale = {}\n",
        mean * 1e3,
        args.calibrate,
        chosen.len(),
        chosen.first().map(|(_, r)| r.particles).unwrap_or(0),
        case.concrete.softening,
        case.concrete.radius_scale
    );
    write_atomically(&out.join("table7.csv"), csv.as_bytes())?;
    write_atomically(&out.join("table7.md"), md.as_bytes())?;
    write_atomically(&out.join("slump.toml"), toml.as_bytes())?;
    Ok(())
}

/// `boomsim dem pipe` arguments.
#[derive(Debug, Clone, clap::Args)]
pub struct PipeArgs {
    /// Common run settings.
    #[command(flatten)]
    pub common: CommonArgs,
    /// κ from a `dem slump` result (its slump.toml `cohesion_scale`); --kappa wins.
    #[arg(long)]
    pub calibration: Option<PathBuf>,
    /// Inner pipe diameter (m; DN125).
    #[arg(long, default_value_t = 0.125)]
    pub diameter: f64,
    /// Centre-line radius of both bends (m).
    #[arg(long, default_value_t = 0.275)]
    pub bend_radius: f64,
    /// Turn of each bend (deg), in (0, 180).
    #[arg(long, default_value_t = 90.0)]
    pub bend_angle: f64,
    /// Inlet straight (m).
    #[arg(long, default_value_t = 0.5)]
    pub inlet_length: f64,
    /// Middle straight (m).
    #[arg(long, default_value_t = 0.5)]
    pub middle_length: f64,
    /// Outlet straight (m).
    #[arg(long, default_value_t = 0.5)]
    pub outlet_length: f64,
    /// Mean pump velocity (m/s; default: the PipelineForce mean flow 60 m³/h in DN125).
    #[arg(long)]
    pub v_mean: Option<f64>,
    /// Stroke period (s), as the PipelineForce FMU.
    #[arg(long, default_value_t = 2.2)]
    pub stroke_period: f64,
    /// S-valve changeover time (s), as the PipelineForce FMU.
    #[arg(long, default_value_t = 0.25)]
    pub changeover: f64,
    /// Flow lost mid-changeover (fraction), as the PipelineForce FMU.
    #[arg(long, default_value_t = 0.9)]
    pub flow_stall: f64,
    /// Fill time before the measurement (s).
    #[arg(long, default_value_t = 2.5)]
    pub fill_time: f64,
    /// Measurement time (s; default one stroke period).
    #[arg(long)]
    pub measure_time: Option<f64>,
    /// Force output interval (s); forces are averaged over it.
    #[arg(long, default_value_t = 0.01)]
    pub output_interval: f64,
    /// Length of the insertion zone at the start of the inlet (m).
    #[arg(long, default_value_t = 0.2)]
    pub drive_length: f64,
    /// Relaxation time of the drive towards the pump velocity (s).
    #[arg(long, default_value_t = 0.005)]
    pub drive_tau: f64,
    /// Boom D-H joint angles 1–7 (deg), comma-separated (default: the Boom FMU's default
    /// pose), for the bend forces scaled to the boom's bends in report.md (information;
    /// the section force table does not depend on the pose).
    #[arg(long, value_delimiter = ',', allow_negative_numbers = true)]
    pub pose: Vec<f64>,
    /// The pipe lengths l_2..l_7 (m) of the boom's sections the force table is scaled to
    /// (None: the PipelineForce defaults, [`pipe::boom_section_lengths`]); set by a caller
    /// that knows the truck (boomsim's `dem pipe --boom`).
    #[arg(skip)]
    pub section_lengths: Option<Vec<f64>>,
}

/// Mean velocity of the PipelineForce FMU's mean flow (60 m³/h) in DN125 (m/s).
pub fn default_velocity() -> f64 {
    60.0 / 3600.0 / (std::f64::consts::PI * 0.125 * 0.125 / 4.0)
}

/// Reads `cohesion_scale` from a slump.toml.
fn kappa_from(path: &Path) -> Result<f64> {
    let text =
        std::fs::read_to_string(path).map_err(|e| file_error(path, format!("cannot read: {e}")))?;
    let v: toml::Value =
        toml::from_str(&text).map_err(|e| file_error(path, e.to_string().replace('\n', " ")))?;
    let k = v
        .get("cohesion_scale")
        .and_then(|x| x.as_float())
        .ok_or_else(|| file_error(path, "no `cohesion_scale` number (a dem slump slump.toml)"))?;
    if v.get("reached").and_then(|x| x.as_bool()) == Some(false) {
        return Err(file_error(
            path,
            "the calibration did not reach its target; pass --kappa to use its closest value anyway",
        ));
    }
    Ok(k)
}

impl PipeArgs {
    /// The case these arguments describe.
    pub fn case(&self) -> Result<PipeCase> {
        let c = &self.common;
        let kappa = match (c.kappa, &self.calibration) {
            (Some(k), _) => k,
            (None, Some(p)) => kappa_from(p)?,
            (None, None) => Concrete::paper().cohesion_scale,
        };
        let case = PipeCase {
            concrete: c.concrete(kappa, 2.0)?,
            pipe: ZBend {
                radius: self.diameter / 2.0,
                bend_radius: self.bend_radius,
                angle: self.bend_angle.to_radians(),
                inlet: self.inlet_length,
                middle: self.middle_length,
                outlet: self.outlet_length,
            },
            v_mean: self.v_mean.unwrap_or_else(default_velocity),
            stroke_period: self.stroke_period,
            changeover: self.changeover,
            flow_stall: self.flow_stall,
            drive_length: self.drive_length,
            drive_tau: self.drive_tau,
            fill_time: self.fill_time,
            measure_time: self.measure_time.unwrap_or(self.stroke_period),
            output_interval: self.output_interval,
            dt_fraction: c.dt_fraction,
            thermo_every: 1000,
        };
        case.validate()?;
        Ok(case)
    }

    fn pose(&self) -> Result<Vec<f64>> {
        if self.pose.is_empty() {
            return Ok(pipe::default_pose());
        }
        // one joint angle per rod: the turret's and each section's
        let joints = self.section_lengths.as_ref().map_or(7, |l| l.len() + 1);
        if self.pose.len() != joints {
            return Err(Error::Input(format!(
                "--pose: {joints} joint angles expected, got {}",
                self.pose.len()
            )));
        }
        Ok(self.pose.clone())
    }
}

/// What `dem pipe` produced.
#[derive(Debug, Clone)]
pub struct PipeOutcome {
    /// The summary printed at the end.
    pub summary: String,
    /// The force table.
    pub table: PathBuf,
}

/// Relative tolerance of the momentum balance of the walls over the measurement
/// ([`PipeRun::balance`]: of |ΣF_x| in x, of the weight in z); reported per run. The deck
/// author's runs closed to 0.7 % with J_out estimated from the outflow mass.
pub const BALANCE_TOLERANCE: f64 = 0.02;

/// Runs `dem pipe`.
pub fn pipe(args: &PipeArgs, progress: Progress) -> Result<PipeOutcome> {
    let case = args.case()?;
    let pose = args.pose()?;
    let body = args.common.body(pipe::DECK)?;
    let (engine, runs_dir) = args.common.prepare()?;
    let jobs = args.common.jobs(&engine);
    let launch = Launch {
        engine: &engine,
        parent: &runs_dir,
        body: &body,
    };
    let label = format!(
        "pipe, {} seeds, ~{:.0} particles each",
        args.common.seeds,
        case.expected_particles()
    );
    let runs: Vec<(u64, PipeRun)> =
        for_seeds(&args.common, jobs, &label, progress, |seed, report| {
            pipe::run_one(&launch, &case, &format!("seed{seed}"), seed, report)
                .map(|(r, _)| (seed, r))
        })?;
    write_pipe_results(args, &case, &pose, &runs)
}

/// The DEM section's statistics of one run against the physics plug inertia (N).
struct SectionStats {
    mass: f64,
    density: f64,
    mean: f64,
    dem: pipe::Spread,
    physics: pipe::Spread,
    walls: pipe::Spread,
    drive: pipe::Spread,
    across: pipe::Spread,
    correlation: Option<f64>,
}

impl SectionStats {
    fn new(s: &pipe::SectionSeries, physics: &[f64], case: &PipeCase) -> SectionStats {
        SectionStats {
            mass: pipe::mean(&s.mass),
            density: s.density(&case.pipe),
            mean: pipe::mean(&s.resultant),
            dem: pipe::spread(&s.fluctuation),
            physics: pipe::spread(physics),
            walls: pipe::spread(&s.walls),
            drive: pipe::spread(&s.drive),
            across: pipe::spread(&s.across),
            correlation: pipe::correlation(&s.fluctuation, physics),
        }
    }

    /// DEM over physics, peak-to-peak and RMS (None without a physics fluctuation).
    fn ratios(&self) -> (Option<f64>, Option<f64>) {
        let r = |a: f64, b: f64| (b > 0.0).then(|| a / b);
        (
            r(self.dem.peak_to_peak, self.physics.peak_to_peak),
            r(self.dem.rms, self.physics.rms),
        )
    }
}

/// A ratio for the report ("n/a" without one).
fn ratio_text(r: Option<f64>) -> String {
    r.map(|x| format!("{x:.3}")).unwrap_or_else(|| "n/a".into())
}

/// The mean of the ratios that exist (None if none does).
fn mean_ratio(r: impl Iterator<Item = Option<f64>>) -> Option<f64> {
    let v: Vec<f64> = r.flatten().collect();
    (!v.is_empty()).then(|| pipe::mean(&v))
}

/// Writes the results of the pipe runs into the output folder: the runs analysed, the
/// force table, the runs' series, the report (the case, the momentum balance, the section
/// against the physics, the identified process, its use), the process and the parameter
/// sets; the summary line.
fn write_pipe_results(
    args: &PipeArgs,
    case: &PipeCase,
    pose: &[f64],
    runs: &[(u64, PipeRun)],
) -> Result<PipeOutcome> {
    let out = &args.common.out;
    let lengths = args
        .section_lengths
        .clone()
        .unwrap_or_else(pipe::boom_section_lengths);
    let a = PipeAnalysis::of(case, runs, lengths)?;
    let table = write_force_table(args, case, runs, &a)?;
    write_series(out, case, runs, &a)?;
    let mut report = pipe_case_md(args, case, &a);
    let (balance, worst) = balance_md(out, case, runs, &a)?;
    report.push_str(&balance);
    report.push_str(&section_md(case, runs, &a));
    let (process_md, process) = identified_process(out, args, runs, &a)?;
    report.push_str(&process_md);
    report.push_str(&use_md(out, case, &pipe::boom_turns(pose), &table, &a)?);
    write_atomically(&out.join("process.toml"), process.as_bytes())?;
    write_atomically(&out.join("report.md"), report.as_bytes())?;
    let summary = pipe_summary(runs, &a, worst, &table);
    Ok(PipeOutcome { summary, table })
}

/// The pipe runs analysed: each run's bend forces on the bisectors, its DEM section, the
/// physics plug inertia and their statistics; the section's geometry, the output interval,
/// the process identified over the runs (two or more), whether the table is periodic.
struct PipeAnalysis {
    bisectors: Vec<[Vec<f64>; 2]>,
    sections: Vec<pipe::SectionSeries>,
    physics: Vec<Vec<f64>>,
    stats: Vec<SectionStats>,
    /// DEM over physics, peak-to-peak and RMS, mean over the runs.
    ratio_pp: Option<f64>,
    ratio_rms: Option<f64>,
    /// The DEM section's extent along its axis (m).
    l_dem: f64,
    /// The boom's section lengths l_2..l_{N+1} (m; six for the shipped boom).
    lengths: Vec<f64>,
    axis: [f64; 2],
    /// The output interval (s).
    dt: f64,
    identified: Option<pipe::Identified>,
    /// The measurement's span (s).
    span: f64,
    /// Whether the measurement spans whole strokes (the pulsation repeats).
    periodic: bool,
}

impl PipeAnalysis {
    /// The analysis of `runs` of `case`.
    fn of(case: &PipeCase, runs: &[(u64, PipeRun)], lengths: Vec<f64>) -> Result<PipeAnalysis> {
        let bisectors: Vec<[Vec<f64>; 2]> = runs
            .iter()
            .map(|(_, r)| {
                [
                    r.along_bisector(&case.pipe, 0),
                    r.along_bisector(&case.pipe, 1),
                ]
            })
            .collect();
        let sections: Vec<pipe::SectionSeries> =
            runs.iter().map(|(_, r)| r.section(&case.pipe)).collect();
        let physics: Vec<Vec<f64>> = runs
            .iter()
            .zip(&sections)
            .map(|((_, r), s)| case.plug_inertia(s.density(&case.pipe), &r.time))
            .collect();
        let stats: Vec<SectionStats> = sections
            .iter()
            .zip(&physics)
            .map(|(s, p)| SectionStats::new(s, p, case))
            .collect();
        let (ratio_pp, ratio_rms) = (
            mean_ratio(stats.iter().map(|s| s.ratios().0)),
            mean_ratio(stats.iter().map(|s| s.ratios().1)),
        );
        let l_dem = pipe::section_length(&case.pipe);
        let axis = pipe::section_axis(&case.pipe);
        let dt = case.output_interval();
        let identified = if runs.len() >= 2 {
            let channels: Vec<Vec<Vec<f64>>> = sections
                .iter()
                .map(|s| vec![s.fluctuation.clone()])
                .collect();
            Some(pipe::identify(&channels, dt)?)
        } else {
            None
        };
        // periodic when the measurement spans whole strokes (the pulsation repeats)
        let span = case.phase_steps()[1] as f64 * case.dt();
        let periodic = case.measures_whole_strokes();
        Ok(PipeAnalysis {
            bisectors,
            sections,
            physics,
            stats,
            ratio_pp,
            ratio_rms,
            l_dem,
            lengths,
            axis,
            dt,
            identified,
            span,
            periodic,
        })
    }
}

/// Writes `force_table.csv`: the section fluctuations mapped to the boom's sections, with the
/// comment lines that say where they come from and bind the PipelineForce; its path.
fn write_force_table(
    args: &PipeArgs,
    case: &PipeCase,
    runs: &[(u64, PipeRun)],
    a: &PipeAnalysis,
) -> Result<PathBuf> {
    let out = &args.common.out;
    let sections = &a.sections;
    let l_dem = a.l_dem;
    let lengths = &a.lengths;
    let axis = a.axis;
    let dt = a.dt;
    let identified = &a.identified;
    let span = a.span;
    let periodic = a.periodic;
    let mut comments = vec![
        format!(
            "source = boomsim-dem-pipe  (LIGGGHTS, {} runs, Z-bend {}° R{} mm, DN{:.0}, v_mean {:.3} m/s)",
            runs.len(),
            args.bend_angle,
            case.pipe.bend_radius * 1e3,
            case.pipe.radius * 2e3,
            case.v_mean
        ),
        format!(
            "mapping: F_j = (DEM section resultant along its axis) less its run mean, times l_j / l_DEM; section bend1 + middle + bend2 (meshes + weight of the concrete in them - the drive on its particles), axis (cos a, sin a) = ({:.4}, {:.4}), l_DEM = {l_dem} m (extent along the axis), l_2..{} = {:?} m ({})",
            axis[0], axis[1], lengths.len() + 1, lengths,
            if args.section_lengths.is_some() { "the boom's" } else { "PipelineForce defaults" }
        ),
        "meaning: the net load of the concrete in section j's pipe along its axis at the pin of joint j (PipelineForce force_model 0, directions from the section angles: any pose)".into(),
        "force_model = 0".into(),
    ];
    comments.push(format!("table_periodic = {periodic}"));
    if let Some(id) = identified {
        comments.push(format!("corr_time = {}", id.corr_time));
        comments.push(format!("radius_ratio = {}", id.radius_ratio));
    }
    comments.push(format!("runs = {}", runs.len()));
    let mut table_rows = Vec::new();
    for ((seed, r), s) in runs.iter().zip(sections) {
        table_rows.push(pipe::TableRun {
            id: *seed,
            time: pump_clock(case, dt, r),
            force: pipe::map_section_to_boom(&s.fluctuation, l_dem, lengths)?,
        });
    }
    let table = out.join("force_table.csv");
    write_atomically(
        &table,
        pipe::force_table_csv(&comments, &table_rows, periodic.then_some(span)).as_bytes(),
    )?;
    Ok(table)
}

/// The times of run `r`'s rows on the pump clock: each row averages the interval `dt` before
/// it, so it is tabulated at the interval's midpoint, on the pump clock modulo whole strokes
/// (so the changeovers fall where the FMU's pump has them).
fn pump_clock(case: &PipeCase, dt: f64, r: &PipeRun) -> Vec<f64> {
    let phase = case.measurement_phase();
    r.time.iter().map(|t| phase + t - dt / 2.0).collect()
}

/// Writes the runs' series: `bend_forces.csv` (the bends' forces) and `section_force.csv`
/// (the section's resultant, its fluctuation and the physics).
fn write_series(
    out: &Path,
    case: &PipeCase,
    runs: &[(u64, PipeRun)],
    a: &PipeAnalysis,
) -> Result<()> {
    let bisectors = &a.bisectors;
    let sections = &a.sections;
    let physics = &a.physics;
    let dt = a.dt;
    let mut raw = String::from(
        "run,time,bend1_bisector_N,bend2_bisector_N,bend1_fx_N,bend1_fz_N,bend2_fx_N,bend2_fz_N\n",
    );
    for ((seed, r), b) in runs.iter().zip(bisectors) {
        for (i, t) in r.time.iter().enumerate() {
            let (f1, f2) = (r.bend[0][i], r.bend[1][i]);
            raw.push_str(&format!(
                "{seed},{t:?},{:?},{:?},{:?},{:?},{:?},{:?}\n",
                b[0][i], b[1][i], f1[0], f1[1], f2[0], f2[1]
            ));
        }
    }
    write_atomically(&out.join("bend_forces.csv"), raw.as_bytes())?;
    let mut section_csv = String::from(
        "run,time_s,pump_clock_s,resultant_N,fluctuation_N,physics_N,walls_N,drive_N,across_N,mass_kg\n",
    );
    for (((seed, r), s), p) in runs.iter().zip(sections).zip(physics) {
        for (i, (t, c)) in r.time.iter().zip(pump_clock(case, dt, r)).enumerate() {
            section_csv.push_str(&format!(
                "{seed},{t:?},{c:?},{:?},{:?},{:?},{:?},{:?},{:?},{:?}\n",
                s.resultant[i],
                s.fluctuation[i],
                p[i],
                s.walls[i],
                s.drive[i],
                s.across[i],
                s.mass[i]
            ));
        }
    }
    write_atomically(&out.join("section_force.csv"), section_csv.as_bytes())?;
    Ok(())
}

/// The report's title and case: the Z-bend, the flow, the particles and the times.
fn pipe_case_md(args: &PipeArgs, case: &PipeCase, a: &PipeAnalysis) -> String {
    let dt = a.dt;
    let span = a.span;
    format!(
        "# DEM pipe run (boomsim dem pipe)\n\nZ-bend: two bends of {}° with centre-line radius {} m, pipe diameter {} m, straights {} / {} / {} m; mean velocity {:.3} m/s pulsating with the PipelineForce pump law (stroke {} s, changeover {} s, stall {}). Particles: ~{:.0} expected in the full pipe, radius scale {}, softening {}, kappa {:.4e} 1/m, dt {:.3e} s ({} of the Rayleigh time); fill {} s, measurement {:.3} s, output every {:.4} s (forces averaged over each interval).\n\n",
        args.bend_angle,
        case.pipe.bend_radius,
        case.pipe.radius * 2.0,
        case.pipe.inlet,
        case.pipe.middle,
        case.pipe.outlet,
        case.v_mean,
        case.stroke_period,
        case.changeover,
        case.flow_stall,
        case.expected_particles(),
        case.concrete.radius_scale,
        case.concrete.softening,
        case.concrete.cohesion_scale,
        case.dt(),
        case.dt_fraction,
        case.fill_time,
        span,
        dt
    )
}

/// The momentum balance of the walls per run, as a report section, also written to
/// `balance.csv`; the section and the worst relative error.
fn balance_md(
    out: &Path,
    case: &PipeCase,
    runs: &[(u64, PipeRun)],
    a: &PipeAnalysis,
) -> Result<(String, f64)> {
    let bisectors = &a.bisectors;
    let mut report = String::new();
    report.push_str("## Runs and the momentum balance of the walls\n\nTime means over the measurement of the force by the particles on all five meshes against the other terms of the particles' momentum balance, ΣF_walls = F_drive − m g ẑ + J_in − J_out − ΔP/T (J from the inserted and outflow masses at the mean velocity). Errors relative to |ΣF_x| (x) and to the weight in the pipe (z).\n\n| seed | atoms | inserted | through the outlet | lost | bend 1 mean (N, bisector) | bend 2 mean (N, bisector) | walls x (N) | predicted x (N) | x error | walls z (N) | predicted z (N) | z error |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    let mut worst = 0.0f64;
    let mut balance_csv = String::from(
        "seed,walls_x_N,predicted_x_N,scale_x_N,walls_z_N,predicted_z_N,weight_N,lost\n",
    );
    for ((seed, r), b) in runs.iter().zip(bisectors) {
        let [((wx, ex), sx), ((wz, ez), sz)] = r.balance(case.v_mean);
        let (rx, rz) = (
            (wx - ex).abs() / sx.max(1e-300),
            (wz - ez).abs() / sz.max(1e-300),
        );
        worst = worst.max(rx).max(rz);
        report.push_str(&format!(
            "| {seed} | {} | {} | {} | {} | {:.1} | {:.1} | {wx:.2} | {ex:.2} | {:.2} % | {wz:.2} | {ez:.2} | {:.2} % |\n",
            r.counts[2],
            r.counts[0],
            r.counts[1],
            r.lost(),
            pipe::mean(&b[0]),
            pipe::mean(&b[1]),
            100.0 * rx,
            100.0 * rz
        ));
        balance_csv.push_str(&format!(
            "{seed},{wx},{ex},{sx},{wz},{ez},{sz},{}\n",
            r.lost()
        ));
    }
    write_atomically(&out.join("balance.csv"), balance_csv.as_bytes())?;
    report.push_str(&format!(
        "\nMomentum balance: worst {:.2} % (stated tolerance {:.0} %: {}).\n\n",
        100.0 * worst,
        100.0 * BALANCE_TOLERANCE,
        if worst <= BALANCE_TOLERANCE {
            "PASS"
        } else {
            "FAIL — the runs are not steady; lengthen the fill or the measurement"
        }
    ));
    Ok((report, worst))
}

/// The report's section on the section load against the physics plug inertia.
fn section_md(case: &PipeCase, runs: &[(u64, PipeRun)], a: &PipeAnalysis) -> String {
    let stats = &a.stats;
    let ratio_pp = a.ratio_pp;
    let ratio_rms = a.ratio_rms;
    let l_dem = a.l_dem;
    let axis = a.axis;
    let mut report = String::new();
    // the section against the physics plug inertia
    let area = std::f64::consts::PI * case.pipe.radius * case.pipe.radius;
    report.push_str(&format!(
        "## The section load against the physics plug inertia\n\nDEM section: bend 1 + middle straight + bend 2 (the boom section's straight pipe with its elbows at the swivels), axis t = (cos α, sin α) = ({:.4}, {:.4}) along the flow; extent along t l_DEM = {l_dem:.4} m (centre line {:.4} m), volume {:.4e} m³, pipe area A = {area:.4e} m². Resultant along t = the three meshes' force + the weight of the concrete in them (m_s g ẑ) − the deck's drive on the section's particles (the stand-in for the pressure gradient, whose reaction a real line carries in its wall tension); its run mean is the static/steady part (not an excitation), its deviation from that mean the fluctuation the table carries. Physics: the plug inertia −ρ A l_DEM a(t) of the PipelineForce section model, ρ the DEM concrete's bulk density in the section (time-mean mass / volume), a(t) the concrete's acceleration from the same pump law at v̄ = {:.3} m/s, averaged over each output interval like the DEM rows. Per output interval in `section_force.csv` (time_s from the start of the measurement, pump_clock_s as the force table; resultant, fluctuation, physics, walls = meshes + weight without the drive's share, drive = the drive on the section's particles, across = the resultant normal to t, in N; mass in kg).\n\n| seed | mass in the section (kg) | bulk density (kg/m³) | resultant mean (N) | DEM fluctuation p-p (N) | DEM fluctuation RMS (N) | physics p-p (N) | physics RMS (N) | ratio p-p | ratio RMS | correlation | walls alone p-p / RMS (N) | drive on the section p-p / RMS (N) | across t, RMS (N) |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
        axis[0],
        axis[1],
        pipe::section_centre_line(&case.pipe),
        pipe::section_volume(&case.pipe),
        case.v_mean
    ));
    for ((seed, _), st) in runs.iter().zip(stats) {
        let (pp, rms) = st.ratios();
        report.push_str(&format!(
            "| {seed} | {:.3} | {:.0} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} | {} | {} | {} | {:.2} / {:.2} | {:.2} / {:.2} | {:.2} |\n",
            st.mass,
            st.density,
            st.mean,
            st.dem.peak_to_peak,
            st.dem.rms,
            st.physics.peak_to_peak,
            st.physics.rms,
            ratio_text(pp),
            ratio_text(rms),
            st.correlation.map(|c| format!("{c:.3}")).unwrap_or_else(|| "n/a".into()),
            st.walls.peak_to_peak,
            st.walls.rms,
            st.drive.peak_to_peak,
            st.drive.rms,
            st.across.rms
        ));
    }
    let density = pipe::mean(&stats.iter().map(|s| s.density).collect::<Vec<_>>());
    let dem_pp = pipe::mean(&stats.iter().map(|s| s.dem.peak_to_peak).collect::<Vec<_>>());
    let (v_hi, v_lo) = (
        case.pump_velocity(0.0),
        case.pump_velocity(case.stroke_period - case.changeover / 2.0),
    );
    let flux = density * area * case.v_mean * case.v_mean;
    let flux_range = density * area * (v_hi * v_hi - v_lo * v_lo);
    let cos = case.pipe.angle.cos().abs();
    report.push_str(&format!(
        "\nDEM over physics fluctuation, mean over the runs: peak-to-peak {}, RMS {}. The deck's drive relaxes every particle towards the pump velocity (relaxation time {} s), so most of the fluctuation is the drive's: the agreement checks that the DEM plug moves as one body at its bulk density; what the DEM adds are the walls' share (friction and bend forces changing with the flow) and the run-to-run scatter (below).\n\nMomentum flux through each end of the section (along x at the bends' outer ends): ρ A v̄² = {flux:.2} N at the mean velocity, pulsating between ρ A v_min² and ρ A v_max² (range {flux_range:.2} N, {:.1} % of the DEM fluctuation's peak-to-peak {dem_pp:.2} N). It is part of the resultant, but projected on t it enters with |cos α| = {cos:.3} ({:.2} N range), and the inflow and the outflow cancel for an incompressible plug; the same holds for the particles' contact forces across the two cuts.\n\n",
        ratio_text(ratio_pp),
        ratio_text(ratio_rms),
        case.drive_tau,
        100.0 * flux_range / dem_pp.max(f64::MIN_POSITIVE),
        cos * flux_range
    ));
    report
}

/// The identified interval process: its report section and `process.toml`'s text (and
/// `process.ssv` written, with two runs or more).
fn identified_process(
    out: &Path,
    args: &PipeArgs,
    runs: &[(u64, PipeRun)],
    a: &PipeAnalysis,
) -> Result<(String, String)> {
    let ratio_pp = a.ratio_pp;
    let ratio_rms = a.ratio_rms;
    let l_dem = a.l_dem;
    let dt = a.dt;
    let identified = &a.identified;
    let periodic = a.periodic;
    let mut report = String::new();
    let mut process = format!(
        "# interval process identified by boomsim dem pipe (SI units)\n# quantity: the DEM section's resultant along its axis less its run mean (N), before the l_j / l_DEM scaling\nruns = {}\nbend_angle_deg = {}\noutput_interval_s = {dt}\nperiodic = {periodic}\nsection_length_m = {l_dem}\n",
        runs.len(),
        args.bend_angle
    );
    if let Some(r) = ratio_pp {
        process.push_str(&format!("dem_physics_ratio_peak_to_peak = {r}\n"));
    }
    if let Some(r) = ratio_rms {
        process.push_str(&format!("dem_physics_ratio_rms = {r}\n"));
    }
    match identified {
        Some(id) => {
            report.push_str(&format!(
                "## Identified interval process\n\nEnvelope over the {} runs of the section fluctuation (N, along the axis, before the l_j / l_DEM scaling): mean |midpoint| {:.2} N, mean radius {:.2} N; radius ratio {:.3}. Correlation time from the pooled autocorrelation of the runs' deviations from their mean: l = {:.4} s (fit of exp(−τ/l) down to ρ = 0.1; ρ at the first lags: {}).\n\n",
                id.runs,
                id.mean_abs_mid[0],
                id.mean_rad[0],
                id.radius_ratio,
                id.corr_time,
                id.autocorrelation.iter().take(6).map(|x| format!("{x:.3}")).collect::<Vec<_>>().join(", ")
            ));
            if id.corr_time <= 1.5 * dt {
                report.push_str(&format!("Note: l is within 1.5 output intervals ({dt:.4} s): the forces decorrelate between the runs faster than the output resolves, so l is an upper bound set by the sampling (the run-to-run scatter is particle noise). Shorten --output-interval to resolve it.\n\n"));
            }
            process.push_str(&format!(
                "corr_time = {}\nradius_ratio = {}\nmean_abs_mid_N = {}\nmean_rad_N = {}\n",
                id.corr_time, id.radius_ratio, id.mean_abs_mid[0], id.mean_rad[0]
            ));
            write_atomically(&out.join("process.ssv"), ssv("dem-process", &[("corr_time", "Real", id.corr_time.to_string())]).as_bytes())?;
        }
        None => report.push_str("## Identified interval process\n\nOne run only: no envelope or correlation time (run at least 2 seeds); the PipelineForce FMU uses its table_rel_radius for a single run.\n\n"),
    }
    Ok((report, process))
}

/// Writes `pf_table.ssv` (the table bound to the PipelineForce); the report's Use section, with
/// the bend forces mapped to the boom's bends at the pose (`turns`, deg).
fn use_md(
    out: &Path,
    case: &PipeCase,
    turns: &[f64],
    table: &Path,
    a: &PipeAnalysis,
) -> Result<String> {
    let bisectors = &a.bisectors;
    let l_dem = a.l_dem;
    let lengths = &a.lengths;
    let periodic = a.periodic;
    let mut report = String::new();
    let table_abs = std::fs::canonicalize(table).map_err(|e| file_error(table, e.to_string()))?;
    write_atomically(
        &out.join("pf_table.ssv"),
        ssv(
            "dem-force-table",
            &[
                ("force_table", "String", table_abs.display().to_string()),
                ("table_periodic", "Boolean", periodic.to_string()),
                ("force_model", "Integer", "0".into()),
            ],
        )
        .as_bytes(),
    )?;
    let elbow: Vec<Vec<f64>> = bisectors
        .iter()
        .flat_map(|b| pipe::map_to_boom(b, case.pipe.angle, turns))
        .collect();
    let elbow_mean: Vec<f64> = (0..turns.len())
        .map(|j| pipe::mean(&elbow.iter().map(|f| f[j]).collect::<Vec<_>>()))
        .collect();
    let last = turns.len() + 1;
    report.push_str(&format!(
        "## Use\n\n`boomsim study --force-table {}` runs the bounds and the Monte Carlo with this excitation (binds pf.force_table, pf.table_periodic, pf.force_model = 0 and corr_time of both components). In an SSP: bind `pf_table.ssv` to the PipelineForce component and `process.ssv` to both.\n\nMapping to the boom's sections 2–{last}: F_j = (section fluctuation) × l_j / l_DEM with l_j = {:?} m and l_DEM = {l_dem:.4} m, applied by the FMU along section j's axis at the pin of joint j (force_model 0); the table does not depend on the pose.\n\nBend forces (information, `bend_forces.csv`; the previous mapping's table): the DEM bend force less the weight of the concrete in it, on its bisector, scaled to the boom's bends at the pose (turns at joints 2–{last}: {:?}°) by sin(|φ_j|/2)/sin(α/2), has the means {} N — elbow loads of the kind force_model 1 describes (what a clamp takes), not a net load on a section.\n",
        table.display(),
        lengths,
        turns,
        elbow_mean.iter().map(|f| format!("{f:.2}")).collect::<Vec<_>>().join(", ")
    ));
    Ok(report)
}

/// The summary line of the pipe runs (`worst`: the momentum balance's worst error).
fn pipe_summary(runs: &[(u64, PipeRun)], a: &PipeAnalysis, worst: f64, table: &Path) -> String {
    let ratio_pp = a.ratio_pp;
    let ratio_rms = a.ratio_rms;
    let identified = &a.identified;
    format!(
        "pipe: {} runs; {}DEM/physics section fluctuation ratio {} (RMS), {} (peak-to-peak); momentum balance worst {:.2} %; force table {}",
        runs.len(),
        identified
            .as_ref()
            .map(|id| format!(
                "corr_time {:.4} s, radius ratio {:.3}; ",
                id.corr_time, id.radius_ratio
            ))
            .unwrap_or_default(),
        ratio_text(ratio_rms),
        ratio_text(ratio_pp),
        100.0 * worst,
        table.display()
    )
}

/// An SSV parameter set.
fn ssv(name: &str, params: &[(&str, &str, String)]) -> String {
    let mut s = format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<ssv:ParameterSet xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" version=\"1.0\" name=\"{name}\">\n  <ssv:Parameters>\n"
    );
    for (n, ty, v) in params {
        let v = v
            .replace('&', "&amp;")
            .replace('"', "&quot;")
            .replace('<', "&lt;");
        s.push_str(&format!(
            "    <ssv:Parameter name=\"{n}\"><ssv:{ty} value=\"{v}\"/></ssv:Parameter>\n"
        ));
    }
    s.push_str("  </ssv:Parameters>\n</ssv:ParameterSet>\n");
    s
}
