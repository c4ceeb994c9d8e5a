//! `boomsim study`: runs the study and writes its directory atomically (everything is
//! written into a temporary sibling directory that is renamed at the end, so DIR is
//! complete or absent; an interrupted or failed study leaves no DIR).

use crate::error::{file_error, Error, Result};
use crate::naming::{BOOM, CORR_CROSS, CORR_TIME, FORCE_TABLE, PF};
use crate::plot::{figure5, figure6, Figure};
use crate::report::{
    envelope_csv, parameter_value, report_md, table8, table8_csv, table8_md, Findings,
    ParameterRow, StudyConfig,
};
use crate::study::{check, default_run, run_once, run_study, ParamInterval, StudyOptions};
use cosim::fmu_cache::FmuCache;
use cosim::outdir::ResultDir;
use cosim::settings::Setting;
use cosim::system::open_system;
use std::path::{Path, PathBuf};

/// Marker file that identifies a directory written by `boomsim study`.
pub const MARKER: &str = ".boomsim-study";

/// What `study` reports back.
#[derive(Debug)]
pub struct StudyOutcome {
    /// True if every check passed.
    pub passed: bool,
    /// The checks that failed, comma-separated (empty when all passed).
    pub failed: String,
    /// One-paragraph summary.
    pub summary: String,
    /// The checks as a table (printed as well as written).
    pub checks: String,
    /// Why report.pdf was asked for and not written (the rest is).
    pub pdf_error: Option<String>,
}

/// The parameters both components read and that must agree: the force process
/// (`corr_time`, `corr_cross`) and the section lengths the pipe runs along.
fn check_shared(parameters: &[ParameterRow], sections: usize) -> Result<()> {
    let value = |c: &str, n: &str| parameter_value(parameters, c, n).map(str::to_string);
    let mut shared: Vec<String> = vec![CORR_TIME.into(), CORR_CROSS.into()];
    shared.extend((2..=sections + 1).map(|i| format!("l[{i}]")));
    for n in shared {
        if let (Some(b), Some(p)) = (value(BOOM, &n), value(PF, &n)) {
            let same = match (b.trim().parse::<f64>(), p.trim().parse::<f64>()) {
                (Ok(x), Ok(y)) => x == y,
                _ => b.trim() == p.trim(),
            };
            if !same {
                return Err(Error::Input(format!(
                    "boom.{n} = {b} but pf.{n} = {p}: the bounds (boom) and the samples (pf) must describe the same force process and geometry; set both"
                )));
            }
        }
    }
    Ok(())
}

/// What a force table binds: the settings and the Boom pose it was mapped for.
#[derive(Debug, Clone, PartialEq)]
pub struct TableBinding {
    /// pf.force_table and the comment parameters.
    pub settings: Vec<Setting>,
    /// `# pose = q1,…,q(N+1)` (deg), if the table records one.
    pub pose: Option<Vec<f64>>,
}

/// The settings that make the PipelineForce FMU read `table`: pf.force_table (absolute
/// path) and the table's `# key = value` comment parameters: corr_time and corr_cross for
/// both components, table_periodic, table_rel_radius and force_model (the load model the
/// table's forces mean, e.g. `force_model = 0` for a `boomsim dem pipe` section table) for
/// pf; and the pose it was mapped for, if it records one. Unknown keys are refused.
pub fn force_table_settings(table: &Path) -> Result<TableBinding> {
    let text = std::fs::read_to_string(table)
        .map_err(|e| file_error(table, format!("cannot read the force table: {e}")))?;
    let path = std::fs::canonicalize(table).map_err(|e| file_error(table, e.to_string()))?;
    let mut out = vec![Setting::new(PF, FORCE_TABLE, path.display().to_string())];
    let mut pose = None;
    for (key, value) in pipeline_force_model::table::table_parameters(&text) {
        if key == "pose" {
            let q: std::result::Result<Vec<f64>, _> =
                value.split(',').map(|q| q.trim().parse::<f64>()).collect();
            pose = Some(q.map_err(|_| {
                file_error(table, format!("`pose = {value}`: not a list of numbers"))
            })?);
            continue;
        }
        let components: &[&str] = match key.as_str() {
            CORR_TIME | CORR_CROSS => &[BOOM, PF],
            "table_periodic" | "table_rel_radius" | "force_model" => &[PF],
            _ if !TABLE_NOTES.contains(&key.as_str()) => {
                return Err(file_error(
                    table,
                    format!("unknown parameter `{key}` in a comment line (known: corr_time, corr_cross, table_periodic, table_rel_radius, force_model)"),
                ))
            }
            _ => &[],
        };
        for c in components {
            out.push(Setting::new(*c, key.clone(), value.clone()));
        }
    }
    Ok(TableBinding {
        settings: out,
        pose,
    })
}

