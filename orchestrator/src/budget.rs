//! The uncertainty budget of a study: what each source of the force interval carries of the
//! bound.
//!
//! The PipelineForce's radius at each time is the exact range of each section's force over
//! the box of its uncertain physical quantities (`entering_ranges`: density, mean flow,
//! changeover time and flow stall for the section balance), at least the allowance
//! `radius_floor`. Each case of the budget is the study's own settings with some sources
//! switched off — a range collapsed to its midpoint (`X_lower = X_upper = (X_lower +
//! X_upper)/2`), the allowance set to 0 — and is computed exactly as a separate study with
//! those settings computes its figures: the bounds co-simulation from rest through the FMUs
//! and the steady pumping at the default pose (the envelope's periodic steady state). The
//! cases: everything (the study itself), the allowance alone, all physical ranges without
//! the allowance, each physical range alone, no source at all (the nominal load alone: the
//! response to the load at the middle of every range, half-width 0), and the study with the boom's damping
//! halved and doubled (the first mode's damping ratio sets the bound near resonance).
//!
//! The half-widths of the sources do not add and are not a decomposition: each is the bound
//! the study would give with that source alone. The radius is the larger of the exact range
//! and the allowance, so the sources overlap in time, and a half-width is a norm of the
//! radius history, so the half-width with two sources is at most the sum of theirs (and may
//! exceed the root of the sum of their squares). The budget says which source sets the
//! bound.

use crate::envelope::evaluate::PointResult;
use crate::error::{Error, Result};
use crate::naming::{component_settings, CORR_CROSS, CORR_TIME};
use crate::naming::{BOOM, PF};
use crate::study::{column, deterministic_run, run_once};
use cosim::fmu_cache::FmuCache;
use cosim::master::RunOptions;
use cosim::series::Series;
use cosim::settings::Setting;
use cosim::ssp::SystemSpec;
use model_params::{Named, Parameters};
use pipeline_force_model::params::{PipelineParams, ALLOWANCE, RANGES};
use rayon::prelude::*;

/// Which kind of budget case.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// The study itself.
    Everything,
    /// Some sources switched off.
    Sources,
    /// The study with an assumption of the force process changed (its correlations).
    Process,
    /// The study with the boom's damping scaled.
    Damping,
}

/// One case: the study's settings with `settings` on top.
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    /// What the case keeps, for a table ("allowance alone (radius_floor = 1000 N)", …).
    pub label: String,
    /// Short identifier (`everything`, `allowance`, `physical`, `range:density`, `midpoint`,
    /// `damping:0.5`).
    pub id: String,
    /// Which kind.
    pub kind: Kind,
    /// Settings on top of the study's: (component, variable, value).
    pub settings: Vec<Setting>,
}

/// The figures of one bounds run from rest.
#[derive(Debug, Clone, PartialEq)]
pub struct FromRest {
    /// The tip's bound over the run: (smallest lower, largest upper) (m).
    pub tip: (f64, f64),
    /// The tip's largest half-width over the run (m).
    pub tip_half_width: f64,
    /// The tip midpoint's largest |excursion| (m).
    pub tip_mid_amplitude: f64,
    /// The largest half-width of rods 2..N+1 over the run (deg), one per section.
    pub rod_half_width: Vec<f64>,
}

impl FromRest {
    /// The figures of a bounds run of a boom of `sections` sections (the study's bounds
    /// columns, or a subset with the tip's and rods 2..N+1's lower, mid and upper).
    pub fn of(bounds: &Series, sections: usize) -> Result<FromRest> {
        let cols = |q: &str| -> Result<[usize; 3]> {
            Ok([
                bounds.col(&column(q, "lower"))?,
                bounds.col(&column(q, "mid"))?,
                bounds.col(&column(q, "upper"))?,
            ])
        };
        let half = |[lo, _, hi]: [usize; 3]| {
            bounds
                .rows
                .iter()
                .map(|r| 0.5 * (r[hi] - r[lo]))
                .fold(0.0, f64::max)
        };
        let tip = cols("tip")?;
        let rods: Vec<[usize; 3]> = (2..=sections + 1)
            .map(|i| cols(&format!("theta[{i}]")))
            .collect::<Result<_>>()?;
        Ok(FromRest {
            tip: (
                bounds
                    .rows
                    .iter()
                    .map(|r| r[tip[0]])
                    .fold(f64::INFINITY, f64::min),
                bounds
                    .rows
                    .iter()
                    .map(|r| r[tip[2]])
                    .fold(f64::NEG_INFINITY, f64::max),
            ),
            tip_half_width: half(tip),
            tip_mid_amplitude: bounds
                .rows
                .iter()
                .map(|r| r[tip[1]].abs())
                .fold(0.0, f64::max),
            rod_half_width: rods.iter().map(|r| half(*r)).collect(),
        })
    }
}

