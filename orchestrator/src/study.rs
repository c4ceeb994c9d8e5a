//! The bounds study (core): one co-simulation with the Boom FMU's bounds on, N Monte Carlo
//! co-simulations with admissible samples (bounds off), and the checks that the bounds
//! contain every sample.
//!
//! Every sample is its own co-simulation with `pf.sample_seed = seed + index`, run on a
//! rayon pool of `jobs` threads from one import of each FMU; results are collected by sample
//! index, so they are bitwise identical for any number of jobs.
//!
//! Component names expected in the system: `boom` (the Boom FMU) and `pf` (PipelineForce).

use crate::error::{Error, Result};
use crate::naming::{Naming, BOUNDS_ENABLED, SAMPLE_ENABLED, SAMPLE_SEED};
use crate::naming::{BOOM, PF};
use cosim::fmu_cache::FmuCache;
use cosim::master::{self, Algorithm, RunOptions, Simulation};
use cosim::recording::SamplePlan;
use cosim::series::Series;
use cosim::settings::Setting;
use cosim::ssp::SystemSpec;
use rayon::prelude::*;
use std::sync::atomic::Ordering;

/// The default number of worker threads (`--jobs`): the machine's cores, 1 if unknown.
pub fn default_jobs() -> usize {
    std::thread::available_parallelism()
        .map(|n| n.get())
        .unwrap_or(1)
}

/// The outputs a study compares for a boom of `sections` sections: (bounded quantity,
/// unit), one per rod 1..N+1 (its rotation, then its end offset) and the tip.
pub fn quantities(sections: usize) -> Vec<(String, &'static str)> {
    let mut q = Vec::new();
    for i in 1..=sections + 1 {
        q.push((format!("theta[{i}]"), "deg"));
    }
    for i in 1..=sections + 1 {
        q.push((format!("offset[{i}]"), "m"));
    }
    q.push(("tip".to_string(), "m"));
    q
}

/// `boom.theta_lower[3]` for quantity `theta[3]` and kind `lower`.
pub fn column(quantity: &str, kind: &str) -> String {
    match quantity.split_once('[') {
        Some((base, rest)) => format!("boom.{base}_{kind}[{rest}"),
        None => format!("boom.{quantity}_{kind}"),
    }
}

/// What a study runs.
#[derive(Debug, Clone)]
pub struct StudyOptions {
    /// Number of Monte Carlo samples.
    pub samples: usize,
    /// Seed of sample 0 (sample s uses seed + s).
    pub seed: u64,
    /// Start, stop, step, algorithm.
    pub run: RunOptions,
    /// Threads for the Monte Carlo.
    pub jobs: usize,
    /// Extra `component.variable=value` settings for every run.
    pub overrides: Vec<Setting>,
    /// Share the warm-up up to this time (s) between the samples (FMU states).
    pub branch_at: Option<f64>,
    /// The boom's number of sections N (its quantities: [`quantities`]).
    pub sections: usize,
}

/// A simulation of `spec` with `overrides` and the plan that records `names`, both in the
/// study's names whatever FMI version the system's FMUs are ([`Naming`]).
fn simulation(
    spec: &SystemSpec,
    cache: &FmuCache,
    overrides: &[Setting],
    names: &[String],
) -> Result<(Simulation, SamplePlan)> {
    let naming = Naming::of(spec, cache)?;
    let sim = Simulation::from_loaded(spec, cache, &naming.settings(overrides)?)?;
    let plan = sim.plan_for(&naming.columns(names)?)?;
    Ok((sim, plan))
}

/// Runs one co-simulation and records `names` (study names: the series' headers).
pub fn run_once(
    spec: &SystemSpec,
    cache: &FmuCache,
    overrides: &[Setting],
    run: &RunOptions,
    names: &[String],
) -> Result<Series> {
    let (mut sim, plan) = simulation(spec, cache, overrides, names)?;
    let mut series = Series::new(names.to_vec());
    if let Some(end) = master::run(
        &mut sim,
        run,
        |t, sim| series.record(t, sim, &plan),
        |_, _| {},
    )? {
        return Err(end.into_error("the study").into());
    }
    Ok(series)
}

