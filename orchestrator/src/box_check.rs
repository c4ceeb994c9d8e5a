//! The box check: the responses to the PipelineForce's own fixed-parameter loads, held
//! against the study's bound.
//!
//! The bound is exact for the interval process F_mid + F_rad·u, u in the ellipsoid of the
//! force correlation: the force at each time anywhere in the exact range of the parameter
//! box, changing between times as the correlation time allows. A load whose parameters stay
//! fixed — one pump, one concrete — is a member of the box at every time but not
//! necessarily of the ellipsoid: within each changeover it sweeps its whole range in a
//! fraction of a second, which the ellipsoid counts as a large deviation. So whether the
//! bound contains the box's own loads is a question the bound does not answer; this check
//! runs them. Points: every range that enters the load model at its two ends, the changeover
//! time (in which the load is not monotone) at [`CHANGEOVER_VALUES`] values, the other
//! ranges at their midpoints and no allowance; each point's load is computed by the
//! PipelineForce itself. From rest each is a co-simulation of the study's system (the
//! Boom's midpoint output is the response to the load, the bounds off) on the study's
//! grid; in steady pumping the periodic state of the Boom's midpoint under the point's
//! stroke ([`boom_model::steady::steady_midpoint`]) against the study's own bound phase by
//! phase. A sampled check, not a proof: the grid in the changeover time is finite.

use crate::envelope::evaluate::{prepare, Point, Prepared};
use crate::error::{Error, Result};
use crate::naming::component_settings;
use crate::naming::PF;
use crate::study::{column, deterministic_run, run_once};
use cosim::fmu_cache::FmuCache;
use cosim::master::RunOptions;
use cosim::series::Series;
use cosim::settings::Setting;
use cosim::ssp::SystemSpec;
use model_params::{Named, Parameters};
use pipeline_force_model::params::{PipelineParams, ALLOWANCE, RANGES};
use rayon::prelude::*;

/// The number of changeover times of the box's grid (its ends included).
pub const CHANGEOVER_VALUES: usize = 11;

