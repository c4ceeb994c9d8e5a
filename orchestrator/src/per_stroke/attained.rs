//! The per-stroke bound attained: for a quantity's upper bound, the pump history of its
//! strokes' parameters as the PipelineForce's loads, run through the FMUs, against the bound.
//!
//! From rest the history is written as a PipelineForce force table (`time,F2..F{N+1}`, N, one
//! row per communication point): the PipelineForce FMU alone reads it (its `F_mid` is the
//! table's value at every point), and the Boom FMU alone takes those forces as `F_mid`
//! along the pose's section axes (the linear model's fixed directions, `F_rad` = 0, bounds
//! off); its midpoint at the bound's time must meet the bound. In steady pumping the
//! history is every summed stroke, oldest first, ending at the bound's phase of the current
//! stroke (hundreds of thousands of points: the forces go to the Boom FMU directly, made as
//! the run goes, and the strokes' parameters are written instead of a table). Strokes that
//! do not load the quantity at that time (those after it) take the box's midpoint (with the
//! run's density).

use super::setup::Setup;
use super::{Attained, PerStroke, QuantityBound};
use crate::at_pose::section_angles;
use crate::error::{Error, Result};
use crate::naming::{BOOM, BOUNDS_ENABLED, DIR_X, DIR_Z, FORCE_TABLE, F_MID, PF, SAMPLE_ENABLED};
use crate::worst_case::{replay_alone, Grid};
use cosim::fmu_cache::FmuCache;
use cosim::master::RunOptions;
use cosim::settings::Setting;
use cosim::ssp::SystemSpec;
use pipeline_force_model::section::plug_force;

/// One quantity's bound against the FMUs' response to its attaining history.
#[derive(Debug, Clone, PartialEq)]
pub struct Replayed {
    /// `tip` or `theta[j]`.
    pub quantity: String,
    /// `m` or `deg`.
    pub unit: &'static str,
    /// True from rest, false in steady pumping.
    pub rest: bool,
    /// The time of the bound (s): from the start, or into the stroke.
    pub time: f64,
    /// The bound (upper).
    pub bound: f64,
    /// The Boom FMU's response there.
    pub response: f64,
    /// Half the bound's width, (upper − lower)/2 of the reported extremes.
    pub half_width: f64,
    /// |response − bound| / half-width.
    pub relative_error: f64,
    /// From rest: the largest |PipelineForce F_mid − table| over the run (N); NaN in
    /// steady pumping (no table).
    pub table_difference: f64,
    /// Communication steps run.
    pub steps: usize,
}

/// The parameters of every stroke `0..count` of a history: the attaining ones, the box's
/// midpoint for the others (the run's density when it is fixed for the run);
/// (changeover, stall, density).
fn stroke_parameters(setup: &Setup, e: &Attained, count: usize) -> Vec<(f64, f64, f64)> {
    let pump = &setup.pf.pump;
    let density = match e.strokes.first() {
        Some(s) if !setup.varying.density => s.density,
        _ => setup.pf.uncertain.density.mid(),
    };
    let nominal = (pump.changeover.mid(), pump.flow_stall.mid(), density);
    let mut out = vec![nominal; count];
    for s in &e.strokes {
        if s.stroke < count {
            out[s.stroke] = (s.changeover, s.flow_stall, s.density);
        }
    }
    out
}

/// The forces (N, bends 2..N+1) at time t of a stroke with parameters (t_c, s, ρ) and the
/// run's mean flow `flow` (m³/h): the PipelineForce's section load.
fn forces(setup: &Setup, (tc, s, rho): (f64, f64, f64), flow: f64, t: f64) -> Vec<f64> {
    let rate = setup.pf.pump.at(tc, s).flow_rate_derivative(t);
    setup
        .pf
        .pipe
        .length
        .iter()
        .map(|&l| plug_force(rho, flow / 3600.0, l, rate))
        .collect()
}

/// The from-rest history of `e` over the run: the forces at every communication point.
pub fn rest_history(setup: &Setup, run: &RunOptions, e: &Attained) -> Vec<(f64, Vec<f64>)> {
    let steps = cosim::master::step_count(run);
    let period = setup.pf.pump.stroke_period;
    let nominal = setup.pf.pump.nominal();
    let stroke_of = |t: f64| ((t - nominal.time_in_stroke(t)) / period).round() as usize;
    let last = run.start + steps as f64 * run.step;
    let parameters = stroke_parameters(setup, e, stroke_of(last) + 1);
    (0..=steps)
        .map(|n| {
            let t = run.start + n as f64 * run.step;
            (t, forces(setup, parameters[stroke_of(t)], e.flow, t))
        })
        .collect()
}