/// `# key = value` comment keys of a force table that are notes, not parameters.
const TABLE_NOTES: [&str; 3] = ["radius_ratio", "runs", "source"];

/// Refuses a study whose Boom pose differs from the pose (deg) a force table was mapped
/// for (the mapping to the boom's bends depends on it), or that was mapped for a boom of
/// another number of sections than the study's `sections`.
fn check_table_pose(
    table: &Path,
    pose: &[f64],
    (parameters, sections): (&[ParameterRow], usize),
) -> Result<()> {
    if pose.len() != sections + 1 {
        return Err(file_error(
            table,
            format!(
                "mapped for a boom of {} sections (its pose has {} angles), the study's has {sections}: rerun `boomsim dem pipe --boom` for this boom",
                pose.len().saturating_sub(1),
                pose.len()
            ),
        ));
    }
    for (i, q) in pose.iter().enumerate() {
        let name = format!("pose[{}]", i + 1);
        let value = parameter_value(parameters, BOOM, &name).and_then(|v| v.parse::<f64>().ok());
        if let Some(v) = value {
            if (v - q).abs() > 1e-9 {
                return Err(file_error(
                    table,
                    format!("mapped for boom.{name} = {q} deg, the study has {v} deg: rerun `boomsim dem pipe --pose` for this pose"),
                ));
            }
        }
    }
    Ok(())
}

/// The study's case, checked, with its defaults filled in: what [`compute`] runs.
struct Case {
    /// The system file.
    system: PathBuf,
    /// The truck of `--boom`, packaged (its system is `system`).
    truck: Option<crate::package_cmd::Truck>,
    /// The system opened.
    opened: cosim::system::OpenedSystem,
    /// Its FMUs, loaded.
    cache: FmuCache,
    /// The parameter settings over the system's, in order: a force table's, the parameter
    /// sets', the command line's.
    overrides: Vec<Setting>,
    /// Every parameter (component, name, value, source) for the report.
    parameters: Vec<ParameterRow>,
    samples: usize,
    seed: u64,
    jobs: usize,
    run: cosim::master::RunOptions,
    /// What varies per stroke for the per-stroke bound (None: no per-stroke bound).
    varying: Option<crate::per_stroke::Varying>,
    /// The boom's number of sections N.
    sections: usize,
}

/// What [`compute`] found.
struct Computed {
    runs: crate::study::StudyRuns,
    /// The wall time of one deterministic run (s).
    one_run: f64,
    checks: crate::study::Checks,
    table: Vec<crate::report::Table8Row>,
    /// Why the boom is not the paper's (then Table 8 is not compared), None if it is.
    not_the_papers: Option<String>,
    findings: Findings,
    /// The parameter intervals' section of the report, if asked.
    intervals: Option<String>,
}