/// The bounds run's columns for a boom of `sections` sections: lower, mid, upper of every
/// quantity and the bend forces.
pub fn bounds_columns(sections: usize) -> Vec<String> {
    let mut c = Vec::new();
    for (q, _) in quantities(sections) {
        for kind in ["lower", "mid", "upper"] {
            c.push(column(&q, kind));
        }
    }
    for j in 2..=sections + 1 {
        c.push(format!("pf.F_mid[{j}]"));
        c.push(format!("pf.F_rad[{j}]"));
        c.push(format!("pf.dir_x[{j}]"));
        c.push(format!("pf.dir_z[{j}]"));
    }
    c.push("boom.valid".into());
    c
}

/// Whether the bounds run stayed in the linear model's range (the Boom's `valid` output).
#[derive(Debug, Clone, PartialEq)]
pub struct Validity {
    /// The Boom's validity_limit (deg).
    pub limit: f64,
    /// The largest |rotation bound| of rods 2..N+1 over the run (deg), and its rod.
    pub largest: (f64, usize),
    /// The first communication point where `valid` was false: (time, rod, rotation bound).
    pub first_exceeded: Option<(f64, usize, f64)>,
}

impl Validity {
    /// True when every rotation bound stayed within ±limit.
    pub fn passed(&self) -> bool {
        self.first_exceeded.is_none()
    }
}

/// The validity of the bounds run of a boom of `sections` sections for the Boom's
/// `validity_limit` (deg).
pub fn validity(bounds: &Series, limit: f64, sections: usize) -> Result<Validity> {
    let valid = bounds.col("boom.valid")?;
    let cols: Vec<(usize, usize)> = (2..=sections + 1)
        .map(|i| {
            Ok((
                bounds.col(&column(&format!("theta[{i}]"), "lower"))?,
                bounds.col(&column(&format!("theta[{i}]"), "upper"))?,
            ))
        })
        .collect::<Result<_>>()?;
    let mut largest = (0.0, 2);
    let mut first_exceeded = None;
    for (t, row) in bounds.times.iter().zip(&bounds.rows) {
        for (i, (lo, hi)) in cols.iter().enumerate() {
            let x = if row[*lo].abs() > row[*hi].abs() {
                row[*lo]
            } else {
                row[*hi]
            };
            if !(x.abs() <= largest.0) {
                largest = (x.abs(), i + 2);
            }
            if first_exceeded.is_none() && !(row[valid] > 0.5) && !(x.abs() <= limit) {
                first_exceeded = Some((*t, i + 2, x));
            }
        }
        if first_exceeded.is_none() && !(row[valid] > 0.5) {
            first_exceeded = Some((*t, largest.1, largest.0));
        }
    }
    Ok(Validity {
        limit,
        largest,
        first_exceeded,
    })
}

/// A sample run's columns for a boom of `sections` sections: the sample of every quantity
/// and the sample's norm.
pub fn sample_columns(sections: usize) -> Vec<String> {
    let mut c: Vec<String> = quantities(sections)
        .iter()
        .map(|(q, _)| column(q, "sample"))
        .collect();
    c.push("pf.sample_norm".into());
    c
}

/// Results of the bounds run and the Monte Carlo.
#[derive(Debug, Clone)]
pub struct StudyRuns {
    /// The bounds run.
    pub bounds: Series,
    /// One series per sample, in sample order.
    pub samples: Vec<Series>,
    /// Wall time of the bounds run (s).
    pub bounds_seconds: f64,
    /// Wall time of the whole Monte Carlo (s).
    pub monte_carlo_seconds: f64,
    /// The boom's number of sections N (its quantities: [`quantities`]).
    pub sections: usize,
}