/// One case computed.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// The case.
    pub case: Case,
    /// The first mode's damping ratio of the case's boom.
    pub zeta1: f64,
    /// From rest over the study's run.
    pub from_rest: FromRest,
    /// Steady pumping at the default pose (None with a force table: no periodic load).
    pub steady: Option<PointResult>,
}

/// The sources of the study's force interval.
#[derive(Debug, Clone, PartialEq)]
pub struct Sources {
    /// The ranges that enter the load model: (base name, lower, upper, unit).
    pub ranges: Vec<(String, f64, f64, String)>,
    /// The ranges of the model that do not enter the chosen load model (base names).
    pub not_entering: Vec<String>,
    /// The allowance (N).
    pub allowance: f64,
    /// True when the PipelineForce reads a force table (its envelope is the uncertainty:
    /// no box, no allowance).
    pub force_table: bool,
}

/// The budget of a study.
#[derive(Debug, Clone, PartialEq)]
pub struct Budget {
    /// Everything first, then the sources, then the damping cases.
    pub rows: Vec<Row>,
    /// What the cases switch off.
    pub sources: Sources,
    /// Wall time of the extra cases (s).
    pub seconds: f64,
}

impl Budget {
    /// The row of case `id`.
    pub fn row(&self, id: &str) -> Option<&Row> {
        self.rows.iter().find(|r| r.case.id == id)
    }
}

/// The last setting of `name` in `settings` as a real, the error naming it.
fn real(settings: &[(String, String)], component: &str, name: &str) -> Result<f64> {
    Named(settings.to_vec())
        .real(name)
        .map_err(|e| Error::parameters(component, e))
}

/// " unit", or nothing for a dimensionless quantity.
fn spaced(unit: &str) -> String {
    if unit.is_empty() {
        String::new()
    } else {
        format!(" {unit}")
    }
}

/// A shortest round-trip number as a setting's text.
fn text(x: f64) -> String {
    format!("{x:?}")
}

/// The cases of the budget for the study's settings of the two components: everything,
/// then each source alone (not for a force table), the force process's assumptions and the
/// boom's damping.
pub fn cases(boom: &[(String, String)], pf: &[(String, String)]) -> Result<(Vec<Case>, Sources)> {
    let params = PipelineParams::from_parameters(&Named(pf.to_vec()))
        .map_err(|e| Error::parameters(PF, e))?;
    let allowance = real(pf, PF, ALLOWANCE)?;
    let read = read_ranges(pf, &params)?;
    let table = !params.force_table.is_empty();
    let mut out = vec![Case {
        label: "everything (the study)".into(),
        id: "everything".into(),
        kind: Kind::Everything,
        settings: vec![],
    }];
    if !table {
        out.extend(source_cases(&read, allowance));
    }
    out.extend(process_cases(pf, table)?);
    out.extend(damping_cases(boom)?);
    Ok((
        out,
        Sources {
            ranges: read.ranges,
            not_entering: read.not_entering,
            allowance,
            force_table: table,
        },
    ))
}

/// The PipelineForce's ranges as the budget reads them.
struct ReadRanges {
    /// The ranges that enter the load model: (base name, lower, upper, unit).
    ranges: Vec<(String, f64, f64, String)>,
    /// The ranges that do not enter it although they are wide (base names).
    not_entering: Vec<String>,
    /// Each range's settings that collapse it to its midpoint, by base name.
    collapse: Vec<(&'static str, [Setting; 2])>,
}

/// A PipelineForce setting of `name` to `x`.
fn pf_setting(name: String, x: f64) -> Setting {
    Setting::new(PF, name, text(x))
}

/// The setting that removes the allowance.
fn no_allowance() -> Setting {
    pf_setting(ALLOWANCE.to_string(), 0.0)
}

/// "halved" or "doubled", as `factor` is below 1 or not.
fn halved_or_doubled(factor: f64) -> &'static str {
    if factor < 1.0 {
        "halved"
    } else {
        "doubled"
    }
}