/// The case of `cfg`: the system opened, the settings gathered and checked (each error
/// names the option or file), the defaults filled in.
fn prepare(cfg: &StudyConfig) -> Result<Case> {
    let samples = cfg.samples.unwrap_or(200);
    if samples == 0 || samples > 100_000 {
        return Err(Error::Input(format!(
            "--samples {samples}: choose between 1 and 100000"
        )));
    }
    let (system, truck) = crate::package_cmd::system_of(cfg.system.clone(), cfg.boom.as_deref())?;
    let opened = open_system(&system)?;
    let spec = &opened.spec;
    let binding = match &cfg.force_table {
        Some(table) => Some(force_table_settings(table)?),
        None => None,
    };
    let mut overrides: Vec<Setting> = binding
        .as_ref()
        .map(|b| b.settings.clone())
        .unwrap_or_default();
    let mut cache = FmuCache::default();
    cache.preload(spec)?;
    // a parameter set is written in the system's names; the study's are the FMI 2.0 ones
    let naming = crate::naming::Naming::of(spec, &cache)?;
    let mut from_sets = Vec::new();
    for set in &cfg.param_sets {
        for s in cosim::system::parameter_set(&opened, set)? {
            for (v, x) in naming.study_settings(&s.component, &s.variable, &s.value) {
                let setting = Setting::new(s.component.clone(), v, x);
                from_sets.push((set.clone(), setting.clone()));
                overrides.push(setting);
            }
        }
    }
    let explicit_from = overrides.len();
    for p in &cfg.params {
        overrides.push(cosim::settings::parse_setting(p)?);
    }
    let intervals: Vec<ParamInterval> = cfg
        .param_intervals
        .iter()
        .map(|p| ParamInterval::parse(p))
        .collect::<Result<_>>()?;
    let jobs = cfg.jobs.unwrap_or_else(crate::study::default_jobs);
    let run = default_run(spec, cfg.stop_time, cfg.step);
    cosim::settings::check_times(run.start, run.stop, run.step)?;
    for c in [BOOM, PF] {
        if !spec.components.iter().any(|x| x.name == c) {
            return Err(Error::Input(format!("{}: the system has no component {c:?} (a study needs the boom-pumping system: boom and pf)", system.display())));
        }
    }
    let parameters = parameter_table(spec, &cache, &overrides, &from_sets, explicit_from)?;
    let sections = crate::worst_case::boom_params(spec, &cache, &overrides)?.sections();
    let bends = crate::worst_case::pf_params(spec, &cache, &overrides)?
        .pipe
        .length
        .len();
    if bends != sections {
        return Err(Error::Input(format!(
            "{}: the Boom has {sections} sections and the PipelineForce's pipe {bends} (its l[]): a study takes the loads of the boom's own bends",
            system.display()
        )));
    }
    check_shared(&parameters, sections)?;
    if let (Some(table), Some(pose)) = (
        &cfg.force_table,
        binding.as_ref().and_then(|b| b.pose.as_ref()),
    ) {
        check_table_pose(table, pose, (&parameters, sections))?;
    }
    for iv in &intervals {
        let shared = [CORR_TIME, CORR_CROSS, "l"];
        if shared.contains(&iv.name.as_str()) {
            return Err(Error::Input(format!(
                "--param-interval {}.{}: {} is read by both components; intervals on shared parameters are not supported",
                iv.component, iv.name, iv.name
            )));
        }
    }
    if intervals.len() > 10 {
        return Err(Error::Input(format!(
            "{} parameter intervals: at most 10 (2^10 vertex runs)",
            intervals.len()
        )));
    }
    let varying = crate::per_stroke::Varying::parse(
        cfg.per_stroke
            .as_deref()
            .unwrap_or(crate::per_stroke::DEFAULT_VARYING),
    )?;
    Ok(Case {
        system,
        truck,
        opened,
        cache,
        overrides,
        parameters,
        samples,
        seed: cfg.seed.unwrap_or(1),
        jobs,
        sections,
        run,
        varying,
    })
}

/// The study's runs and findings: the bounds run and the Monte Carlo, one deterministic
/// run for the timings, the checks, Table 8, the findings (worst cases, budget, box check,
/// per-stroke bound, sweep) and the parameter intervals if asked.
fn compute(
    cfg: &StudyConfig,
    case: &mut Case,
    progress: impl Fn(usize, usize) + Sync,
) -> Result<Computed> {
    let (samples, seed, jobs) = (case.samples, case.seed, case.jobs);
    let (spec, run, overrides) = (&case.opened.spec, &case.run, &case.overrides);
    let opts = StudyOptions {
        samples,
        seed,
        run: run.clone(),
        jobs,
        overrides: overrides.clone(),
        branch_at: cfg.branch_at,
        sections: case.sections,
    };
    let runs = run_study(spec, &mut case.cache, &opts, |k| progress(k, samples))?;
    let cache = &case.cache;
    // one deterministic run for the timings: bounds off, no sample
    let plain = crate::study::deterministic_run(overrides, false);
    let t = std::time::Instant::now();
    run_once(spec, cache, &plain, run, &["boom.theta_mid[3]".to_string()])?;
    let one_run = t.elapsed().as_secs_f64();
    let checks = check(&runs)?;
    let table = table8(&checks, &runs.bounds);
    let not_the_papers = crate::report::not_the_papers_boom(&crate::worst_case::boom_params(
        spec, cache, overrides,
    )?);
    let findings = findings(
        spec,
        cache,
        overrides,
        &runs,
        run,
        jobs,
        Asked {
            sweep: cfg.sweep.as_deref(),
            per_stroke: case.varying,
        },
    )?;
    let interval_text = if cfg.param_intervals.is_empty() {
        None
    } else {
        Some(interval_study(
            spec,
            cache,
            overrides,
            &cfg.param_intervals,
            cfg.lhs.unwrap_or(4),
            seed,
            jobs,
        )?)
    };
    Ok(Computed {
        runs,
        one_run,
        checks,
        table,
        not_the_papers,
        findings,
        intervals: interval_text,
    })
}

