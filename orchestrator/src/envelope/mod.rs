//! `boomsim envelope`: the steady pumping bound over the whole working range — a vibration
//! reach diagram — computed with the two models' libraries directly, pose by pose, and
//! sharded by index over processes (Slurm job arrays, Kubernetes indexed jobs).
//!
//! Points: working poses (a Latin hypercube or a grid over the joints' working ranges, or a
//! CSV list), a one-parameter sweep at the default pose (`--sweep`: the stroke-rate
//! resonance chart in steady pumping), or the vertices and Latin-hypercube points of a box
//! of parameter scale factors (`--param-interval`). Point i is a pure function of the case
//! and i, so `--shard K/N` computes its share and writes a part file, and `boomsim envelope
//! merge` puts the parts back together into the same results as one process.
//!
//! Modules: [`poses`] (ranges, Latin hypercube, grid, pose files, geometry), [`evaluate`]
//! (one point with the libraries), [`results`] (rows, CSV, worst points), this module (the
//! command: points, computing, part files, merging, the results directory).

pub mod evaluate;
pub mod over_box;
pub mod poses;
pub mod results;

use crate::error::{file_error, Error, Result};
use crate::naming::component_settings;
use crate::naming::{BOOM, PF};
use crate::shard::{self, Rows, Shard};
use crate::study::{box_points, ParamInterval};
use crate::sweep::SweepSpec;
use cosim::fmu_cache::FmuCache;
use cosim::outdir::ResultDir;
use cosim::settings::Setting;
use cosim::system::open_system;
use evaluate::{Case, Point};
use poses::Ranges;
use rayon::prelude::*;
use std::path::{Path, PathBuf};

/// Marker of an envelope results directory.
pub const MARKER: &str = ".boomsim-envelope";
/// Marker of a directory of part files.
pub const PARTS_MARKER: &str = ".boomsim-envelope-parts";
/// Most points a run may have.
pub const MAX_POINTS: usize = 100_000_000;

/// `boomsim envelope`: a run, or `merge`.
#[derive(Debug, Clone, clap::Args)]
#[command(args_conflicts_with_subcommands = true)]
pub struct EnvelopeArgs {
    /// Merge the part files of a sharded run.
    #[command(subcommand)]
    pub merge: Option<MergeCommand>,
    /// The run.
    #[command(flatten)]
    pub run: RunArgs,
}

/// `boomsim envelope merge PARTS... --out DIR`.
#[derive(Debug, Clone, clap::Subcommand)]
pub enum MergeCommand {
    /// Checks that the parts belong to one run (same case, every index once) and writes the
    /// results, the same as one process would.
    Merge {
        /// Directories of part files (or part files).
        #[arg(required = true)]
        parts: Vec<PathBuf>,
        /// Results directory (written atomically).
        #[arg(long)]
        out: PathBuf,
        /// Replace DIR even if it is not a previous envelope.
        #[arg(long)]
        force: bool,
    },
}

/// The arguments of a run.
#[derive(Debug, Clone, clap::Args)]
pub struct RunArgs {
    /// The system whose `boom` and `pf` parameters apply (default: the shipped one).
    pub system: Option<PathBuf>,
    /// A boom file (docs/boom-file.md): that truck's packaged system instead of SYSTEM; the
    /// default working ranges are its joints' ranges.
    #[arg(long)]
    pub boom: Option<PathBuf>,
    /// Number of poses of the Latin hypercube (the default mode).
    #[arg(long)]
    pub poses: Option<usize>,
    /// A grid of K values per joint (K^N poses, N the boom's sections) instead of the Latin hypercube.
    #[arg(long)]
    pub grid: Option<usize>,
    /// Poses from a CSV file with columns q2..q(N+1) (deg).
    #[arg(long)]
    pub pose_file: Option<PathBuf>,
    /// A one-parameter sweep at the default pose, component.variable=A..B:N.
    #[arg(long)]
    pub sweep: Option<String>,
    /// Scale intervals component.variable=lo..hi (repeatable): the box's vertices and
    /// --lhs Latin-hypercube points at the default pose.
    #[arg(long = "param-interval")]
    pub param_intervals: Vec<String>,
    /// Latin-hypercube points beside the box's vertices.
    #[arg(long, default_value_t = 4)]
    pub lhs: usize,
    /// Working ranges j=lo..hi (deg, joints 2..N+1), comma-separated, over the defaults: the
    /// Boom's joint ranges (pose_lower, pose_upper), which they must lie within.
    #[arg(long)]
    pub ranges: Option<String>,
    /// Seed of the Latin hypercubes.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Threads (default: all cores; given twice, the last one counts).
    #[arg(long, overrides_with = "jobs")]
    pub jobs: Option<usize>,
    /// This process's shard K/N (else SLURM_ARRAY_TASK_ID or JOB_COMPLETION_INDEX).
    #[arg(long)]
    pub shard: Option<String>,
    /// Number of shards for a scheduler index without a count (JOB_COMPLETION_INDEX).
    #[arg(long)]
    pub shards: Option<usize>,
    /// Parameter setting component.variable=value (repeatable).
    #[arg(long = "param")]
    pub params: Vec<String>,
    /// A parameter set of the system or a .ssv file (repeatable).
    #[arg(long = "param-set")]
    pub param_sets: Vec<String>,
    /// Height of joint 2 above the ground plane of the turret base (m; default: the
    /// PipelineForce's inlet_rise, the height of joint 2 above the pump outlet).
    #[arg(long)]
    pub base_height: Option<f64>,
    /// Largest communication step (s): a stroke is split into equal steps no longer.
    #[arg(long, default_value_t = 0.01)]
    pub step: f64,
    /// Also the start-up from rest for every point over this many seconds (0: only for the
    /// default pose, over 60 s).
    #[arg(long, default_value_t = 0.0)]
    pub startup: f64,
    /// Points in worst.md.
    #[arg(long, default_value_t = 10)]
    pub worst: usize,
    /// Also the tip's per-stroke bound in steady pumping at every point, with these
    /// PipelineForce ranges varying from stroke to stroke (as `boomsim study --per-stroke`:
    /// changeover_time,flow_stall, optionally density); `none` (the default) leaves its
    /// columns empty.
    #[arg(long, value_name = "NAMES")]
    pub per_stroke: Option<String>,
    /// Also the tip's steady bound and the largest rotation bound over the Boom's
    /// structure ranges (`stiffness_scale_lower`/`_upper`, `k_scale_*`, `damping_scale_*`,
    /// `line_density_*`) at every point: the largest found by the study's search, not a
    /// proof (columns `box_*`).
    #[arg(long)]
    pub structure: bool,
    /// Replace DIR even if it is not a previous envelope.
    #[arg(long)]
    pub force: bool,
    /// Results directory; with a shard, the directory of part files.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

impl RunArgs {
    /// The arguments of a steady-state sweep `sweep` (component.variable=A..B:N) at the
    /// default pose, otherwise the defaults (the study's resonance chart).
    pub fn for_sweep(sweep: &str) -> RunArgs {
        RunArgs {
            sweep: Some(sweep.to_string()),
            ..RunArgs::defaults()
        }
    }