/// The steady history of `e`: every summed stroke, the oldest first, each of the period's
/// steps, up to the bound's phase of the current stroke (the forces at every step, N).
pub fn steady_history(setup: &Setup, b: &PerStroke, e: &Attained) -> Vec<Vec<f64>> {
    let (n, step) = b.period_steps;
    let strokes = b.strokes_summed;
    let parameters = stroke_parameters(setup, e, strokes);
    // step k: stroke `strokes − 1 − k / n` before the current one, at phase k mod n of the
    // period's own times (those the search used); the last step ends at the bound's time
    (0..(strokes - 1) * n + e.index + 1)
        .map(|k| {
            let before = strokes - 1 - k / n;
            forces(setup, parameters[before], e.flow, (k % n) as f64 * step)
        })
        .collect()
}

/// The force table text of a from-rest history (the PipelineForce format: `time`, then
/// `F2..F{N+1}`, as many as the history's forces).
pub fn force_table(q: &QuantityBound, e: &Attained, history: &[(f64, Vec<f64>)]) -> String {
    let bends = history.first().map_or(0, |(_, f)| f.len());
    let header: String = (2..bends + 2).map(|j| format!(",F{j}")).collect();
    let mut s = format!(
        "# per-stroke worst case of {}: the pump history (every stroke's changeover time and flow stall in their ranges, the run's mean flow {} m3/h) whose response reaches the upper bound {} {} at t = {} s from rest\ntime{header}\n",
        q.name, e.flow, e.value, q.unit, e.time
    );
    for (t, f) in history {
        s.push_str(&format!("{t:?}"));
        for x in f {
            s.push_str(&format!(",{x:?}"));
        }
        s.push('\n');
    }
    s
}

/// The steady history's strokes as CSV: one row per summed stroke, the oldest first (a
/// stroke that does not load the quantity at the bound's time, the current one before its
/// changeover, carries the box's midpoint and the run's density).
pub fn strokes_csv(setup: &Setup, q: &QuantityBound, e: &Attained, b: &PerStroke) -> String {
    let mut s = format!(
        "# per-stroke worst case of {} in steady pumping: the {} summed strokes (strokes_before 0 is the current one) whose responses sum to the upper bound {} {} at {} s into the current stroke; mean flow {} m3/h; a stroke that does not load it by then carries the box's midpoint (and the run's density)\nstrokes_before,changeover_time_s,flow_stall,density_kg_m3\n",
        q.name, b.strokes_summed, e.value, q.unit, e.time, e.flow
    );
    let parameters = stroke_parameters(setup, e, b.strokes_summed);
    for (before, (tc, stall, rho)) in parameters.iter().enumerate().rev() {
        s.push_str(&format!("{before},{tc:?},{stall:?},{rho:?}\n"));
    }
    s
}

/// The Boom's inputs of a replay that change: F_mid[2..=N+1] of a boom of `sections`
/// sections N.
fn boom_headers(sections: usize) -> Vec<String> {
    (2..sections + 2).map(|j| format!("{F_MID}[{j}]")).collect()
}

/// The column of `quantity`'s midpoint in the Boom.
fn mid_column(quantity: &str) -> String {
    crate::study::column(quantity, "mid")
}

/// The Boom FMU alone over `points` communication points of `step` from `start`, its
/// forces `force(k)` (bends 2..N+1) along the pose's axes (set once, as the inputs' start
/// values): the quantity's midpoint at the last point.
#[allow(clippy::too_many_arguments)]
fn boom_response<'f>(
    spec: &SystemSpec,
    cache: &FmuCache,
    overrides: &[Setting],
    setup: &Setup,
    quantity: &str,
    (start, step, points): (f64, f64, usize),
    force: &dyn Fn(usize) -> &'f [f64],
) -> Result<f64> {
    let mut o = overrides.to_vec();
    o.push(Setting::new(BOOM, BOUNDS_ENABLED, "false"));
    for (j, d) in (2..).zip(&setup.directions) {
        o.push(Setting::new(
            BOOM,
            format!("{DIR_X}[{j}]"),
            format!("{:?}", d[0]),
        ));
        o.push(Setting::new(
            BOOM,
            format!("{DIR_Z}[{j}]"),
            format!("{:?}", d[1]),
        ));
    }
    let out = replay_alone(
        spec,
        cache,
        BOOM,
        &o,
        &boom_headers(setup.sections()),
        Grid::Even(start, step, points),
        &mut |k, row| row.extend_from_slice(force(k)),
        &[mid_column(quantity)],
        &|k| k + 1 == points,
    )?;
    out.rows
        .last()
        .map(|r| r[0])
        .ok_or_else(|| Error::Check("the replay recorded nothing".into()))
}