/// Writes every result but the PDF into `dir`; returns the time report.html took (s).
fn write_results(
    dir: &ResultDir,
    cfg: &StudyConfig,
    command: &str,
    case: &Case,
    c: &Computed,
) -> Result<f64> {
    let (runs, checks, table, findings) = (&c.runs, &c.checks, &c.table, &c.findings);
    let write = |name: &str, text: &str| dir.write(name, text);
    let write_figure = |stem: &str, figure: &Figure| figure.write_to(dir, stem);
    write("bounds.csv", &runs.bounds.to_csv())?;
    write("budget.csv", &crate::budget::csv(&findings.budget))?;
    write("mc_envelope.csv", &envelope_csv(runs))?;
    // the paper's Table 8 beside the paper's boom only; another boom's rows alone
    let stem = if c.not_the_papers.is_none() {
        "table8"
    } else {
        "rods"
    };
    let beside_paper = c.not_the_papers.is_none();
    write(
        &format!("{stem}.csv"),
        &table8_csv(table, checks, beside_paper),
    )?;
    write(
        &format!("{stem}.md"),
        &table8_md(table, checks, beside_paper),
    )?;
    let mut figures = vec![
        ("figure5", figure5(&runs.bounds, runs.sections)?),
        ("figure6", figure6(runs, &findings.worst)?),
    ];
    if let Some((sw, points, _)) = &findings.sweep {
        figures.push((
            "sweep",
            crate::plot::sweep_figure(sw, points, findings.modes[0].frequency)?,
        ));
    }
    for (stem, figure) in &figures {
        write_figure(stem, figure)?;
    }
    let report = report_md(
        command,
        &StudyConfig {
            jobs: Some(case.jobs),
            seed: Some(case.seed),
            ..cfg.clone()
        },
        &case.parameters,
        runs,
        checks,
        (table, c.not_the_papers.as_deref()),
        findings,
        c.one_run,
        c.intervals.as_deref(),
    );
    write("report.md", &report)?;
    let html_start = std::time::Instant::now();
    write(
        "report.html",
        &crate::html::report_html(&report, |name| {
            figures
                .iter()
                .find(|(stem, _)| name.strip_suffix(".svg") == Some(*stem))
                .map(|(_, f)| f.svg.clone())
                .ok_or_else(|| Error::Output("not among the study's figures".into()))
        })?,
    )?;
    let html_seconds = html_start.elapsed().as_secs_f64();
    dir.create_dir("worst_case")?;
    for a in &findings.worst.attained {
        write(&format!("worst_case/{}.csv", a.file), &a.table)?;
    }
    if let Ok(p) = &findings.per_stroke {
        write("per_stroke.csv", &crate::per_stroke::report::csv(&p.bound))?;
        dir.create_dir("per_stroke")?;
        for (stem, text) in &p.files {
            write(&format!("per_stroke/{stem}.csv"), text)?;
        }
    }
    if let Some((sw, points, _)) = &findings.sweep {
        write("sweep.csv", &crate::sweep::sweep_csv(sw, points))?;
    }
    if let Some(st) = &findings.structure {
        write("structure.csv", &crate::structure_study::csv(st))?;
    }
    if cfg.keep_samples {
        dir.create_dir("samples")?;
        for (k, s) in runs.samples.iter().enumerate() {
            write(&format!("samples/sample_{k:05}.csv"), &s.to_csv())?;
        }
    }
    Ok(html_seconds)
}