    /// The command line's defaults (no points chosen: a Latin hypercube of poses), for a
    /// caller that builds a run from a system it has opened (the study).
    pub fn defaults() -> RunArgs {
        RunArgs {
            system: None,
            boom: None,
            poses: None,
            grid: None,
            pose_file: None,
            sweep: None,
            param_intervals: vec![],
            lhs: 4,
            ranges: None,
            seed: 1,
            jobs: None,
            shard: None,
            shards: None,
            params: vec![],
            param_sets: vec![],
            base_height: None,
            step: 0.01,
            startup: 0.0,
            worst: 10,
            per_stroke: None,
            structure: false,
            force: false,
            out: None,
        }
    }
}

/// The points of a sweep's rows, for its chart: (value, tip half-width, midpoint, bound,
/// largest rod half-width, validity) of every computed point.
pub fn sweep_points(parsed: &[results::Parsed]) -> Vec<crate::sweep::SweepPoint> {
    parsed
        .iter()
        .filter(|p| p.status == "ok")
        .map(|p| crate::sweep::SweepPoint {
            value: p.labels[0],
            per_stroke_tip: [
                p.get("per_stroke_tip_lower_m"),
                p.get("per_stroke_tip_upper_m"),
            ],
            tip_half_width: p.get("tip_half_width_m"),
            tip_mid_amplitude: p.get("tip_mid_amplitude_m"),
            tip_bound: p.get("tip_bound_m"),
            physical_tip_half_width: p.get("physical_tip_half_width_m"),
            physical_tip_bound: p.get("physical_tip_bound_m"),
            rod_half_width: (2..=p.pose.len() + 1)
                .map(|j| p.get(&format!("half_width_theta{j}_deg")))
                .fold(0.0, f64::max),
            valid: p.valid,
            box_tip_bound: p.get("box_tip_bound_m"),
            box_max_rotation: p.get("box_max_rotation_deg"),
            near_harmonic: 0,
        })
        .collect()
}

/// How the points are made.
#[derive(Debug, Clone)]
enum Points {
    Hypercube {
        count: usize,
        ranges: Ranges,
    },
    Grid {
        per_joint: usize,
        ranges: Ranges,
    },
    File(Vec<Vec<f64>>),
    Sweep(SweepSpec),
    Box {
        intervals: Vec<ParamInterval>,
        factors: Vec<Vec<f64>>,
    },
}

/// A run: the case, the points, and what describes them.
pub struct Run {
    case: Case,
    points: Points,
    seed: u64,
    /// The system's pose q2..q(N+1) (deg).
    default_pose: Vec<f64>,
    /// Lengths of sections 2..N+1 (m), for the reach diagram's boom.
    section_lengths: Vec<f64>,
    stroke_period: f64,
    worst: usize,
    description: String,
    fingerprint_text: String,
}

impl Run {
    /// The default pose (the system's), no other settings.
    pub fn default_point(&self) -> Point {
        Point {
            pose: self.default_pose.clone(),
            settings: vec![],
        }
    }

    /// The swept parameter, for a sweep.
    pub fn sweep(&self) -> Option<&SweepSpec> {
        match &self.points {
            Points::Sweep(s) => Some(s),
            _ => None,
        }
    }

    /// The parameter intervals, for a parameter box.
    pub fn intervals(&self) -> &[ParamInterval] {
        match &self.points {
            Points::Box { intervals, .. } => intervals,
            _ => &[],
        }
    }

    /// Number of points.
    pub fn total(&self) -> usize {
        match &self.points {
            Points::Hypercube { count, .. } => *count,
            Points::Grid { per_joint, .. } => per_joint.pow(self.default_pose.len() as u32),
            Points::File(p) => p.len(),
            Points::Sweep(s) => s.count,
            Points::Box { factors, .. } => factors.len(),
        }
    }