/// Runs the bounds co-simulation and the Monte Carlo: the counts checked, the bounds run,
/// the seeds checked, then the samples, each run on its own or branched from a shared
/// warm-up.
pub fn run_study(
    spec: &SystemSpec,
    cache: &mut FmuCache,
    opts: &StudyOptions,
    progress: impl Fn(usize) + Sync,
) -> Result<StudyRuns> {
    check_counts(opts)?;
    cache.preload(spec)?;
    let t = std::time::Instant::now();
    let bounds = bounds_run(spec, cache, opts)?;
    let bounds_seconds = t.elapsed().as_secs_f64();
    cosim::interrupt::check()?;
    let pool = crate::error::thread_pool(opts.jobs)?;
    let cache: &FmuCache = cache;
    check_seeds(opts)?;
    let t = std::time::Instant::now();
    let monte_carlo = MonteCarlo {
        spec,
        cache,
        opts,
        pool: &pool,
        progress: &progress,
        done: std::sync::atomic::AtomicUsize::new(0),
    };
    let samples = match opts.branch_at {
        None => independent_samples(&monte_carlo)?,
        Some(tb) => branched_samples(&monte_carlo, tb)?,
    };
    Ok(StudyRuns {
        bounds,
        samples,
        bounds_seconds,
        monte_carlo_seconds: t.elapsed().as_secs_f64(),
        sections: opts.sections,
    })
}

/// Checks the number of samples and of jobs; the error names the option.
fn check_counts(opts: &StudyOptions) -> Result<()> {
    if opts.samples == 0 || opts.samples > 100_000 {
        return Err(Error::Input(format!(
            "--samples {}: choose between 1 and 100000",
            opts.samples
        )));
    }
    if opts.jobs == 0 {
        return Err(Error::Input("--jobs 0: at least one job is needed".into()));
    }
    Ok(())
}

/// The bounds run: the study's settings with the bounds on and no sample.
fn bounds_run(spec: &SystemSpec, cache: &FmuCache, opts: &StudyOptions) -> Result<Series> {
    let bound_overrides = deterministic_run(&opts.overrides, true);
    run_once(
        spec,
        cache,
        &bound_overrides,
        &opts.run,
        &bounds_columns(opts.sections),
    )
}

/// The settings of a deterministic run: `overrides` with the Boom's bounds on (`bounds`) or
/// off and the PipelineForce's sample off — a bounds run, or a plain run of the midpoint
/// load.
pub fn deterministic_run(overrides: &[Setting], bounds: bool) -> Vec<Setting> {
    let mut o = overrides.to_vec();
    o.push(Setting::new(BOOM, BOUNDS_ENABLED, bounds.to_string()));
    // the bounds do not depend on the sample; skip computing one
    o.push(Setting::new(PF, SAMPLE_ENABLED, "false"));
    o
}

/// Checks the seeds of the samples; the error names the option.
fn check_seeds(opts: &StudyOptions) -> Result<()> {
    if opts.seed == 0 {
        return Err(Error::Input(
            "--seed 0: seed 0 is the zero realisation; sample seeds start at 1".into(),
        ));
    }
    // sample s uses seed + s (0 is the zero realisation; seeds are FMI Integers)
    if opts
        .seed
        .checked_add(opts.samples as u64 - 1)
        .is_none_or(|last| last > i32::MAX as u64)
    {
        return Err(Error::Input(format!(
            "--seed {}: seed + samples - 1 must not exceed {} (sample seeds are FMI Integers)",
            opts.seed,
            i32::MAX
        )));
    }
    Ok(())
}

/// The seed of sample `s`: the study's seed + s.
fn seed_of(opts: &StudyOptions, s: usize) -> u64 {
    opts.seed + s as u64
}

/// The settings of the sample of `seed`: the study's, the bounds off, sampling on.
fn sample_overrides(opts: &StudyOptions, seed: u64) -> Vec<Setting> {
    sample_run(&opts.overrides, seed)
}

/// `overrides` for one Monte Carlo sample: the bounds off, the PipelineForce's sample of
/// `seed` on.
pub fn sample_run(overrides: &[Setting], seed: u64) -> Vec<Setting> {
    let mut o = overrides.to_vec();
    o.push(Setting::new(BOOM, BOUNDS_ENABLED, "false"));
    o.push(Setting::new(PF, SAMPLE_ENABLED, "true"));
    o.push(Setting::new(PF, SAMPLE_SEED, seed.to_string()));
    o
}