/// The study's one-paragraph summary (printed): the case, the bounds, every check, the
/// timings, where the results are.
fn summary_line(
    case: &Case,
    c: &Computed,
    html_seconds: f64,
    pdf: &Option<Result<f64>>,
    out: &Path,
) -> String {
    let (runs, checks, findings, run) = (&c.runs, &c.checks, &c.findings, &case.run);
    let (system, samples, jobs) = (&case.system, case.samples, case.jobs);
    let tip = checks.quantities.last().expect("tip");
    let pass = |ok: bool| if ok { "PASS" } else { "FAIL" };
    let summary = format!(
        "Study of {} ({} s at {} s, {} samples, {} jobs): first mode {:.3} Hz; tip vertical displacement bounded in [{:.4}, {:.4}] m from rest (half-width ±{:.4} m{}){}; validity {} (largest rotation bound {:.2}° of ±{}°);{} containment {} ({} points outside, largest sample norm {:.4}); bound attained {} (relative error {:.1e});{}{} bounds run {:.2} s, Monte Carlo {:.2} s, report.html {:.2} s{}. Results in {}.",
        case.truck.as_ref().map_or_else(|| system.display().to_string(), |t| t.label()),
        run.stop - run.start,
        run.step,
        samples,
        jobs,
        findings.modes[0].frequency,
        tip.bound_range.0,
        tip.bound_range.1,
        findings.budget.rows[0].from_rest.tip_half_width,
        crate::report::with_comma(crate::budget::of_which(&findings.budget, false)),
        match &findings.steady {
            Some(st) => format!(
                ", ±{:.4} m in steady pumping (half-width ±{:.4} m{})",
                st.tip_bound,
                st.tip_half_width,
                crate::report::with_comma(crate::budget::of_which(&findings.budget, true))
            ),
            None => String::new(),
        },
        pass(findings.validity.passed()),
        findings.validity.largest.0,
        findings.validity.limit,
        match &findings.box_check {
            Some(b) => format!(
                " box check {} ({} and {} of the box's {} fixed-parameter loads outside the bound from rest and steady);",
                pass(b.passed()),
                b.rest.outside,
                b.steady.outside,
                b.points.len()
            ),
            None => String::new(),
        },
        pass(checks.passed()),
        checks.quantities.iter().map(|q| q.outside).sum::<usize>(),
        checks.max_sample_norm,
        pass(findings.attained()),
        findings.worst.worst_error(),
        per_stroke_summary(findings),
        findings
            .structure
            .as_ref()
            .map(crate::structure_study::summary)
            .unwrap_or_default(),
        runs.bounds_seconds,
        runs.monte_carlo_seconds,
        html_seconds,
        match &pdf {
            Some(Ok(s)) => format!(", report.pdf {s:.2} s"),
            _ => String::new(),
        },
        out.display()
    );
    summary
}

/// Runs the study described by `cfg` into `out`; `command` is the line that reproduces it.
pub fn execute(
    cfg: StudyConfig,
    out: &Path,
    force: bool,
    command: &str,
    progress: impl Fn(usize, usize) + Sync,
) -> Result<StudyOutcome> {
    let dir = ResultDir::open(out, MARKER, "study", force)?;
    crate::provenance::source_date()?;
    if cfg.pdf {
        // said now, not after the study; the study runs and writes the rest
        if let Err(e) = crate::pdf::chromium() {
            eprintln!("boomsim: {e}; the study runs and writes everything but report.pdf");
        }
    }
    let mut case = prepare(&cfg)?;
    let computed = compute(&cfg, &mut case, progress)?;
    let html_seconds = write_results(&dir, &cfg, command, &case, &computed)?;
    let interrupted = || cosim::interrupt::INTERRUPTED.load(std::sync::atomic::Ordering::Relaxed);
    if interrupted() {
        return Err(Error::Interrupted);
    }
    // the PDF from the written HTML, in the partial directory: an error leaves it out and
    // is reported after the rest is in place
    let pdf = cfg.pdf.then(|| {
        let start = std::time::Instant::now();
        crate::pdf::print_to_pdf(
            &dir.path().join("report.html"),
            &dir.path().join("report.pdf"),
        )
        .map(|()| start.elapsed().as_secs_f64())
    });
    if interrupted() {
        return Err(Error::Interrupted);
    }
    dir.finish()?;
    let summary = summary_line(&case, &computed, html_seconds, &pdf, out);
    let failed = crate::report::failed_checks(&computed.checks, &computed.findings);
    Ok(StudyOutcome {
        passed: failed.is_empty(),
        failed: failed.join(", "),
        summary,
        checks: crate::report::checks_md(&computed.checks),
        pdf_error: match pdf {
            Some(Err(e)) => Some(e.to_string()),
            _ => None,
        },
    })
}

/// The summary's part on the per-stroke bound (with a leading space), or nothing.
fn per_stroke_summary(findings: &Findings) -> String {
    let Ok(p) = &findings.per_stroke else {
        return String::new();
    };
    let tip = &p.bound.quantities[0];
    format!(
        " per stroke (every stroke's {} anywhere in their ranges, {} fixed for the run; no allowance) tip in [{:.4}, {:.4}] m from rest, [{:.4}, {:.4}] m in steady pumping, attained {} (relative error {:.1e});",
        p.setup.varying.names(),
        p.setup.varying.per_run(),
        tip.rest[0].value,
        tip.rest[1].value,
        tip.steady[0].value,
        tip.steady[1].value,
        p.verdict(),
        p.largest_error()
    )
}

/// What a study computes beyond its fixed parts: the sweep and the per-stroke bound.
struct Asked<'a> {
    /// `--sweep`, if given.
    sweep: Option<&'a str>,
    /// `--per-stroke`: what varies per stroke (None: no per-stroke bound).
    per_stroke: Option<crate::per_stroke::Varying>,
}