    /// The label columns of the rows.
    fn labels(&self) -> Vec<String> {
        match &self.points {
            Points::Sweep(s) => vec![format!("{}.{}", s.component, s.variable)],
            Points::Box { intervals, .. } => intervals
                .iter()
                .map(|i| format!("{}.{}_factor", i.component, i.name))
                .collect(),
            _ => vec![],
        }
    }

    /// The case every point shares.
    pub fn case(&self) -> &Case {
        &self.case
    }

    /// Point i and its label values.
    pub fn point(&self, i: usize) -> (Point, Vec<f64>) {
        let pose = |q: Vec<f64>| Point {
            pose: q,
            settings: vec![],
        };
        match &self.points {
            Points::Hypercube { count, ranges } => (
                pose(poses::latin_hypercube(self.seed, *count, i, ranges)),
                vec![],
            ),
            Points::Grid { per_joint, ranges } => {
                (pose(poses::grid(*per_joint, i, ranges)), vec![])
            }
            Points::File(list) => (pose(list[i].clone()), vec![]),
            Points::Sweep(s) => {
                let x = s.value(i);
                (
                    Point {
                        pose: self.default_pose.clone(),
                        settings: vec![Setting::new(
                            s.component.clone(),
                            s.variable.clone(),
                            format!("{x:?}"),
                        )],
                    },
                    vec![x],
                )
            }
            Points::Box { intervals, factors } => (
                Point {
                    pose: self.default_pose.clone(),
                    settings: scaled(&self.case, intervals, &factors[i]),
                },
                factors[i].clone(),
            ),
        }
    }

    /// The default pose with a 60 s start-up from rest, as a row (index 0): what the
    /// envelope's report compares the steady state with (every shard computes the same).
    pub fn default_point_row(&self) -> Result<String> {
        let default = self.default_point();
        let startup_case = Case {
            startup: 60.0,
            ..self.case.clone()
        };
        let d = over_box::evaluate(&startup_case, &default, true)?;
        Ok(results::row(0, &[], &self.default_pose, &d))
    }