/// What the Monte Carlo's samples run with: the system, its FMUs, the study's options,
/// the threads, and the progress (`done`: the samples finished).
struct MonteCarlo<'a, P: Fn(usize) + Sync> {
    spec: &'a SystemSpec,
    cache: &'a FmuCache,
    opts: &'a StudyOptions,
    pool: &'a rayon::ThreadPool,
    progress: &'a P,
    done: std::sync::atomic::AtomicUsize,
}

impl<P: Fn(usize) + Sync> MonteCarlo<'_, P> {
    /// Counts one more sample finished and reports the count.
    fn finished_one(&self) {
        (self.progress)(self.done.fetch_add(1, Ordering::Relaxed) + 1);
    }
}

/// Every sample run on its own from the start, in sample order.
fn independent_samples<P: Fn(usize) + Sync>(mc: &MonteCarlo<P>) -> Result<Vec<Series>> {
    let (spec, cache, opts) = (mc.spec, mc.cache, mc.opts);
    mc.pool.install(|| {
        (0..opts.samples)
            .into_par_iter()
            .map(|s| {
                cosim::interrupt::check()?;
                let r = run_once(
                    spec,
                    cache,
                    &sample_overrides(opts, seed_of(opts, s)),
                    &opts.run,
                    &sample_columns(opts.sections),
                );
                mc.finished_one();
                r
            })
            .collect::<Result<Vec<Series>>>()
    })
}

/// The samples branched at `tb` (s): one warm-up per job, each serving a contiguous chunk
/// of samples; in sample order.
fn branched_samples<P: Fn(usize) + Sync>(mc: &MonteCarlo<P>, tb: f64) -> Result<Vec<Series>> {
    let (spec, cache, opts) = (mc.spec, mc.cache, mc.opts);
    let kb = branch_step(&opts.run, tb)?;
    // one warm-up per job, each serving a contiguous chunk of samples
    let chunk = opts.samples.div_ceil(opts.jobs);
    let chunks: Vec<std::ops::Range<usize>> = (0..opts.samples)
        .step_by(chunk)
        .map(|a| a..(a + chunk).min(opts.samples))
        .collect();
    let per_chunk: Vec<Vec<Series>> = mc.pool.install(|| {
        chunks
            .into_par_iter()
            .map(|range| {
                cosim::interrupt::check()?;
                let (mut sim, states, prefix, plan) = warm_up(
                    spec,
                    cache,
                    &sample_overrides(opts, 0),
                    &opts.run,
                    (kb, opts.sections),
                )?;
                let mut out = Vec::with_capacity(range.len());
                for s in range {
                    cosim::interrupt::check()?;
                    out.push(branch(
                        &mut sim,
                        &states,
                        (&prefix, &plan),
                        &opts.run,
                        kb,
                        seed_of(opts, s),
                    )?);
                    mc.finished_one();
                }
                sim.free_states(states)?;
                Ok(out)
            })
            .collect::<Result<Vec<Vec<Series>>>>()
    })?;
    Ok(per_chunk.into_iter().flatten().collect())
}

/// The grid index of the branch time; the error names the option.
fn branch_step(run: &RunOptions, tb: f64) -> Result<usize> {
    let n = master::step_count(run);
    let exact = (tb - run.start) / run.step;
    let k = exact.round();
    if (exact - k).abs() > 1e-9 * k.abs().max(1.0) {
        return Err(Error::Input(format!(
            "--branch-at {tb}: not a communication point (multiples of {} s from {} s)",
            run.step, run.start
        )));
    }
    if !(k >= 1.0 && (k as usize) < n) {
        return Err(Error::Input(format!(
            "--branch-at {tb}: must lie on the run, after the first and before the last communication step ({} .. {} s)",
            run.start + run.step,
            run.stop - run.step
        )));
    }
    Ok(k as usize)
}