/// The boom at the pose, the validity, the worst cases with the nonlinear check, the
/// optional sweep and the uncertainty budget, for the study's case.
fn findings(
    spec: &cosim::ssp::SystemSpec,
    cache: &FmuCache,
    overrides: &[Setting],
    runs: &crate::study::StudyRuns,
    run: &cosim::master::RunOptions,
    jobs: usize,
    asked: Asked,
) -> Result<Findings> {
    let Asked {
        sweep,
        per_stroke: varying,
    } = asked;
    let params = crate::worst_case::boom_params(spec, cache, overrides)?;
    // the resonance chart over the structure box too, where the box is more than one boom
    let structures = crate::structure_box::structure_box(spec, cache, overrides)?;
    let over_box = !structures.free().is_empty();
    let pose = crate::at_pose::AtPose::of(&params)?;
    let validity = crate::study::validity(
        &runs.bounds,
        params.validity_limit.to_degrees(),
        params.sections(),
    )?;
    let t = std::time::Instant::now();
    let worst = crate::worst_case::worst_cases(spec, cache, overrides, &runs.bounds)?;
    let worst_seconds = t.elapsed().as_secs_f64();
    // the envelope's points with the study's system and settings: the resonance chart in
    // steady pumping (the points `boomsim envelope --sweep` shards) and the default pose
    // the resonance chart's points carry the tip's per-stroke bound (the default pose's own
    // steady state does not: the study computes its per-stroke bound itself)
    let env = crate::envelope::build_from(
        spec,
        cache,
        overrides,
        &sweep.map_or_else(crate::envelope::RunArgs::defaults, |s| {
            chart_args(crate::envelope::RunArgs::for_sweep(s), varying, over_box)
        }),
        crate::envelope::STUDY_SYSTEM,
    )?;
    let first = pose.modes[0];
    let sweep = resonance_points(
        (spec, cache, overrides),
        &env,
        (first.frequency, first.damping),
        varying,
        jobs,
    )?;
    // steady pumping at the pose: the envelope's point, for a periodic load
    let steady = crate::budget::steady_of(&env)?;
    let budget = crate::budget::compute(
        spec,
        cache,
        overrides,
        run,
        (&runs.bounds, steady.as_ref()),
        jobs,
    )?;
    let box_check = crate::box_check::compute(spec, cache, overrides, run, &runs.bounds, jobs)?;
    let per_stroke = per_stroke(spec, cache, overrides, run, env.case().step, jobs, varying)?;
    let structure_findings =
        crate::structure_study::compute(spec, cache, overrides, run, (structures, jobs))?;
    Ok(Findings {
        structure: structure_findings,
        budget,
        box_check,
        steady,
        modes: pose.modes,
        stiffness_min: pose.stiffness_min,
        self_weight: pose.self_weight,
        validity,
        worst,
        worst_seconds,
        sweep,
        per_stroke,
    })
}

/// The envelope's arguments `args` of the resonance chart: the per-stroke bound of
/// `varying` asked for, and the bound over the structure box if `structure`.
fn chart_args(
    args: crate::envelope::RunArgs,
    varying: Option<crate::per_stroke::Varying>,
    structure: bool,
) -> crate::envelope::RunArgs {
    crate::envelope::RunArgs {
        per_stroke: varying.map(|v| v.argument().to_string()),
        structure,
        ..args
    }
}

/// The resonance chart of the envelope run `env` of the study's system, FMUs and settings
/// (None without a sweep): its points, refined near the first mode's resonances (`first`:
/// its frequency in Hz and damping ratio), each with the tip's per-stroke bound of `varying`
/// (on `jobs` threads); its wall time (s).
fn resonance_points(
    (spec, cache, overrides): (&cosim::ssp::SystemSpec, &FmuCache, &[Setting]),
    env: &crate::envelope::Run,
    first: (f64, f64),
    varying: Option<crate::per_stroke::Varying>,
    jobs: usize,
) -> Result<Option<(crate::sweep::SweepSpec, Vec<crate::sweep::SweepPoint>, f64)>> {
    let Some(sw) = env.sweep() else {
        return Ok(None);
    };
    let t = std::time::Instant::now();
    let points_of = |run: &crate::envelope::Run| -> Result<Vec<crate::sweep::SweepPoint>> {
        let rows = run.compute((0..run.total()).collect(), jobs)?;
        Ok(crate::envelope::sweep_points(
            &crate::envelope::results::parse(&rows)?,
        ))
    };
    let mut points = points_of(env)?;
    for (k, fine) in crate::sweep::resonance_refinements(sw, first.0, first.1) {
        let args = chart_args(
            crate::envelope::RunArgs::for_sweep(&format!(
                "{}.{}={:?}..{:?}:{}",
                fine.component, fine.variable, fine.from, fine.to, fine.count
            )),
            varying,
            env.case().structure.is_some(),
        );
        let run = crate::envelope::build_from(
            spec,
            cache,
            overrides,
            &args,
            crate::envelope::STUDY_SYSTEM,
        )?;
        points.extend(
            points_of(&run)?
                .into_iter()
                .map(|p| crate::sweep::SweepPoint {
                    near_harmonic: k,
                    ..p
                }),
        );
    }
    Ok(Some((sw.clone(), points, t.elapsed().as_secs_f64())))
}