/// Where the box's responses come nearest the bound (or go furthest beyond it).
#[derive(Debug, Clone, PartialEq)]
pub struct Reach {
    /// The quantity (`tip`, `theta[3]`, …) and its unit.
    pub quantity: (String, &'static str),
    /// |response − bound's midpoint| / half-width: above 1 outside the bound.
    pub coverage: f64,
    /// The half-width of the bound there (the quantity's unit).
    pub half_width: f64,
    /// When: the time from rest, or the time into the stroke in steady pumping (s).
    pub time: f64,
    /// The point of the box.
    pub point: String,
}

/// The box's responses against the bound over one computation (from rest or steady).
#[derive(Debug, Clone, PartialEq)]
pub struct Containment {
    /// How many points of the box leave the bound somewhere (beyond 1e-9 of the largest
    /// half-width of a quantity).
    pub outside: usize,
    /// The largest coverage over all points, quantities and times (where the half-width is
    /// above 1e-9 of its largest).
    pub worst: Reach,
    /// The tip's responses over all points: (smallest, largest) (m).
    pub tip: (f64, f64),
}

/// The check of a study.
#[derive(Debug, Clone, PartialEq)]
pub struct BoxCheck {
    /// The points, described.
    pub points: Vec<String>,
    /// From rest over the study's run.
    pub rest: Containment,
    /// In steady pumping at the default pose.
    pub steady: Containment,
    /// Wall time of the check (s).
    pub seconds: f64,
}

impl BoxCheck {
    /// True when every point stays inside the bound from rest and in steady pumping.
    pub fn passed(&self) -> bool {
        self.rest.outside == 0 && self.steady.outside == 0
    }
}

/// The quantities checked on a boom of `sections` sections: rods 2..N+1 (deg) and the tip
/// (m), last.
fn quantities(sections: usize) -> Vec<(String, &'static str)> {
    let mut q: Vec<(String, &'static str)> = (2..=sections + 1)
        .map(|i| (format!("theta[{i}]"), "deg"))
        .collect();
    q.push(("tip".into(), "m"));
    q
}

/// A point of the box: its description and its settings (component, variable, value).
type BoxPoint = (String, Vec<Setting>);

/// The points of the box for the study's PipelineForce settings: (description, settings).
/// None with a force table (its envelope is the uncertainty: there is no box).
fn points(pf: &[(String, String)]) -> Result<Option<Vec<BoxPoint>>> {
    let params = PipelineParams::from_parameters(&Named(pf.to_vec()))
        .map_err(|e| Error::parameters(PF, e))?;
    if !params.force_table.is_empty() {
        return Ok(None);
    }
    let entering = params.entering_ranges();
    let named = Named(pf.to_vec());
    let mut axes: Vec<(&str, Vec<f64>)> = Vec::new();
    for (name, _) in RANGES {
        let value = |end: &str| {
            named
                .real(&format!("{name}_{end}"))
                .map_err(|e| Error::parameters(PF, e))
        };
        let (lo, hi) = (value("lower")?, value("upper")?);
        let values = if !entering.contains(&name) {
            vec![0.5 * (lo + hi)]
        } else if lo == hi {
            vec![lo]
        } else if name == "changeover_time" {
            (0..CHANGEOVER_VALUES)
                .map(|k| {
                    if k + 1 == CHANGEOVER_VALUES {
                        hi
                    } else {
                        lo + (hi - lo) * k as f64 / (CHANGEOVER_VALUES - 1) as f64
                    }
                })
                .collect()
        } else {
            vec![lo, hi]
        };
        axes.push((name, values));
    }
    let mut out = vec![(String::new(), vec![])];
    for (name, values) in &axes {
        let mut next = Vec::with_capacity(out.len() * values.len());
        for (text, settings) in &out {
            for x in values {
                let mut s: Vec<Setting> = settings.clone();
                for end in ["lower", "upper"] {
                    s.push(Setting::new(PF, format!("{name}_{end}"), format!("{x:?}")));
                }
                let text = if values.len() > 1 || entering.contains(name) {
                    let sep = if text.is_empty() { "" } else { ", " };
                    format!("{text}{sep}{name} {x}")
                } else {
                    text.clone()
                };
                next.push((text, s));
            }
        }
        out = next;
    }
    for (_, s) in &mut out {
        s.push(Setting::new(PF, ALLOWANCE, "0.0"));
    }
    Ok(Some(out))
}

/// The one that reaches further.
fn worse(a: Reach, b: Reach) -> Reach {
    if b.coverage > a.coverage {
        b
    } else {
        a
    }
}

/// One point's responses against the bound: (leaves it, where it reaches furthest, tip
/// range).
type PointCheck = (bool, Reach, (f64, f64));

/// Holds `value(k, q)` of `point` against the bound (mid, half-width) `bound(k, q)` over
/// `steps` times `time(k)` for the `quantities` ([`quantities`]); `largest[q]` is the
/// quantity's largest half-width.
fn contain(
    (point, quantities): (&str, &[(String, &'static str)]),
    steps: usize,
    time: impl Fn(usize) -> f64,
    value: impl Fn(usize, usize) -> f64,
    bound: impl Fn(usize, usize) -> (f64, f64),
    largest: &[f64],
) -> PointCheck {
    let mut worst = Reach {
        quantity: quantities[0].clone(),
        coverage: f64::NEG_INFINITY,
        half_width: f64::NAN,
        time: f64::NAN,
        point: point.to_string(),
    };
    let mut outside = false;
    let tip = quantities.len() - 1;
    let mut tip_range = (f64::INFINITY, f64::NEG_INFINITY);
    for k in 0..steps {
        for (q, name) in quantities.iter().enumerate() {
            let (mid, hw) = bound(k, q);
            let v = value(k, q);
            let distance = if v.is_finite() {
                (v - mid).abs()
            } else {
                f64::INFINITY
            };
            let tol = 1e-9 * largest[q].max(1e-300);
            if !(distance - hw <= tol) {
                outside = true;
            }
            if hw > tol && distance / hw > worst.coverage {
                worst = Reach {
                    quantity: name.clone(),
                    coverage: distance / hw,
                    half_width: hw,
                    time: time(k),
                    point: point.to_string(),
                };
            }
            if q == tip {
                tip_range = (tip_range.0.min(v), tip_range.1.max(v));
            }
        }
    }
    (outside, worst, tip_range)
}

/// The study's settings `overrides`, its run and its bounds run: the box check, its points
/// on `jobs` threads (None with a force table): the box's points, the study's bound from rest
/// and in steady pumping, every point held against both, and their summaries.
pub fn compute(
    spec: &SystemSpec,
    cache: &FmuCache,
    overrides: &[Setting],
    run: &RunOptions,
    bounds: &Series,
    jobs: usize,
) -> Result<Option<BoxCheck>> {
    let started = std::time::Instant::now();
    let pf = component_settings(spec, cache, PF, overrides)?;
    let Some(points) = points(&pf)? else {
        return Ok(None);
    };
    let quantities = quantities(crate::worst_case::boom_params(spec, cache, overrides)?.sections());
    let rest = rest_bound(bounds, &quantities)?;
    // the study's bound in steady pumping, phase by phase (rad for the rods)
    let env = crate::envelope::study_default_run(spec, cache, overrides)?;
    let default = env.default_point();
    let own = prepare(env.case(), &default)?;
    let steady = steady_bound(&own, quantities.len())?;
    let study = Study {
        spec,
        cache,
        overrides,
        run,
        names: quantities.iter().map(|(q, _)| column(q, "mid")).collect(),
        quantities: quantities.clone(),
        env: &env,
        default: &default,
        step: own.stroke.step,
        rest,
        steady,
    };
    let pool = crate::error::thread_pool(jobs)?;
    let checked: Vec<(PointCheck, PointCheck)> = pool.install(|| {
        points
            .par_iter()
            .map(|(text, settings)| check_point(&study, text, settings))
            .collect::<Result<_>>()
    })?;
    Ok(Some(BoxCheck {
        points: points.into_iter().map(|(t, _)| t).collect(),
        rest: summary(&checked, |c| &c.0),
        steady: summary(&checked, |c| &c.1),
        seconds: started.elapsed().as_secs_f64(),
    }))
}

/// A bound over time: (mid, half-width) at step k of quantity q, and each quantity's
/// largest half-width.
struct Bound {
    /// (mid, half-width) by step, then quantity.
    at: Vec<Vec<(f64, f64)>>,
    /// The largest half-width of each quantity.
    largest: Vec<f64>,
}

impl Bound {
    /// The bound of `at` (by step, then quantity) over `quantities` quantities.
    fn new(at: Vec<Vec<(f64, f64)>>, quantities: usize) -> Bound {
        let largest = (0..quantities)
            .map(|q| at.iter().map(|r| r[q].1).fold(0.0, f64::max))
            .collect();
        Bound { at, largest }
    }
}

/// The study's bound from rest, column by column of its bounds run.
fn rest_bound(bounds: &Series, quantities: &[(String, &str)]) -> Result<Bound> {
    let cols: Vec<[usize; 3]> = quantities
        .iter()
        .map(|(q, _)| {
            Ok([
                bounds.col(&column(q, "lower"))?,
                bounds.col(&column(q, "upper"))?,
                bounds.col(&column(q, "mid"))?,
            ])
        })
        .collect::<Result<_>>()?;
    let at = bounds
        .rows
        .iter()
        .map(|r| {
            cols.iter()
                .map(|&[lo, hi, _]| (0.5 * (r[lo] + r[hi]), 0.5 * (r[hi] - r[lo])))
                .collect()
        })
        .collect();
    Ok(Bound::new(at, quantities.len()))
}

/// A rod's value `x` in degrees (quantity `q` of [`quantities`], the tip last at `tip`);
/// the tip's as it is.
fn rod_deg(q: usize, x: f64, tip: usize) -> f64 {
    if q < tip {
        x.to_degrees()
    } else {
        x
    }
}

/// The study's bound in steady pumping at its own point, phase by phase (deg for the rods).
fn steady_bound(own: &Prepared, quantities: usize) -> Result<Bound> {
    let steady = own.steady_state()?;
    let at = steady
        .phases
        .iter()
        .map(|phase| {
            (0..quantities)
                .map(|q| {
                    let (m, h) = phase[q];
                    (rod_deg(q, m, quantities - 1), rod_deg(q, h, quantities - 1))
                })
                .collect()
        })
        .collect();
    Ok(Bound::new(at, quantities))
}

/// What every point of the box is checked against: the study's system, settings and run,
/// its envelope run at the default point, and its bounds from rest and in steady pumping.
struct Study<'a> {
    spec: &'a SystemSpec,
    cache: &'a FmuCache,
    overrides: &'a [Setting],
    run: &'a RunOptions,
    /// The recorded columns: every quantity's midpoint.
    names: Vec<String>,
    /// The quantities checked ([`quantities`]).
    quantities: Vec<(String, &'static str)>,
    env: &'a crate::envelope::Run,
    default: &'a Point,
    /// The steady state's step (s).
    step: f64,
    rest: Bound,
    steady: Bound,
}

/// One point of the box (`text`, its `settings`) against the study's bound from rest (a
/// co-simulation) and in steady pumping (its steady state).
fn check_point(
    study: &Study,
    text: &str,
    settings: &[Setting],
) -> Result<(PointCheck, PointCheck)> {
    cosim::interrupt::check()?;
    let mut s = study.overrides.to_vec();
    s.extend(settings.iter().cloned());
    let cosim = deterministic_run(&s, false);
    let series = run_once(study.spec, study.cache, &cosim, study.run, &study.names)
        .map_err(|e| Error::run(format!("box check, {text}"), e))?;
    let rest = contain(
        (text, &study.quantities),
        series.rows.len(),
        |k| series.times[k],
        |k, q| series.rows[k][q],
        |k, q| study.rest.at[k][q],
        &study.rest.largest,
    );
    let case = crate::envelope::evaluate::Case {
        pf: {
            let mut pf = study.env.case().pf.clone();
            pf.extend(
                settings
                    .iter()
                    .map(|s| (s.variable.clone(), s.value.clone())),
            );
            pf
        },
        ..study.env.case().clone()
    };
    let point = prepare(&case, study.default)?;
    let response = point.steady_midpoint()?;
    let tip = study.quantities.len() - 1;
    let steady = contain(
        (text, &study.quantities),
        response.len(),
        |k| (k + 1) as f64 * study.step,
        |k, q| rod_deg(q, response[k][q], tip),
        |k, q| study.steady.at[k][q],
        &study.steady.largest,
    );
    Ok((rest, steady))
}

/// The points' checks from rest or in steady pumping (`part` picks which), summed up.
fn summary(
    checked: &[(PointCheck, PointCheck)],
    part: impl Fn(&(PointCheck, PointCheck)) -> &PointCheck,
) -> Containment {
    let mut it = checked.iter().map(part);
    let first = it.next().expect("a box has a point").clone();
    let (mut outside, mut worst, mut tip) = (first.0 as usize, first.1, first.2);
    for (o, w, t) in it.cloned() {
        outside += o as usize;
        worst = worse(worst, w);
        tip = (tip.0.min(t.0), tip.1.max(t.1));
    }
    Containment {
        outside,
        worst,
        tip,
    }
}

/// The check as Markdown.
pub fn md(check: Option<&BoxCheck>) -> String {
    let Some(c) = check else {
        return "The force table's envelope is the uncertainty: there is no parameter box to check.\n".into();
    };
    let part = |name: &str, p: &Containment| {
        let w = &p.worst;
        format!(
            "| {name} | {} of {} | {:.3} of the half-width ({:.4} {}) at t = {:.2} s, {} ({}) | [{:.4}, {:.4}] |\n",
            p.outside,
            c.points.len(),
            w.coverage,
            w.half_width,
            w.quantity.1,
            w.time,
            w.quantity.0,
            w.point,
            p.tip.0,
            p.tip.1
        )
    };
    format!(
        "Box check: **{}** — the PipelineForce's own fixed-parameter loads ({} points: every range that enters at its ends, the changeover time at {CHANGEOVER_VALUES} values, no allowance; a sampled check, not a proof) against the bound. The bound is exact for the interval process, not for these loads: a load with fixed parameters sweeps its whole range within each changeover, a large deviation for the ellipsoid, so the bound need not contain it. {}\n\n| run | points leaving the bound | furthest reach: \\|response − midpoint\\| / half-width | tip response of the points (m) |\n|---|---|---|---|\n{}{}",
        if c.passed() { "PASS" } else { "FAIL" },
        c.points.len(),
        if c.passed() {
            "Here every point stays inside, from rest and in steady pumping."
        } else {
            "Here some do not: the bound does not cover every fixed-parameter load of the box (the allowance radius_floor, the correlation time and the damping set how far it does)."
        },
        part("from rest", &c.rest),
        part("steady pumping (time into the stroke)", &c.steady),
    )
}