/// A warm-up shared by the samples: the run with the zero realisation up to step `kb`, its
/// FMU states, its recorded rows and the plan that records them.
type WarmUp = (
    Simulation,
    Vec<cosim::instance::SavedState>,
    Series,
    SamplePlan,
);

fn warm_up(
    spec: &SystemSpec,
    cache: &FmuCache,
    overrides: &[Setting],
    run: &RunOptions,
    (kb, sections): (usize, usize),
) -> Result<WarmUp> {
    let names = sample_columns(sections);
    let (mut sim, plan) = simulation(spec, cache, overrides, &names)?;
    let mut prefix = Series::new(names);
    let mut record = |t: f64, sim: &mut Simulation| prefix.record(t, sim, &plan);
    cosim::settings::check_times(run.start, run.stop, run.step)?;
    sim.initialize(run.start, Some(run.stop))?;
    record(run.start, &mut sim)?;
    if let Some(end) = master::advance(&mut sim, run, 0..kb, &mut record, |_, _| {})? {
        return Err(end.into_error("the study's warm-up").into());
    }
    let states = sim.save_states()?;
    Ok((sim, states, prefix, plan))
}

/// One sample from the shared warm-up: restore, start the sample (`pf.sample_seed`), run on.
fn branch(
    sim: &mut Simulation,
    states: &[cosim::instance::SavedState],
    (prefix, plan): (&Series, &SamplePlan),
    run: &RunOptions,
    kb: usize,
    seed: u64,
) -> Result<Series> {
    let tb = *prefix.times.last().expect("warm-up recorded");
    sim.restore_states(states, tb)?;
    sim.set_now(PF, SAMPLE_SEED, &seed.to_string())?;
    let mut out = prefix.clone();
    if let Some(end) = master::advance(
        sim,
        run,
        kb..master::step_count(run),
        |t, sim| out.record(t, sim, plan),
        |_, _| {},
    )? {
        return Err(end.into_error("the study").into());
    }
    Ok(out)
}

/// Per-quantity results of the checks.
#[derive(Debug, Clone, PartialEq)]
pub struct QuantityCheck {
    /// Quantity name (`theta[3]`, `tip`, ...).
    pub name: String,
    /// Unit.
    pub unit: &'static str,
    /// Points (sample, time) outside the bounds beyond the tolerance.
    pub outside: usize,
    /// Worst excess beyond the bounds (in the quantity's unit; ≤ 0 when contained).
    pub worst_excess: f64,
    /// Max over samples and time of |sample − mid| / half-width (where the half-width > 0).
    pub coverage: f64,
    /// Bounds run: points where lower ≤ mid ≤ upper fails.
    pub disordered: usize,
    /// Envelope of the bounds over the run: (min lower, max upper).
    pub bound_range: (f64, f64),
    /// Envelope of the samples over the run: (min, max).
    pub sample_range: (f64, f64),
}

/// All checks of a study.
#[derive(Debug, Clone, PartialEq)]
pub struct Checks {
    /// Per quantity.
    pub quantities: Vec<QuantityCheck>,
    /// Largest sample norm seen (must be ≤ 1).
    pub max_sample_norm: f64,
    /// Relative tolerance of the containment check (of the largest half-width).
    pub tolerance: f64,
}

impl Checks {
    /// True when every sample is inside the bounds, every norm ≤ 1 and the bounds ordered.
    pub fn passed(&self) -> bool {
        self.max_sample_norm <= 1.0 + 1e-9
            && self
                .quantities
                .iter()
                .all(|q| q.outside == 0 && q.disordered == 0)
    }
}