/// The per-stroke bound of the study's case and its replays through the FMUs (from rest
/// for every quantity, in steady pumping for the tip), or why there is none.
fn per_stroke(
    spec: &cosim::ssp::SystemSpec,
    cache: &FmuCache,
    overrides: &[Setting],
    run: &cosim::master::RunOptions,
    steady_step: f64,
    jobs: usize,
    varying: Option<crate::per_stroke::Varying>,
) -> Result<std::result::Result<crate::report::PerStrokeFindings, String>> {
    use crate::per_stroke::{attained, Setup};
    let Some(varying) = varying else {
        return Ok(Err("not computed (--per-stroke none)".into()));
    };
    let pf = crate::worst_case::pf_params(spec, cache, overrides)?;
    if let Some(why) = Setup::not_applicable(&pf) {
        return Ok(Err(why));
    }
    let setup = Setup::of_study(spec, cache, overrides, varying)?;
    let bound = crate::per_stroke::compute(&setup, run, steady_step, jobs)?;
    let started = std::time::Instant::now();
    let mut replays = Vec::new();
    let mut files = Vec::new();
    for q in &bound.quantities {
        let stem = q.name.replace('[', "_").replace(']', "");
        let (r, table) = attained::replay_rest(spec, cache, overrides, &setup, run, q)?;
        replays.push(r);
        files.push((format!("{stem}_rest"), table));
        files.push((
            format!("{stem}_steady_strokes"),
            attained::strokes_csv(&setup, q, &q.steady[1], &bound),
        ));
    }
    replays.push(attained::replay_steady(
        spec,
        cache,
        overrides,
        &setup,
        &bound,
        &bound.quantities[0],
    )?);
    Ok(Ok(crate::report::PerStrokeFindings {
        setup,
        bound,
        replays,
        files,
        replay_seconds: started.elapsed().as_secs_f64(),
    }))
}

/// The last of `settings` that sets `component.variable` (the one that applies).
fn last_setting<'s>(
    settings: &'s [Setting],
    component: &str,
    variable: &str,
) -> Option<&'s Setting> {
    settings
        .iter()
        .rev()
        .find(|s| s.component == component && s.variable == variable)
}

/// Every parameter of every component with its value and where it came from.
///
/// `overrides` are the settings in the order they apply; `from_sets` holds those that came
/// from a parameter set, each with the set's name, and the settings from index
/// `explicit_from` on came from the command line or study.toml.
fn parameter_table(
    spec: &cosim::ssp::SystemSpec,
    cache: &FmuCache,
    overrides: &[Setting],
    from_sets: &[(String, Setting)],
    explicit_from: usize,
) -> Result<Vec<ParameterRow>> {
    // in study names: an FMI 3.0 array is one row per element, as its 2.0 twin lists them
    let naming = crate::naming::Naming::of(spec, cache)?;
    let mut rows = Vec::new();
    for c in &spec.components {
        let fmu = cache.loaded(&c.source)?;
        let bound: Vec<(String, String)> = c
            .parameters
            .iter()
            .flat_map(|p| naming.study_settings(&c.name, &p.name, &p.value))
            .collect();
        for v in fmu
            .md
            .variables
            .iter()
            .filter(|v| v.causality == "parameter")
        {
            let start = v.start.clone().unwrap_or_default();
            for (name, start) in naming.study_settings(&c.name, &v.name, &start) {
                let explicit = last_setting(&overrides[explicit_from..], &c.name, &name);
                let set = from_sets
                    .iter()
                    .rev()
                    .find(|(_, s)| s.component == c.name && s.variable == name);
                let earlier = last_setting(&overrides[..explicit_from], &c.name, &name);
                let (value, origin) = if let Some(s) = explicit {
                    (s.value.clone(), "command line / study.toml".to_string())
                } else if let Some((set_name, s)) = set {
                    (s.value.clone(), format!("parameter set {set_name}"))
                } else if let Some(s) = earlier {
                    (s.value.clone(), "force table".to_string())
                } else if let Some((_, x)) = bound.iter().rev().find(|(n, _)| n == &name) {
                    (x.clone(), "system parameter set".to_string())
                } else {
                    (start, "FMU default".to_string())
                };
                rows.push(ParameterRow {
                    setting: Setting::new(c.name.clone(), name, value),
                    source: format!("{origin}: {}", v.description),
                });
            }
        }
    }
    Ok(rows)
}