/// Reads every range of the PipelineForce's settings `pf` (`params`: them read): which enter
/// the load model, which do not, and the settings collapsing each.
fn read_ranges(pf: &[(String, String)], params: &PipelineParams) -> Result<ReadRanges> {
    let entering = params.entering_ranges();
    let mut read = ReadRanges {
        ranges: Vec::new(),
        not_entering: Vec::new(),
        collapse: Vec::new(),
    };
    for (name, unit) in RANGES {
        let (lo, hi) = (
            real(pf, PF, &format!("{name}_lower"))?,
            real(pf, PF, &format!("{name}_upper"))?,
        );
        let mid = 0.5 * (lo + hi);
        read.collapse.push((
            name,
            [
                pf_setting(format!("{name}_lower"), mid),
                pf_setting(format!("{name}_upper"), mid),
            ],
        ));
        if entering.contains(&name) {
            let unit = if unit == "1" { "" } else { unit };
            read.ranges
                .push((name.to_string(), lo, hi, unit.to_string()));
        } else if lo != hi && params.force_table.is_empty() {
            read.not_entering.push(name.to_string());
        }
    }
    Ok(read)
}

/// The sources alone: the allowance alone, the physical ranges alone, each range alone and
/// no uncertainty (`allowance`: its value, N).
fn source_cases(read: &ReadRanges, allowance: f64) -> Vec<Case> {
    // every range collapsed but `keep`
    let all_but = |keep: Option<&str>| -> Vec<Setting> {
        read.collapse
            .iter()
            .filter(|(n, _)| Some(*n) != keep)
            .flat_map(|(_, s)| s.iter().cloned())
            .collect()
    };
    let mut out = vec![
        Case {
            label: format!("the allowance alone ({ALLOWANCE} = {allowance} N)"),
            id: "allowance".into(),
            kind: Kind::Sources,
            settings: all_but(None),
        },
        Case {
            label: format!(
                "the physical ranges alone ({}), no allowance",
                read.ranges
                    .iter()
                    .map(|r| r.0.as_str())
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
            id: "physical".into(),
            kind: Kind::Sources,
            settings: vec![no_allowance()],
        },
    ];
    for (name, lo, hi, unit) in &read.ranges {
        let mut settings = all_but(Some(name));
        settings.push(no_allowance());
        out.push(Case {
            label: format!("{name} alone [{lo}, {hi}]{}", spaced(unit)),
            id: format!("range:{name}"),
            kind: Kind::Sources,
            settings,
        });
    }
    let mut settings = all_but(None);
    settings.push(no_allowance());
    out.push(Case {
        label: "no uncertainty: the nominal load alone (every range at its midpoint, no allowance)"
            .into(),
        id: "midpoint".into(),
        kind: Kind::Sources,
        settings,
    });
    out
}

/// The force process's own assumptions, set for both components (they must agree): the
/// bends' loads one process (also with the physical ranges alone, not for a force `table`), the
/// correlation time halved and doubled.
fn process_cases(pf: &[(String, String)], table: bool) -> Result<Vec<Case>> {
    let both = |name: &str, x: f64| [BOOM, PF].map(|c| Setting::new(c, name, text(x)));
    let loads = crate::naming::count_word(
        PipelineParams::from_parameters(&Named(pf.to_vec()))
            .map_err(|e| Error::parameters(PF, e))?
            .pipe
            .length
            .len(),
    );
    let mut out = Vec::new();
    if !table {
        let mut settings = vec![no_allowance()];
        settings.extend(both(CORR_CROSS, 1.0));
        out.push(Case {
            label: format!("the physical ranges alone, no allowance, the {loads} loads one process (corr_cross = 1, as the section balance makes them)"),
            id: "physical:corr_cross=1".into(),
            kind: Kind::Process,
            settings,
        });
    }
    out.push(Case {
        label: format!("everything, the {loads} loads one process (corr_cross = 1)"),
        id: "corr_cross=1".into(),
        kind: Kind::Process,
        settings: both(CORR_CROSS, 1.0).to_vec(),
    });
    let corr_time = real(pf, PF, CORR_TIME)?;
    for factor in [0.5, 2.0] {
        out.push(Case {
            label: format!(
                "everything, the correlation time {} ({} s)",
                halved_or_doubled(factor),
                factor * corr_time
            ),
            id: format!("corr_time:{factor}"),
            kind: Kind::Process,
            settings: both(CORR_TIME, factor * corr_time).to_vec(),
        });
    }
    Ok(out)
}

/// The boom's damping halved and doubled (`boom`: its settings).
fn damping_cases(boom: &[(String, String)]) -> Result<Vec<Case>> {
    [0.5, 2.0]
        .into_iter()
        .map(|factor| {
            Ok(Case {
                label: format!(
                    "everything, the boom's damping {}",
                    halved_or_doubled(factor)
                ),
                id: format!("damping:{factor}"),
                kind: Kind::Damping,
                settings: damping_scaled(boom, factor)?,
            })
        })
        .collect()
}

/// The Boom settings that scale its damping by `factor`: the joint dampers c[2..N+1]
/// (damping_model = 0), or the α in use of C = α M (damping_model = 1: damping_alpha set to
/// factor × α, the target ratio cleared, so that α may exceed what a ratio below 1 gives).
fn damping_scaled(boom: &[(String, String)], factor: f64) -> Result<Vec<Setting>> {
    let params = boom_model::params::BoomParams::from_parameters(&Named(boom.to_vec()))
        .map_err(|e| Error::parameters(BOOM, e))?;
    let set = |name: String, x: f64| Setting::new(BOOM, name, text(x));
    if params.damping_model == boom_model::params::DampingModel::Joints {
        return Ok((2..=params.sections() + 1)
            .map(|i| set(format!("c[{i}]"), factor * params.damping[i - 1]))
            .collect());
    }
    let alpha = crate::at_pose::AtPose::of(&params)?.mass_damping_alpha;
    Ok(vec![
        set("damping_alpha".into(), factor * alpha),
        set("damping_ratio_target".into(), 0.0),
    ])
}

/// The columns a budget case records from its bounds run of a boom of `sections` sections.
fn columns(sections: usize) -> Vec<String> {
    let mut q: Vec<String> = (2..=sections + 1).map(|i| format!("theta[{i}]")).collect();
    q.push("tip".into());
    q.iter()
        .flat_map(|q| ["lower", "mid", "upper"].map(|k| column(q, k)))
        .collect()
}

/// The steady pumping at the default pose for the study's settings `overrides` (None with a
/// force table): the envelope's point, as the study's steady-pumping section computes it.
pub fn steady(
    spec: &SystemSpec,
    cache: &FmuCache,
    overrides: &[Setting],
) -> Result<Option<PointResult>> {
    let env = crate::envelope::study_default_run(spec, cache, overrides)?;
    steady_of(&env)
}

/// The steady pumping at the default pose of an envelope run (None with a force table).
pub fn steady_of(env: &crate::envelope::Run) -> Result<Option<PointResult>> {
    let pf = PipelineParams::from_parameters(&Named(env.case().pf.clone()))
        .map_err(|e| Error::parameters(PF, e))?;
    if !pf.force_table.is_empty() {
        return Ok(None);
    }
    // the ellipsoid's steady state alone (a study computes its per-stroke bound itself)
    let case = crate::envelope::evaluate::Case {
        per_stroke: None,
        structure: None,
        ..env.case().clone()
    };
    Ok(Some(crate::envelope::evaluate::evaluate(
        &case,
        &env.default_point(),
        false,
    )?))
}

/// The first mode's damping ratio of the Boom with `overrides`.
fn first_mode_damping(spec: &SystemSpec, cache: &FmuCache, overrides: &[Setting]) -> Result<f64> {
    let params = crate::worst_case::boom_params(spec, cache, overrides)?;
    Ok(crate::at_pose::modes(&params, false).map_err(Error::Model)?[0].damping)
}

/// The study's figures (`everything`: its bounds run and steady state) and every other case
/// computed on `jobs` threads, each as a separate study with its settings would compute it.
pub fn compute(
    spec: &SystemSpec,
    cache: &FmuCache,
    overrides: &[Setting],
    run: &RunOptions,
    everything: (&Series, Option<&PointResult>),
    jobs: usize,
) -> Result<Budget> {
    let started = std::time::Instant::now();
    let boom = component_settings(spec, cache, BOOM, overrides)?;
    let pf = component_settings(spec, cache, PF, overrides)?;
    let (cases, sources) = cases(&boom, &pf)?;
    let sections = crate::worst_case::boom_params(spec, cache, overrides)?.sections();
    let pool = crate::error::thread_pool(jobs)?;
    let rows: Vec<Row> = pool.install(|| {
        cases
            .into_par_iter()
            .map(|case| {
                cosim::interrupt::check()?;
                let mut settings = overrides.to_vec();
                settings.extend(case.settings.iter().cloned());
                let zeta1 = first_mode_damping(spec, cache, &settings)?;
                let (from_rest, steady) = if case.kind == Kind::Everything {
                    (FromRest::of(everything.0, sections)?, everything.1.cloned())
                } else {
                    let bounds = deterministic_run(&settings, true);
                    let series = run_once(spec, cache, &bounds, run, &columns(sections))
                        .map_err(|e| Error::run(format!("budget, {}", case.label), e))?;
                    (
                        FromRest::of(&series, sections)?,
                        steady(spec, cache, &settings)?,
                    )
                };
                Ok(Row {
                    case,
                    zeta1,
                    from_rest,
                    steady,
                })
            })
            .collect::<Result<_>>()
    })?;
    Ok(Budget {
        rows,
        sources,
        seconds: started.elapsed().as_secs_f64(),
    })
}

/// `budget.csv`: one row per case; `settings` holds the case's settings on top of the
/// study's as `component.variable=value` joined by `;` (pass each as `--param` to reproduce
/// the row as a study of its own); `share_*` is the case's tip half-width over the study's;
/// the quoted `label` (which may hold commas) comes last.
pub fn csv(b: &Budget) -> String {
    let mut s = String::from("case,settings,zeta1,rest_tip_lower_m,rest_tip_upper_m,rest_tip_half_width_m,rest_tip_mid_amplitude_m");
    let sections = b
        .rows
        .first()
        .map_or(0, |r| r.from_rest.rod_half_width.len());
    for j in 2..=sections + 1 {
        s.push_str(&format!(",rest_half_width_theta{j}_deg"));
    }
    s.push_str(",steady_tip_half_width_m,steady_tip_mid_amplitude_m,steady_tip_bound_m");
    for j in 2..=sections + 1 {
        s.push_str(&format!(",steady_half_width_theta{j}_deg"));
    }
    s.push_str(",share_rest,share_steady,label\n");
    let all = b.row("everything");
    let num = |x: f64| format!("{x:?}");
    for r in &b.rows {
        let f = &r.from_rest;
        let mut cells = vec![
            r.case.id.clone(),
            r.case
                .settings
                .iter()
                .map(|s| format!("{}.{}={}", s.component, s.variable, s.value))
                .collect::<Vec<_>>()
                .join(";"),
            num(r.zeta1),
            num(f.tip.0),
            num(f.tip.1),
            num(f.tip_half_width),
            num(f.tip_mid_amplitude),
        ];
        cells.extend(f.rod_half_width.iter().map(|x| num(*x)));
        match &r.steady {
            Some(st) => {
                cells.extend([st.tip_half_width, st.tip_mid_amplitude, st.tip_bound].map(num));
                // no bounds at the pose: a NaN per rod, as the envelope's rows
                match st.rod_half_width.len() {
                    0 => cells.extend((0..sections).map(|_| num(f64::NAN))),
                    _ => cells.extend(st.rod_half_width.iter().map(|x| num(*x))),
                }
            }
            None => cells.extend((0..3 + sections).map(|_| String::new())),
        }
        let share = |x: f64, y: Option<f64>| y.map(|y| num(x / y)).unwrap_or_default();
        cells.push(share(
            f.tip_half_width,
            all.map(|a| a.from_rest.tip_half_width),
        ));
        cells.push(match (&r.steady, all.and_then(|a| a.steady.as_ref())) {
            (Some(st), Some(a)) => num(st.tip_half_width / a.tip_half_width),
            _ => String::new(),
        });
        cells.push(format!("\"{}\"", r.case.label.replace('"', "'")));
        s.push_str(&cells.join(","));
        s.push('\n');
    }
    s
}

/// A percentage of the study's half-width, or "—".
fn percent(x: f64, of: f64) -> String {
    if of > 0.0 && x.is_finite() {
        format!("{:.0} %", 100.0 * x / of)
    } else {
        "—".into()
    }
}

/// The budget as a Markdown table of the tip (from rest and in steady pumping), with what
/// the sources are.
pub fn tip_md(b: &Budget, stop: f64) -> String {
    let Some(all) = b.row("everything") else {
        return String::new();
    };
    let mut s = String::new();
    if b.sources.force_table {
        s.push_str("The force table's envelope is the uncertainty (no parameter box, no allowance): no source budget; the damping cases follow.\n\n");
    } else {
        s.push_str(&format!(
            "What the bound rests on: the force radius at every time is the exact range of each section's force over the box of {} (each `_lower`/`_upper` pair of the PipelineForce; typical ranges, not measured on this pump — see its model description), and at least the allowance `{ALLOWANCE}` = {} N, an engineering allowance for what the model leaves out, not derived from anything. The bound is exact for the interval process: every force history F_mid + F_rad·u whose normalised deviation u lies in the ellipsoid of the correlation exp(−|τ|/ℓ) in time (`corr_time` ℓ) and `corr_cross` between the {} loads — the force at each time anywhere in its exact range, changing from time to time as fast as ℓ allows. Both correlations are assumptions, not derived (rows below). It is not a bound on the box's fixed-parameter histories: a constant-parameter load swings through its whole range within each changeover, which the ellipsoid counts as a large deviation (the box check below runs them).{}\n\n",
            b.sources.ranges
                .iter()
                .map(|(n, lo, hi, u)| format!("{n} [{lo}, {hi}]{}", spaced(u)))
                .collect::<Vec<_>>()
                .join(", "),
            b.sources.allowance,
            crate::naming::count_word(all.from_rest.rod_half_width.len()),
            if b.sources.not_entering.is_empty() {
                String::new()
            } else {
                format!(
                    " The ranges of {} do not enter the load model chosen (force_model) and carry nothing.",
                    b.sources.not_entering.join(", ")
                )
            }
        ));
    }
    s.push_str(&format!(
        "| case | ζ₁ | tip bound from rest, {stop} s (m) | tip half-width from rest (m) | share | tip half-width, steady pumping (m) | share | tip bound, steady pumping (m) |\n|---|---|---|---|---|---|---|---|\n"
    ));
    let all_steady = all.steady.as_ref().map(|s| s.tip_half_width);
    for r in &b.rows {
        let f = &r.from_rest;
        let (hw, bound) = match &r.steady {
            Some(st) => (
                format!("±{:.4}", st.tip_half_width),
                format!("±{:.4}", st.tip_bound),
            ),
            None => ("—".into(), "—".into()),
        };
        s.push_str(&format!(
            "| {} | {:.2} % | [{:.4}, {:.4}] | ±{:.4} | {} | {hw} | {} | {bound} |\n",
            r.case.label,
            100.0 * r.zeta1,
            f.tip.0,
            f.tip.1,
            f.tip_half_width,
            percent(f.tip_half_width, all.from_rest.tip_half_width),
            match (&r.steady, all_steady) {
                (Some(st), Some(a)) => percent(st.tip_half_width, a),
                _ => "—".into(),
            },
        ));
    }
    s.push_str("\nThe half-widths of the sources do not add and are not a decomposition: each row is the bound the study would give with that source alone (the radius is the larger of the exact range and the allowance, so the sources overlap; together they give at most the sum of their half-widths). The table says which source sets the bound. Each row is a study of its own: `budget.csv` gives its settings (`--param` each).\n\n");
    s
}

/// The rods' half-widths of every case as a Markdown table.
pub fn rods_md(b: &Budget) -> String {
    let last = b
        .rows
        .first()
        .map_or(1, |r| r.from_rest.rod_half_width.len() + 1);
    let mut s = format!("| case | from rest: rods 2–{last} half-width (deg) | steady pumping: rods 2–{last} half-width (deg) |\n|---|---|---|\n");
    let list = |x: &[f64]| {
        x.iter()
            .map(|v| format!("{v:.3}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    for r in &b.rows {
        s.push_str(&format!(
            "| {} | {} | {} |\n",
            r.case.label,
            list(&r.from_rest.rod_half_width),
            r.steady
                .as_ref()
                .map(|st| list(&st.rod_half_width))
                .unwrap_or_else(|| "—".into())
        ));
    }
    s
}

/// "the physical sources alone would give ±P m, the allowance alone ±A m" for the tip from
/// rest (`steady` false) or in steady pumping; empty with a force table.
pub fn of_which(b: &Budget, steady: bool) -> String {
    let hw = |id: &str| {
        b.row(id).and_then(|r| {
            if steady {
                r.steady.as_ref().map(|s| s.tip_half_width)
            } else {
                Some(r.from_rest.tip_half_width)
            }
        })
    };
    match (hw("physical"), hw("allowance")) {
        (Some(p), Some(a)) => format!(
            "the physical sources alone would give ±{p:.4} m, the allowance {ALLOWANCE} = {} N alone ±{a:.4} m",
            b.sources.allowance
        ),
        _ => String::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn starts(md: &str) -> Vec<(String, String)> {
        let text = std::fs::read_to_string(
            std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("../modelDescription")
                .join(md),
        )
        .unwrap();
        fmi_description::ModelDescription::parse(&text)
            .unwrap()
            .variables
            .into_iter()
            .filter_map(|v| Some((v.name, v.start?)))
            .collect()
    }

    /// The default case's budget: the allowance alone collapses every range, a range alone
    /// collapses the others and drops the allowance; the damping cases scale c[2..7].
    #[test]
    fn the_cases_switch_the_sources_off_by_their_settings() {
        let (boom, pf) = (starts("Boom.xml"), starts("PipelineForce.xml"));
        let (cases, sources) = cases(&boom, &pf).unwrap();
        assert!(!sources.force_table);
        assert_eq!(sources.allowance, 1000.0);
        let names: Vec<&str> = sources.ranges.iter().map(|r| r.0.as_str()).collect();
        assert_eq!(names, ["density", "flow", "changeover_time", "flow_stall"]);
        assert_eq!(sources.not_entering, ["p_outlet", "friction"]);
        let ids: Vec<&str> = cases.iter().map(|c| c.id.as_str()).collect();
        assert_eq!(
            ids,
            [
                "everything",
                "allowance",
                "physical",
                "range:density",
                "range:flow",
                "range:changeover_time",
                "range:flow_stall",
                "midpoint",
                "physical:corr_cross=1",
                "corr_cross=1",
                "corr_time:0.5",
                "corr_time:2",
                "damping:0.5",
                "damping:2"
            ]
        );
        let settings = |id: &str| &cases.iter().find(|c| c.id == id).unwrap().settings;
        let get = |id: &str, name: &str| {
            settings(id)
                .iter()
                .find(|s| s.variable == name)
                .map(|s| (s.component.clone(), s.value.clone()))
        };
        let pf_value = |v: &str| Some(("pf".to_string(), v.to_string()));
        assert_eq!(get("allowance", "changeover_time_lower"), pf_value("0.25"));
        assert_eq!(get("allowance", "changeover_time_upper"), pf_value("0.25"));
        assert_eq!(get("allowance", "radius_floor"), None);
        assert_eq!(get("physical", "radius_floor"), pf_value("0.0"));
        assert_eq!(get("physical", "density_lower"), None);
        assert_eq!(get("range:density", "density_lower"), None);
        assert_eq!(get("range:density", "flow_lower"), pf_value("60.0"));
        assert_eq!(get("range:density", "radius_floor"), pf_value("0.0"));
        assert_eq!(get("midpoint", "flow_stall_upper"), pf_value("0.9"));
        assert_eq!(
            get("damping:0.5", "c[2]"),
            Some(("boom".into(), "44000.0".into()))
        );
        assert_eq!(
            get("damping:2", "c[7]"),
            Some(("boom".into(), "3000.0".into()))
        );
        let corr = |id: &str, name: &str| {
            settings(id)
                .iter()
                .filter(|s| s.variable == name)
                .map(|s| format!("{}={}", s.component, s.value))
                .collect::<Vec<_>>()
        };
        assert_eq!(corr("corr_time:2", "corr_time"), ["boom=4.0", "pf=4.0"]);
        assert_eq!(
            corr("physical:corr_cross=1", "corr_cross"),
            ["boom=1.0", "pf=1.0"]
        );
        assert_eq!(corr("physical:corr_cross=1", "radius_floor"), ["pf=0.0"]);
    }
}