/// The from-rest upper bound of `q` attained: its history as a force table through the
/// PipelineForce FMU, those forces through the Boom FMU.
pub fn replay_rest(
    spec: &SystemSpec,
    cache: &FmuCache,
    overrides: &[Setting],
    setup: &Setup,
    run: &RunOptions,
    q: &QuantityBound,
) -> Result<(Replayed, String)> {
    let e = &q.rest[1];
    let history = rest_history(setup, run, e);
    let table = force_table(q, e, &history);
    let file = tempfile::Builder::new()
        .prefix("boomsim-per-stroke-")
        .suffix(".csv")
        .tempfile()
        .map_err(|err| Error::Output(format!("a temporary force table: {err}")))?;
    std::fs::write(file.path(), &table)
        .map_err(|err| Error::Output(format!("{}: {err}", file.path().display())))?;
    // the PipelineForce alone, reading the table (its directions follow the pose's angles)
    let mut o = overrides.to_vec();
    o.push(Setting::new(
        PF,
        FORCE_TABLE,
        file.path().display().to_string(),
    ));
    o.push(Setting::new(PF, SAMPLE_ENABLED, "false"));
    let angles: Vec<f64> = section_angles(&setup.boom)?
        .into_iter()
        .map(f64::to_degrees)
        .collect();
    let sections = setup.sections();
    let headers: Vec<String> = (1..sections + 2)
        .map(|j| format!("section_angle[{j}]"))
        .collect();
    let columns: Vec<String> = (2..sections + 2)
        .map(|j| format!("pf.F_mid[{j}]"))
        .collect();
    let points = history.len();
    let pf = replay_alone(
        spec,
        cache,
        PF,
        &o,
        &headers,
        Grid::Even(run.start, run.step, points),
        &mut |_, row| row.extend_from_slice(&angles),
        &columns,
        &|_| true,
    )?;
    let table_difference = pf
        .rows
        .iter()
        .zip(&history)
        .flat_map(|(r, (_, f))| r.iter().zip(f).map(|(a, b)| (a - b).abs()))
        .fold(0.0, f64::max);
    let through_pf: Vec<&[f64]> = pf.rows.iter().map(|r| &r[..sections]).collect();
    let response = boom_response(
        spec,
        cache,
        overrides,
        setup,
        &q.name,
        (run.start, run.step, e.index + 1),
        &|k| through_pf[k],
    )?;
    Ok((
        replayed(
            q,
            true,
            e.time,
            e.value,
            response,
            table_difference,
            e.index,
        ),
        table,
    ))
}

/// The steady upper bound of `q` attained: every summed stroke, oldest first, through the
/// Boom FMU, ending at the bound's phase.
pub fn replay_steady(
    spec: &SystemSpec,
    cache: &FmuCache,
    overrides: &[Setting],
    setup: &Setup,
    b: &PerStroke,
    q: &QuantityBound,
) -> Result<Replayed> {
    let e = &q.steady[1];
    let history = steady_history(setup, b, e);
    let points = history.len() + 1;
    let response = boom_response(
        spec,
        cache,
        overrides,
        setup,
        &q.name,
        (0.0, b.period_steps.1, points),
        &|k| history[k.min(history.len() - 1)].as_slice(),
    )?;
    Ok(replayed(
        q,
        false,
        e.time,
        e.value,
        response,
        f64::NAN,
        points - 1,
    ))
}

/// The comparison of a replay with the bound.
fn replayed(
    q: &QuantityBound,
    rest: bool,
    time: f64,
    bound: f64,
    response: f64,
    table_difference: f64,
    steps: usize,
) -> Replayed {
    let ends = if rest { &q.rest } else { &q.steady };
    let half_width = 0.5 * (ends[1].value - ends[0].value).abs();
    Replayed {
        quantity: q.name.clone(),
        unit: q.unit,
        rest,
        time,
        bound,
        response,
        half_width,
        relative_error: (response - bound).abs() / half_width.max(f64::MIN_POSITIVE),
        table_difference,
        steps,
    }
}