/// The parameter box in steady pumping at the default pose: its vertices and Latin-hypercube
/// points, each the envelope's periodic steady state (the points `boomsim envelope
/// --param-interval` shards over processes); the union over them as Markdown.
fn interval_study(
    spec: &cosim::ssp::SystemSpec,
    cache: &FmuCache,
    base: &[Setting],
    texts: &[String],
    lhs: usize,
    seed: u64,
    jobs: usize,
) -> Result<String> {
    let args = crate::envelope::RunArgs {
        sweep: None,
        param_intervals: texts.to_vec(),
        lhs,
        seed,
        ..crate::envelope::RunArgs::defaults()
    };
    let env = crate::envelope::build_from(spec, cache, base, &args, crate::envelope::STUDY_SYSTEM)?;
    let rows = env.compute((0..env.total()).collect(), jobs)?;
    let parsed = crate::envelope::results::parse(&rows)?;
    let intervals = env.intervals();
    let ok: Vec<_> = parsed.iter().filter(|p| p.status == "ok").collect();
    let union = |name: &str| {
        ok.iter()
            .map(|p| p.get(name))
            .fold(f64::NEG_INFINITY, f64::max)
    };
    let least = |name: &str| ok.iter().map(|p| p.get(name)).fold(f64::INFINITY, f64::min);
    let mut text = format!(
        "Scale intervals: {}. {} points in steady pumping at the default pose (the periodic steady state, as `boomsim envelope --param-interval` computes and shards them): the {} vertices of the box and {lhs} Latin-hypercube points; {} computed. The union of their bounds is an estimate of the bound over the box, not a guarantee: it is exact only if every output is monotone in each interval parameter, which is not shown here.\n\n| quantity | smallest over the points | union (largest) |\n|---|---|---|\n",
        intervals.iter().map(|i| format!("{}.{} ∈ [{}, {}]", i.component, i.name, i.lower, i.upper)).collect::<Vec<_>>().join(", "),
        parsed.len(),
        1usize << intervals.len(),
        ok.len()
    );
    let sections = crate::worst_case::boom_params(spec, cache, base)?.sections();
    let mut names: Vec<(String, String)> = (2..=sections + 1)
        .map(|j| {
            (
                format!("half_width_theta{j}_deg"),
                format!("rod {j} half-width (deg)"),
            )
        })
        .collect();
    names.extend([
        (
            "tip_half_width_m".to_string(),
            "tip half-width (m)".to_string(),
        ),
        (
            "tip_mid_amplitude_m".to_string(),
            "tip midpoint amplitude (m)".to_string(),
        ),
        ("tip_bound_m".to_string(), "tip bound (m)".to_string()),
        (
            "max_rotation_deg".to_string(),
            "largest rotation bound (deg)".to_string(),
        ),
    ]);
    for (n, label) in names {
        text.push_str(&format!(
            "| {label} | {:.6} | {:.6} |\n",
            least(&n),
            union(&n)
        ));
    }
    Ok(text)
}

/// `boomsim study` on the command line: the case from the options over a `study.toml`,
/// Ctrl-C caught, a progress bar over the samples; prints the checks and the summary and
/// fails naming the checks that failed.
pub fn from_command_line(
    cli: StudyConfig,
    config: Option<PathBuf>,
    force: bool,
    out: PathBuf,
) -> Result<()> {
    let cfg = match &config {
        Some(p) => cli.over(StudyConfig::load(p)?),
        None => cli,
    };
    crate::terminal::catch_ctrl_c()?;
    let command = std::env::args().collect::<Vec<_>>().join(" ");
    let bar = crate::terminal::progress_bar(
        "{elapsed_precise} [{bar:40}] {pos}/{len} samples, eta {eta}",
    );
    let outcome = execute(cfg, &out, force, &command, |k, n| {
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
    let mut failures = Vec::new();
    if !outcome.passed {
        failures.push(format!(
            "study check failed ({}): see {}/report.md",
            outcome.failed,
            out.display()
        ));
    }
    if let Some(e) = &outcome.pdf_error {
        failures.push(format!(
            "report.pdf not written ({e}); every other result is in {}",
            out.display()
        ));
    }
    if !failures.is_empty() {
        return Err(Error::Check(failures.join("; ")));
    }
    Ok(())
}