    /// The rows of the indices `owned` (in index order), computed on `jobs` threads.
    pub fn compute(&self, owned: Vec<usize>, jobs: usize) -> Result<Rows> {
        let pool = crate::error::thread_pool(jobs)?;
        let started = std::time::Instant::now();
        let with_startup = self.case.startup > 0.0;
        let rows: Vec<(usize, String)> = pool.install(|| {
            owned
                .par_iter()
                .map(|&i| {
                    cosim::interrupt::check()?;
                    let (point, labels) = self.point(i);
                    let r = over_box::evaluate(&self.case, &point, with_startup)
                        .map_err(|e| Error::run(format!("point {i}"), e))?;
                    Ok((i, results::row(i, &labels, &point.pose, &r)))
                })
                .collect::<Result<_>>()
        })?;
        Ok(Rows {
            case: shard::fingerprint(&self.fingerprint_text),
            total: self.total(),
            header: results::header(&self.labels(), self.default_pose.len()),
            meta: vec![
                ("description".into(), self.description.clone()),
                ("default_pose".into(), join(&self.default_pose)),
                ("section_lengths".into(), join(&self.section_lengths)),
                ("base_height".into(), format!("{:?}", self.case.base_height)),
                ("stroke_period".into(), format!("{:?}", self.stroke_period)),
                ("worst".into(), self.worst.to_string()),
                (
                    "sweep".into(),
                    match &self.points {
                        Points::Sweep(sw) => format!(
                            "{}.{}={:?}..{:?}:{}",
                            sw.component, sw.variable, sw.from, sw.to, sw.count
                        ),
                        _ => String::new(),
                    },
                ),
            ],
            rows: rows.into_iter().collect(),
            seconds: started.elapsed().as_secs_f64(),
        })
    }
}

/// `component.variable` settings scaling every interval parameter by its factor (the base
/// value: the case's last setting of it).
fn scaled(case: &Case, intervals: &[ParamInterval], factors: &[f64]) -> Vec<Setting> {
    let mut out = Vec::new();
    for (iv, f) in intervals.iter().zip(factors) {
        let base = case.settings_of(&iv.component);
        let mut names: Vec<&String> = base
            .iter()
            .map(|(n, _)| n)
            .filter(|n| iv.covers(n))
            .collect();
        names.sort();
        names.dedup();
        for n in names {
            let x: f64 = base
                .iter()
                .rev()
                .find(|(m, _)| m == n)
                .and_then(|(_, v)| v.trim().parse().ok())
                .unwrap_or(f64::NAN);
            out.push(Setting::new(
                iv.component.clone(),
                n.clone(),
                format!("{:?}", x * f),
            ));
        }
    }
    out
}

/// `values` as `a;b;…` (shortest round-trip form), as the run's meta lines hold them.
fn join(values: &[f64]) -> String {
    values
        .iter()
        .map(|x| format!("{x:?}"))
        .collect::<Vec<_>>()
        .join(";")
}

/// Builds the run from the arguments.
pub fn build(args: &RunArgs) -> Result<Run> {
    let (system, truck) = crate::package_cmd::system_of(args.system.clone(), args.boom.as_deref())?;
    let opened = open_system(&system)?;
    let overrides = cosim::system::overrides(&opened, &args.param_sets, &args.params)?;
    let mut cache = FmuCache::default();
    cache.preload(&opened.spec)?;
    let name = match &truck {
        // the truck's name, not its file's path: shards given the same truck by another
        // path still merge (its values are in the case's settings)
        Some(t) => t.name(),
        None => system
            .file_name()
            .and_then(|n| n.to_str())
            .unwrap_or("?")
            .to_string(),
    };
    build_from(&opened.spec, &cache, &overrides, args, &name)
}

/// How the study's messages name its system.
pub const STUDY_SYSTEM: &str = "the study's system";

/// The study's steady-pumping run: its system at the default pose with the default
/// arguments ([`build_from`], named [`STUDY_SYSTEM`]).
pub fn study_default_run(
    spec: &cosim::ssp::SystemSpec,
    cache: &FmuCache,
    overrides: &[Setting],
) -> Result<Run> {
    build_from(spec, cache, overrides, &RunArgs::defaults(), STUDY_SYSTEM)
}

/// Builds the run for an opened system whose FMUs `cache` holds, with the settings
/// `overrides` (those of `args.params` and `args.param_sets` already resolved): the two
/// components' settings and models, the arguments checked, the points, the case and its
/// description.
pub fn build_from(
    spec: &cosim::ssp::SystemSpec,
    cache: &FmuCache,
    overrides: &[Setting],
    args: &RunArgs,
    system_name: &str,
) -> Result<Run> {
    let boom = component_settings(spec, cache, BOOM, overrides)?;
    let pf = component_settings(spec, cache, PF, overrides)?;
    let named = |s: &Vec<(String, String)>| model_params::Named(s.clone());
    let boom_params = boom_model::params::BoomParams::from_parameters(&named(&boom))
        .map_err(|e| Error::parameters(BOOM, e))?;
    let pf_params = pipeline_force_model::params::PipelineParams::from_parameters(&named(&pf))
        .map_err(|e| Error::parameters(PF, e))?;
    let base_height = checked_base_height(args, &pf_params)?;
    let sections = boom_params.sections();
    let boom_ranges = Ranges::of_boom(&named(&boom), sections)?;
    let ranges = Ranges::parse(args.ranges.as_deref(), &boom_ranges)?;
    let points = points_of(args, &ranges, &boom_ranges, &boom, &pf)?;
    let default_pose: Vec<f64> = boom_params.pose[1..]
        .iter()
        .map(|q| q.to_degrees())
        .collect();
    let per_stroke =
        crate::per_stroke::Varying::parse(args.per_stroke.as_deref().unwrap_or("none"))?;
    let structure = if args.structure {
        Some(crate::structure_box::structure_box_of(&boom, &pf)?)
    } else {
        None
    };
    let case = Case {
        boom,
        pf,
        step: args.step,
        base_height,
        // the study's own points are at its pose, wherever it is: its report says where
        skip_below_ground: system_name != STUDY_SYSTEM,
        startup: args.startup,
        per_stroke,
        structure,
    };
    let description = description(args, &case, &points, system_name);
    // what the shards must agree on: the description and every setting of both components
    let fingerprint_text = format!("{description}; boom {:?}; pf {:?}", case.boom, case.pf);
    Ok(Run {
        case,
        points,
        seed: args.seed,
        default_pose,
        section_lengths: boom_params.length[1..].to_vec(),
        stroke_period: pf_params.pump.stroke_period,
        worst: args.worst,
        description,
        fingerprint_text,
    })
}

/// Checks the step and the start-up; the base height (the argument's, else the pipe's inlet
/// rise), checked.
fn checked_base_height(
    args: &RunArgs,
    pf_params: &pipeline_force_model::params::PipelineParams,
) -> Result<f64> {
    if !(args.step > 0.0 && args.step.is_finite()) {
        return Err(Error::Input(format!(
            "--step {}: must be positive",
            args.step
        )));
    }
    let base_height = args.base_height.unwrap_or(pf_params.pipe.inlet_rise);
    if !(base_height >= 0.0 && base_height.is_finite()) {
        return Err(Error::Input(format!(
            "--base-height {base_height}: must not be negative"
        )));
    }
    if !(args.startup >= 0.0 && args.startup.is_finite()) {
        return Err(Error::Input(format!(
            "--startup {}: must not be negative",
            args.startup
        )));
    }
    Ok(base_height)
}

/// The run's points as the arguments choose them (one of --poses, --grid, --pose-file,
/// --sweep and --param-interval; 2000 poses of the hypercube if none), checked.
fn points_of(
    args: &RunArgs,
    ranges: &Ranges,
    boom_ranges: &Ranges,
    boom: &[(String, String)],
    pf: &[(String, String)],
) -> Result<Points> {
    let modes = [
        args.poses.is_some(),
        args.grid.is_some(),
        args.pose_file.is_some(),
        args.sweep.is_some(),
        !args.param_intervals.is_empty(),
    ];
    if modes.iter().filter(|m| **m).count() > 1 {
        return Err(Error::Input(
            "choose one of --poses, --grid, --pose-file, --sweep, --param-interval".into(),
        ));
    }
    Ok(if let Some(k) = args.grid {
        let joints = ranges.0.len();
        if k == 0 || (k as f64).powi(joints as i32) > MAX_POINTS as f64 {
            let most = (1..)
                .take_while(|k: &usize| (*k as f64).powi(joints as i32) <= MAX_POINTS as f64)
                .last()
                .unwrap_or(1);
            return Err(Error::Input(format!(
                "--grid {k}: choose 1 to {most} values per joint (K^{joints} poses for the boom's {joints} joints, at most {MAX_POINTS})"
            )));
        }
        Points::Grid {
            per_joint: k,
            ranges: ranges.clone(),
        }
    } else if let Some(f) = &args.pose_file {
        Points::File(poses::read_pose_file(f, boom_ranges)?)
    } else if let Some(s) = &args.sweep {
        Points::Sweep(SweepSpec::parse(s)?)
    } else if !args.param_intervals.is_empty() {
        let intervals = checked_intervals(args, boom, pf)?;
        let factors = box_points(&intervals, args.lhs, args.seed);
        Points::Box { intervals, factors }
    } else {
        let count = args.poses.unwrap_or(2000);
        if count == 0 || count > MAX_POINTS {
            return Err(Error::Input(format!(
                "--poses {count}: choose between 1 and {MAX_POINTS}"
            )));
        }
        Points::Hypercube {
            count,
            ranges: ranges.clone(),
        }
    })
}

/// The --param-interval intervals, checked: at most 10, each on a real parameter of boom or pf
/// (`boom` and `pf`: their settings).
fn checked_intervals(
    args: &RunArgs,
    boom: &[(String, String)],
    pf: &[(String, String)],
) -> Result<Vec<ParamInterval>> {
    let intervals: Vec<ParamInterval> = args
        .param_intervals
        .iter()
        .map(|p| ParamInterval::parse(p))
        .collect::<Result<_>>()?;
    if intervals.len() > 10 {
        return Err(Error::Input(format!(
            "{} parameter intervals: at most 10 (2^10 vertices)",
            intervals.len()
        )));
    }
    for iv in &intervals {
        let base = match iv.component.as_str() {
            BOOM => boom,
            PF => pf,
            c => {
                return Err(Error::Input(format!(
                    "--param-interval {c}.{}: unknown component {c:?} (boom or pf)",
                    iv.name
                )))
            }
        };
        if !base.iter().any(|(n, _)| iv.covers(n)) {
            return Err(Error::Input(format!(
                "--param-interval {}.{}: no such parameter",
                iv.component, iv.name
            )));
        }
        // a scale factor applies to real numbers only
        let not_real = base
            .iter()
            .find(|(n, v)| iv.covers(n) && !v.trim().parse::<f64>().is_ok_and(f64::is_finite));
        if let Some((n, v)) = not_real {
            return Err(Error::Input(format!(
                "--param-interval {}.{}: {n} = {v:?} is not a real number to scale",
                iv.component, iv.name
            )));
        }
    }
    Ok(intervals)
}

/// How the run's points were chosen, for its description.
fn points_text(args: &RunArgs, points: &Points) -> String {
    match points {
        Points::Hypercube { count, ranges } => format!("latin hypercube of {count} poses, seed {}, ranges {}", args.seed, ranges.describe()),
        Points::Grid { per_joint, ranges } => format!("grid of {per_joint} values per joint, ranges {}", ranges.describe()),
        Points::File(p) => format!("{} poses from {}: {}", p.len(), args.pose_file.as_ref().map(|f| f.display().to_string()).unwrap_or_default(), shard::fingerprint(&format!("{p:?}"))),
        Points::Sweep(s) => format!("sweep of {}.{} from {:?} to {:?} in {} values at the default pose", s.component, s.variable, s.from, s.to, s.count),
        Points::Box { intervals, factors } => format!(
            "{} points of the box {} (vertices and {} Latin-hypercube points, seed {}) at the default pose",
            factors.len(),
            intervals.iter().map(|i| format!("{}.{} in [{}, {}]", i.component, i.name, i.lower, i.upper)).collect::<Vec<_>>().join(", "),
            args.lhs,
            args.seed
        ),
    }
}

/// The run's description: the points, the step, base height, start-up, per-stroke bound,
/// the system and the settings given.
fn description(args: &RunArgs, case: &Case, points: &Points, system_name: &str) -> String {
    let mode = points_text(args, points);
    let given: Vec<String> = args
        .param_sets
        .iter()
        .map(|s| format!("--param-set {s}"))
        .chain(args.params.iter().map(|p| format!("--param {p}")))
        .collect();
    format!(
        "{mode}; communication step at most {:?} s; base height {:?} m; start-up {:?} s; per-stroke bound {}{}; system {}{}",
        case.step,
        case.base_height,
        case.startup,
        case.per_stroke.map_or("off", |v| v.names()),
        match &case.structure {
            Some(b) => format!(
                "; over the structure box {}",
                crate::structure_box::describe_box(b)
            ),
            None => String::new(),
        },
        system_name,
        if given.is_empty() { String::new() } else { format!(", {}", given.join(" ")) }
    )
}

/// What a run or a merge reports back.
#[derive(Debug)]
pub struct Outcome {
    /// One line for the terminal.
    pub summary: String,
}

/// `boomsim envelope` on the command line: Ctrl-C stops between points and writes nothing;
/// prints the summary.
pub fn from_command_line(args: &EnvelopeArgs) -> Result<()> {
    crate::terminal::catch_ctrl_c()?;
    println!("{}", execute(args)?.summary);
    Ok(())
}

/// Runs `boomsim envelope` (a run or a merge).
pub fn execute(args: &EnvelopeArgs) -> Result<Outcome> {
    crate::provenance::source_date()?;
    if let Some(MergeCommand::Merge { parts, out, force }) = &args.merge {
        let dir = ResultDir::open(out, MARKER, "envelope", *force)?;
        let rows = shard::merge(&shard::part_files(parts)?)?;
        return write_results(dir, &rows, out, "merged");
    }
    let a = &args.run;
    let out = a
        .out
        .clone()
        .ok_or_else(|| Error::Input("--out DIR is required".into()))?;
    let explicit = a.shard.as_deref().map(Shard::parse).transpose()?;
    let shard = Shard::resolve(explicit, a.shards)?;
    // check the output before the work
    let dir = match shard {
        Some(_) => None,
        None => Some(ResultDir::open(&out, MARKER, "envelope", a.force)?),
    };
    if let Some(s) = shard {
        prepare_parts_dir(&out, s)?;
    }
    let run = build(a)?;
    let jobs = a.jobs.unwrap_or_else(crate::study::default_jobs);
    if jobs == 0 {
        return Err(Error::Input("--jobs 0: at least one job is needed".into()));
    }
    let total = run.total();
    let owned: Vec<usize> = (0..total)
        .filter(|i| shard.is_none_or(|s| s.owns(*i)))
        .collect();
    let mut rows = run.compute(owned, jobs)?;
    rows.meta
        .push(("default_point".into(), run.default_point_row()?));
    match (shard, dir) {
        (Some(s), _) => {
            let path = out.join(s.file_name());
            cosim::output::write_atomically(&path, shard::part_text(&rows, s).as_bytes())?;
            Ok(Outcome {
                summary: format!(
                    "Envelope shard {}/{}: {} of {} points in {:.2} s, written to {}. Merge the parts with `boomsim envelope merge {} --out DIR`.",
                    s.index,
                    s.count,
                    rows.rows.len(),
                    total,
                    rows.seconds,
                    path.display(),
                    out.display()
                ),
            })
        }
        (None, Some(dir)) => write_results(dir, &rows, &out, "one process"),
        (None, None) => unreachable!("a results directory is opened without a shard"),
    }
}

/// The parts directory of a shard: created if missing; an existing one must be a parts
/// directory (its marker) or empty.
fn prepare_parts_dir(dir: &Path, shard: Shard) -> Result<()> {
    if dir.exists() {
        if !dir.is_dir() {
            return Err(file_error(dir, "exists and is not a directory"));
        }
        let empty = std::fs::read_dir(dir)
            .map(|mut d| d.next().is_none())
            .unwrap_or(false);
        if !empty && !dir.join(PARTS_MARKER).exists() {
            return Err(file_error(
                dir,
                "exists and is not a directory of envelope parts: choose another --out for the shards",
            ));
        }
    } else {
        std::fs::create_dir_all(dir).map_err(|e| file_error(dir, format!("cannot create: {e}")))?;
    }
    let marker = dir.join(PARTS_MARKER);
    if !marker.exists() {
        cosim::output::write_atomically(&marker, b"part files of boomsim envelope\n")?;
    }
    let stale = dir.join(shard.file_name());
    if stale.exists() {
        std::fs::remove_file(&stale)
            .map_err(|e| file_error(&stale, format!("cannot replace: {e}")))?;
    }
    Ok(())
}

/// Writes `envelope.csv`, `worst.md`, the reach diagram and the report from the rows: the
/// rows parsed and the run's facts read from them, the tables, the figure, the report.
fn write_results(dir: ResultDir, rows: &Rows, out: &Path, how: &str) -> Result<Outcome> {
    let parsed = results::parse(rows)?;
    let meta = RunMeta::of(rows)?;
    let worst = results::worst_md(&parsed, &meta.labels, meta.count, 1.0 / meta.stroke_period);
    dir.write("envelope.csv", &results::csv(rows))?;
    dir.write("worst.md", &worst)?;
    let default_row = default_point(rows)?;
    let (stem, figure, caption) = figure_of(rows, &parsed, &meta, default_row.as_ref())?;
    figure.write_to(&dir, stem)?;
    let report = report_md(
        rows,
        &parsed,
        how,
        default_row.as_ref(),
        &crate::provenance::boom_subject(&meta.section_lengths),
        &format!("![{caption}]({stem}.svg)"),
    );
    dir.write("report.md", &report)?;
    dir.write(
        "report.html",
        &crate::html::report_html(&report, |_| Ok(figure.svg.clone()))?,
    )?;
    dir.finish()?;
    Ok(Outcome {
        summary: summary_line(&parsed, rows, how, out),
    })
}

/// What the run's meta lines say: the output columns' labels, the stroke period (s), the
/// base height (m), the default pose (deg) and section lengths (m), and how many worst
/// points to list.
struct RunMeta {
    labels: Vec<String>,
    stroke_period: f64,
    base_height: f64,
    default_pose: Vec<f64>,
    section_lengths: Vec<f64>,
    count: usize,
}

impl RunMeta {
    /// The meta lines of `rows`; an error names a list that is not one number per joint.
    fn of(rows: &Rows) -> Result<RunMeta> {
        let labels: Vec<String> = rows
            .header
            .split(',')
            .skip(2)
            .take_while(|h| *h != "q2_deg")
            .map(String::from)
            .collect();
        let stroke_period: f64 = rows
            .meta("stroke_period")
            .and_then(|x| x.parse().ok())
            .unwrap_or(f64::NAN);
        let base_height: f64 = rows
            .meta("base_height")
            .and_then(|x| x.parse().ok())
            .unwrap_or(0.0);
        let joints = joints_of(rows);
        let numbers = |key: &str| -> Result<Vec<f64>> {
            let text = rows.meta(key).unwrap_or("");
            let values: Vec<f64> = text.split(';').filter_map(|x| x.parse().ok()).collect();
            if values.len() != joints || !crate::boom_file::SECTIONS.contains(&joints) {
                return Err(Error::Input(format!(
                    "the run's {key} {text:?} is not {joints} numbers, one per pose column (parts of an older boomsim?)"
                )));
            }
            Ok(values)
        };
        let default_pose = numbers("default_pose")?;
        let section_lengths = numbers("section_lengths")?;
        let count: usize = rows
            .meta("worst")
            .and_then(|x| x.parse().ok())
            .unwrap_or(10);
        Ok(RunMeta {
            labels,
            stroke_period,
            base_height,
            default_pose,
            section_lengths,
            count,
        })
    }
}

/// The number of joints of the run's poses: its pose columns q2_deg, q3_deg, ….
fn joints_of(rows: &Rows) -> usize {
    rows.header
        .split(',')
        .filter(|h| h.starts_with('q') && h.ends_with("_deg"))
        .count()
}

/// The default point's row of the run (its meta line), parsed (None without one).
fn default_point(rows: &Rows) -> Result<Option<results::Parsed>> {
    rows.meta("default_point")
        .map(|line| Rows {
            rows: [(0, line.to_string())].into_iter().collect(),
            header: results::header(&[], joints_of(rows)),
            ..rows.clone()
        })
        .map(|r| results::parse(&r))
        .transpose()
        .map(|row| row.and_then(|mut v| v.pop()))
}

/// The run's figure: the resonance chart for a sweep at the default pose, else the reach
/// diagram; (file stem, figure, caption).
fn figure_of(
    rows: &Rows,
    parsed: &[results::Parsed],
    meta: &RunMeta,
    default_row: Option<&results::Parsed>,
) -> Result<(&'static str, crate::plot::Figure, &'static str)> {
    Ok(match rows.meta("sweep").filter(|s| !s.is_empty()) {
        // a sweep at the default pose: the resonance chart in steady pumping
        Some(text) => {
            let sweep = SweepSpec::parse(text)?;
            let points = sweep_points(parsed);
            let f1 = default_row
                .map(|d| d.get("f1_Hz"))
                .unwrap_or(f64::NAN);
            (
                "sweep",
                crate::plot::sweep_figure(&sweep, &points, f1)?,
                "Resonance chart: the tip's steady-pumping swing at the default pose against the swept parameter, with the first mode marked.",
            )
        }
        None => (
            "reach_diagram",
            crate::plot::reach_diagram(
                parsed,
                meta.base_height,
                &meta.default_pose,
                &meta.section_lengths,
                default_row,
            )?,
            "Vibration reach diagram: the tip positions of the computed poses over reach and height, each cell coloured by the worst steady-pumping tip half-width there; the default pose's boom drawn, its tip marked.",
        ),
    })
}

/// The summary line: the points' counts, the largest steady tip bound and the time.
fn summary_line(parsed: &[results::Parsed], rows: &Rows, how: &str, out: &Path) -> String {
    let (tried, ok, below, refused, invalid) = results::counts(parsed);
    format!(
        "Envelope ({how}): {tried} points, {ok} computed, {below} below the ground plane, {refused} refused, {invalid} outside the linear range; largest steady tip bound {:.4} m{}; {:.2} s of computation. Results in {}.",
        parsed.iter().filter(|p| p.status == "ok").map(|p| p.get("tip_bound_m")).fold(0.0, f64::max),
        over_box_summary(parsed, rows.seconds),
        rows.seconds,
        out.display()
    )
}

/// The summary's part on the structure box (`--structure`), or nothing: the largest tip
/// bound and rotation bound over the box, the structures per point and the time per point.
fn over_box_summary(parsed: &[results::Parsed], seconds: f64) -> String {
    let ok: Vec<&results::Parsed> = parsed
        .iter()
        .filter(|p| p.status == "ok" && !p.get("box_tip_bound_m").is_nan())
        .collect();
    if ok.is_empty() {
        return String::new();
    }
    let largest = |name: &str| ok.iter().map(|p| p.get(name)).fold(0.0, f64::max);
    let structures: f64 = ok.iter().map(|p| p.get("box_evaluations")).sum();
    format!(
        " (over the structure box, the largest found by search, not a proof: {:.4} m, largest rotation bound {:.3} deg; {:.0} structures per point, {:.3} s of computation per point)",
        largest("box_tip_bound_m"),
        largest("box_max_rotation_deg"),
        structures / ok.len() as f64,
        seconds / ok.len() as f64
    )
}

/// The report text: the case and counts, the extremes over the computed points, the
/// figure, the start-up, the default pose, the method and the timings.
fn report_md(
    rows: &Rows,
    parsed: &[results::Parsed],
    how: &str,
    default: Option<&results::Parsed>,
    subject: &str,
    figure_line: &str,
) -> String {
    let computed: Vec<&results::Parsed> = parsed.iter().filter(|p| p.status == "ok").collect();
    let mut s = case_md(rows, parsed, how, subject);
    if !computed.is_empty() {
        s.push_str(&extremes_md(&computed));
    }
    s.push_str(figure_line);
    s.push_str("\n\n");
    s.push_str(&startup_md(&computed));
    s.push_str(&default_pose_md(default));
    s.push_str(&method_md());
    s.push_str(&timings_md(rows));
    s
}

/// The title, the written-by line, the case, how it was computed and the points' counts.
fn case_md(rows: &Rows, parsed: &[results::Parsed], how: &str, subject: &str) -> String {
    let (tried, ok, below, refused, invalid) = results::counts(parsed);
    format!(
        "# Envelope — steady pumping bounds over the working range\n\n{}\n\nCase: {}.\n\nComputed as: {how}; case fingerprint {}.\n\n## Counts\n\n| points tried | computed | below the ground plane (skipped) | refused (the boom cannot hold the pose) | outside the linear range (invalid) |\n|---|---|---|---|---|\n| {tried} | {ok} | {below} | {refused} | {invalid} |\n\n",
        crate::provenance::written_line(subject),
        rows.meta("description").unwrap_or("?"),
        rows.case
    )
}

/// The smallest and largest of the main quantities over the `computed` points.
fn extremes_md(computed: &[&results::Parsed]) -> String {
    let largest = |name: &str| {
        computed
            .iter()
            .map(|p| p.get(name))
            .fold(f64::NEG_INFINITY, f64::max)
    };
    let smallest = |name: &str| {
        computed
            .iter()
            .map(|p| p.get(name))
            .fold(f64::INFINITY, f64::min)
    };
    format!(
        "## Over the computed points\n\n| quantity | smallest | largest |\n|---|---|---|\n| tip bound, steady pumping (m) | {:.4} | {:.4} |\n| tip half-width (m) | {:.4} | {:.4} |\n| tip half-width, physical sources alone (no radius_floor) (m) | {:.4} | {:.4} |\n| tip midpoint amplitude (m) | {:.4} | {:.4} |\n| largest rotation bound (deg) | {:.4} | {:.4} |\n| first mode (Hz) | {:.4} | {:.4} |\n\n",
        smallest("tip_bound_m"), largest("tip_bound_m"),
        smallest("tip_half_width_m"), largest("tip_half_width_m"),
        smallest("physical_tip_half_width_m"), largest("physical_tip_half_width_m"),
        smallest("tip_mid_amplitude_m"), largest("tip_mid_amplitude_m"),
        smallest("max_rotation_deg"), largest("max_rotation_deg"),
        smallest("f1_Hz"), largest("f1_Hz"),
    )
}

/// The start-up from rest at the points it was computed for (nothing without any).
fn startup_md(computed: &[&results::Parsed]) -> String {
    let mut s = String::new();
    let with_startup: Vec<&&results::Parsed> = computed
        .iter()
        .filter(|p| p.get("startup_tip_bound_m").is_finite())
        .collect();
    if !with_startup.is_empty() {
        let larger = with_startup
            .iter()
            .filter(|p| p.get("startup_tip_bound_m") > p.get("tip_bound_m"))
            .count();
        s.push_str(&format!(
            "## The start-up from rest

Computed for {} points: at {larger} of them the start-up's tip bound exceeds the steady-pumping one (largest start-up bound {:.4} m){}.

",
            with_startup.len(),
            with_startup.iter().map(|p| p.get("startup_tip_bound_m")).fold(0.0, f64::max),
            if larger == 0 { "; steady pumping covers the start from rest there" } else { "; worst.md marks them" }
        ));
    }
    s
}

/// The default pose's results (or why it was not computed; nothing without it).
fn default_pose_md(default: Option<&results::Parsed>) -> String {
    let mut s = String::new();
    if let Some(d) = default.filter(|d| d.status != "ok") {
        s.push_str(&format!(
            "## The default pose\n\nq = {} deg: tip at {:.2} m reach, {:.2} m height; not computed: {}.\n\n",
            d.pose.iter().map(|q| format!("{q:.1}")).collect::<Vec<_>>().join(", "),
            d.get("reach_m"),
            d.get("height_m"),
            d.status.replace('_', " "),
        ));
    }
    if let Some(d) = default.filter(|d| d.status == "ok") {
        s.push_str(&format!(
            "## The default pose\n\nq = {} deg: tip at {:.2} m reach, {:.2} m height; first mode {:.4} Hz; steady pumping: tip half-width {:.4} m (the physical sources alone, without radius_floor: {:.4} m), midpoint amplitude {:.4} m, tip bound {:.4} m, largest rotation bound {:.4}°; start-up from rest over the first 60 s: tip bound {:.4} m ({}).\n\n",
            d.pose.iter().map(|q| format!("{q:.1}")).collect::<Vec<_>>().join(", "),
            d.get("reach_m"),
            d.get("height_m"),
            d.get("f1_Hz"),
            d.get("tip_half_width_m"),
            d.get("physical_tip_half_width_m"),
            d.get("tip_mid_amplitude_m"),
            d.get("tip_bound_m"),
            d.get("max_rotation_deg"),
            d.get("startup_tip_bound_m"),
            if d.get("startup_tip_bound_m") > d.get("tip_bound_m") { "larger than the steady state" } else { "below the steady state: steady pumping covers the start from rest" }
        ));
    }
    s
}

/// How every point is computed.
fn method_md() -> String {
    "## Method\n\nEvery point is computed with the Boom and PipelineForce libraries directly, the same code the two FMUs run (a test holds a handful of points equal to a co-simulation of the FMUs): the PipelineForce load over one pump stroke at the pose (directions fixed at the pose, the linear model about it), held over communication steps of the stroke split into equal steps; the periodic steady state of the bound recursion from the one-stroke map and its discrete Lyapunov equation (doubling), with the PipelineForce's allowance radius_floor and without it (the physical sources alone: its exact ranges), and of the midpoint; one stroke from it for the largest half-width and bound over the period (a test holds it equal to a long time-marched run to 1e-6). Poses where a pin or the tip is below the ground plane of the turret base are skipped; poses the boom cannot hold (K + K_g not positive definite) are refused. The start-up from rest is computed for every point only with `--startup T` (a time-marched run of T seconds, the column `startup_tip_bound_m`), and always for the default pose.\n\n".to_string()
}

/// The Timings section: the computation's time over the points.
fn timings_md(rows: &Rows) -> String {
    format!(
        "## Timings (this machine)\n\n{:.3} s of computation for {} points ({:.3} ms per point, summed over the shards and threads' wall time).\n",
        rows.seconds,
        rows.rows.len(),
        1e3 * rows.seconds / rows.rows.len().max(1) as f64
    )
}