/// Containment, coverage, sample norms and ordering.
pub fn check(runs: &StudyRuns) -> Result<Checks> {
    let tolerance = 1e-9;
    let b = &runs.bounds;
    let mut quantities_out = Vec::new();
    let mut max_norm: f64 = 0.0;
    for s in &runs.samples {
        let c = s.col("pf.sample_norm")?;
        for row in &s.rows {
            // a NaN norm must fail the check, not vanish in max()
            if !(row[c] <= max_norm) {
                max_norm = row[c];
            }
            if max_norm.is_nan() {
                break;
            }
        }
    }
    for (q, unit) in quantities(runs.sections) {
        let (lo, mid, hi) = (
            b.col(&column(&q, "lower"))?,
            b.col(&column(&q, "mid"))?,
            b.col(&column(&q, "upper"))?,
        );
        let max_half = b
            .rows
            .iter()
            .map(|r| 0.5 * (r[hi] - r[lo]))
            .fold(0.0, f64::max);
        let tol = tolerance * max_half.max(1e-300);
        let mut check = QuantityCheck {
            name: q.clone(),
            unit,
            outside: 0,
            worst_excess: f64::NEG_INFINITY,
            coverage: 0.0,
            disordered: b
                .rows
                .iter()
                .filter(|r| !(r[lo] <= r[mid] && r[mid] <= r[hi]))
                .count(),
            bound_range: (
                b.rows.iter().map(|r| r[lo]).fold(f64::INFINITY, f64::min),
                b.rows
                    .iter()
                    .map(|r| r[hi])
                    .fold(f64::NEG_INFINITY, f64::max),
            ),
            sample_range: (f64::INFINITY, f64::NEG_INFINITY),
        };
        for s in &runs.samples {
            let c = s.col(&column(&q, "sample"))?;
            if s.times != b.times {
                return Err(Error::Check(
                    "a sample run has a different time grid from the bounds run".into(),
                ));
            }
            for (k, row) in s.rows.iter().enumerate() {
                let (l, m, h, v) = (b.rows[k][lo], b.rows[k][mid], b.rows[k][hi], row[c]);
                // NaN anywhere counts as outside (a comparison with NaN is false)
                let excess = if v.is_finite() {
                    (l - v).max(v - h)
                } else {
                    f64::INFINITY
                };
                check.worst_excess = check.worst_excess.max(excess);
                if !(excess <= tol) {
                    check.outside += 1;
                }
                let half = 0.5 * (h - l);
                if half > tol {
                    check.coverage = check.coverage.max((v - m).abs() / half);
                }
                check.sample_range = (check.sample_range.0.min(v), check.sample_range.1.max(v));
            }
        }
        quantities_out.push(check);
    }
    Ok(Checks {
        quantities: quantities_out,
        max_sample_norm: max_norm,
        tolerance,
    })
}

/// Default run options of a study when neither command line nor system gives them.
pub fn default_run(spec: &SystemSpec, stop: Option<f64>, step: Option<f64>) -> RunOptions {
    RunOptions {
        start: spec.start_time.unwrap_or(0.0),
        stop: stop.or(spec.stop_time).unwrap_or(30.0),
        step: step.or(spec.step).unwrap_or(0.01),
        algorithm: Algorithm::Jacobi,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn columns_name_the_boom_outputs() {
        assert_eq!(column("theta[3]", "lower"), "boom.theta_lower[3]");
        assert_eq!(column("tip", "sample"), "boom.tip_sample");
        assert_eq!(bounds_columns(6).len(), 15 * 3 + 24 + 1);
        assert_eq!(bounds_columns(4).len(), 11 * 3 + 16 + 1);
    }

    fn series(headers: &[&str], rows: Vec<Vec<f64>>) -> Series {
        Series {
            headers: headers.iter().map(|s| s.to_string()).collect(),
            times: (0..rows.len()).map(|k| k as f64).collect(),
            rows,
        }
    }

    #[test]
    fn containment_counts_points_outside() {
        let mut bh: Vec<String> = bounds_columns(6);
        bh.sort();
        let bhr: Vec<&str> = bh.iter().map(|s| s.as_str()).collect();
        // bounds [−1, 1] around 0 for every quantity
        let brow: Vec<f64> = bh
            .iter()
            .map(|h| {
                if h.contains("_lower") {
                    -1.0
                } else if h.contains("_upper") {
                    1.0
                } else {
                    0.0
                }
            })
            .collect();
        let bounds = series(&bhr, vec![brow.clone(), brow]);
        let sh = sample_columns(6);
        let shr: Vec<&str> = sh.iter().map(|s| s.as_str()).collect();
        let inside: Vec<f64> = sh.iter().map(|_| 0.5).collect();
        let mut outside = inside.clone();
        outside[2] = 1.25; // theta[3]
        let runs = StudyRuns {
            bounds,
            samples: vec![series(&shr, vec![inside.clone(), outside])],
            bounds_seconds: 0.0,
            monte_carlo_seconds: 0.0,
            sections: 6,
        };
        let c = check(&runs).unwrap();
        assert!(!c.passed());
        let t3 = &c.quantities[2];
        assert_eq!((t3.name.as_str(), t3.outside), ("theta[3]", 1));
        assert!((t3.worst_excess - 0.25).abs() < 1e-12);
        assert!((c.quantities[0].coverage - 0.5).abs() < 1e-12);
    }
}

/// A scale interval on a parameter (all elements of an array parameter `k` → `k[1..]`).
#[derive(Debug, Clone, PartialEq)]
pub struct ParamInterval {
    /// Component.
    pub component: String,
    /// Variable or array name.
    pub name: String,
    /// Lower scale factor.
    pub lower: f64,
    /// Upper scale factor.
    pub upper: f64,
}

impl ParamInterval {
    /// True when the interval scales the parameter `name`: the variable itself or an
    /// element of the array (`k` covers `k[2]`).
    pub fn covers(&self, name: &str) -> bool {
        name == self.name
            || name
                .strip_prefix(self.name.as_str())
                .is_some_and(|r| r.starts_with('['))
    }

    /// Parses `comp.var=lo..hi`.
    pub fn parse(text: &str) -> Result<ParamInterval> {
        let bad = || {
            Error::Input(format!("--param-interval {text:?}: expected component.variable=lower..upper (scale factors)"))
        };
        let (lhs, rhs) = text.split_once('=').ok_or_else(bad)?;
        let (component, name) = lhs.split_once('.').ok_or_else(bad)?;
        let (lo, hi) = rhs.split_once("..").ok_or_else(bad)?;
        let (lower, upper): (f64, f64) = (
            lo.trim().parse().map_err(|_| bad())?,
            hi.trim().parse().map_err(|_| bad())?,
        );
        if !(lower <= upper) || !lower.is_finite() || !upper.is_finite() {
            return Err(Error::Input(format!(
                "--param-interval {text}: lower {lower} exceeds upper {upper}"
            )));
        }
        Ok(ParamInterval {
            component: component.into(),
            name: name.into(),
            lower,
            upper,
        })
    }
}

/// The scale-factor points of the box: every vertex, then `lhs` Latin-hypercube points.
#[allow(clippy::needless_range_loop)] // k picks the k-th stratum of every dimension
pub fn box_points(intervals: &[ParamInterval], lhs: usize, seed: u64) -> Vec<Vec<f64>> {
    use rand::{Rng, SeedableRng};
    let d = intervals.len();
    let mut points = Vec::new();
    for mask in 0..(1usize << d) {
        points.push(
            intervals
                .iter()
                .enumerate()
                .map(|(i, iv)| {
                    if mask >> i & 1 == 1 {
                        iv.upper
                    } else {
                        iv.lower
                    }
                })
                .collect(),
        );
    }
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let mut strata: Vec<Vec<usize>> = (0..d).map(|_| (0..lhs).collect()).collect();
    for s in &mut strata {
        for i in (1..s.len()).rev() {
            let j = rng.gen_range(0..=i);
            s.swap(i, j);
        }
    }
    for k in 0..lhs {
        points.push(
            intervals
                .iter()
                .enumerate()
                .map(|(i, iv)| {
                    let u = (strata[i][k] as f64 + rng.gen::<f64>()) / lhs as f64;
                    iv.lower + (iv.upper - iv.lower) * u
                })
                .collect(),
        );
    }
    points
}
