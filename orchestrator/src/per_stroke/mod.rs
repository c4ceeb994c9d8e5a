//! The per-stroke bound: the exact bound when every stroke of the pump has its own
//! changeover time and flow stall (and, if chosen, its own density) anywhere in their
//! ranges, independently of the other strokes; the mean flow (and the density, unless
//! chosen) fixed for the run anywhere in its range. `../shared/design/per-stroke.md`.
//!
//! The set of histories: the load of stroke k is the PipelineForce's section load with that
//! stroke's parameters p_k, −ρ l q̄ s_q'(t; p_k) at the stroke's own communication points
//! ([`pipeline_force_model::stroke`]). With the forces' directions fixed at the pose (the
//! linear model about it, as in steady pumping), every output is
//! y(t_n) = Σ_k c_k(t_n; p_k), c_k = −ρ q̄ Σ_i h(n − m_i) s_q'(t_{m_i}; p_k), with h the
//! Boom's response to the load shape l held over one step ([`boom_model::impulse`]) and
//! m_i the stroke's points. The maximum over all sequences of a sum of terms that each
//! depend on their own stroke's parameters is the sum of the maxima:
//! Y_U(t_n) = Σ_k max_p c_k(t_n; p), Y_L likewise; the run's ρ q̄ (> 0) is a common factor,
//! so its extremes are at its box's ends by the sum's sign. Exact, attained: for a given
//! output and time the sequence of each stroke's maximiser is a pump history whose response
//! meets Y_U there.
//!
//! Each stroke's maximum is [`StrokeWindow::range`] (exact in the flow stall; a search of
//! stated resolution in the changeover time, refined to 1e-13 s). The times at which the
//! bound is largest are found from the search's estimates at every time, and the
//! candidates within a margin of the best are computed exactly; the result is attained.
//! From rest the sum runs over the strokes since the start of the study's run; in steady
//! pumping over all past strokes, until the tail (bounded by the slowest mode's decay) is
//! below 1e-9 of the bound.
//!
//! No allowance enters (`radius_floor` widens the ellipsoid's radius; it has no place in a
//! set of stroke parameters), and no force correlation: this is a bound over another set of
//! histories than the ellipsoid's, and neither contains the other.
//!
//! Modules: `setup` (what varies per stroke, the models at the pose: [`Setup`],
//! [`Varying`]), `search` (the responses, the strokes' windows, the estimates and the exact
//! sums), [`attained`] (the attaining histories through the FMUs), [`report`]
//! (`per_stroke.csv` and the report's section); this module the bound's types and
//! [`compute`].

pub mod attained;
pub mod report;
mod search;
mod setup;

use crate::error::{Error, Result};
use boom_model::DOF;
use cosim::master::RunOptions;
use pipeline_force_model::stroke::{SearchCost, StrokeWindow};
use rayon::prelude::*;
use search::{largest_factor, Extreme, Grid};
pub use setup::{Setup, StrokeChoice, Varying, DEFAULT_VARYING, TAIL};

/// An extreme of one quantity and the pump history that attains it.
#[derive(Debug, Clone, PartialEq)]
pub struct Attained {
    /// The bound: the quantity's response to the history (deg for rods, m for the tip).
    pub value: f64,
    /// From rest: the communication point n (time start + nΔ); steady: the phase k (time
    /// (k + 1) Δ' into the current stroke).
    pub index: usize,
    /// That time (s): from the run's start, or into the stroke.
    pub time: f64,
    /// The run's mean flow (m³/h).
    pub flow: f64,
    /// Every stroke that loads the quantity at that time, with its parameters.
    pub strokes: Vec<StrokeChoice>,
}

/// The bound of one quantity.
#[derive(Debug, Clone, PartialEq)]
pub struct QuantityBound {
    /// `tip` or `theta[j]`.
    pub name: String,
    /// `m` or `deg`.
    pub unit: &'static str,
    /// From rest: (lower, upper) over the run.
    pub rest: [Attained; 2],
    /// Steady pumping: (lower, upper) over the period.
    pub steady: [Attained; 2],
}

/// The per-stroke bound of a study.
#[derive(Debug, Clone, PartialEq)]
pub struct PerStroke {
    /// What varies per stroke.
    pub varying: Varying,
    /// The tip, then rods 2..7.
    pub quantities: Vec<QuantityBound>,
    /// Section lengths l_2..l_7 (m), for the end offsets l sin θ.
    pub lengths: [f64; DOF],
    /// The steady period's communication steps and their length (s).
    pub period_steps: (usize, f64),
    /// Past strokes summed in steady pumping.
    pub strokes_summed: usize,
    /// The steady tail left out, relative to the bound's size (an upper estimate from the
    /// slowest mode's decay; the largest over the quantities).
    pub tail: f64,
    /// The search's cells over the changeover time (per stroke) and their widest (s).
    pub cells: (usize, f64),
    /// How far the bound moves with cells half as wide, relative to the bound (the largest
    /// over the quantities' reported extremes).
    pub resolution: f64,
    /// The search's work.
    pub cost: SearchCost,
    /// Wall time (s).
    pub seconds: f64,
}

/// The quantities in order: the tip (output DOF, m), then rods 2..7 (outputs 0..5, deg).
fn quantity_outputs() -> Vec<(String, &'static str, usize)> {
    let mut q = vec![("tip".to_string(), "m", DOF)];
    q.extend((0..DOF).map(|i| (format!("theta[{}]", i + 2), "deg", i)));
    q
}

/// A value of output `o` in the report's unit (rods in deg).
fn in_unit(o: usize, x: f64) -> f64 {
    if o < DOF {
        x.to_degrees()
    } else {
        x
    }
}

/// The extreme of output `o` as reported, its time (s) from `time(index)`.
fn attained(o: usize, e: &Extreme, time: impl Fn(usize) -> f64) -> Attained {
    Attained {
        value: in_unit(o, e.value),
        index: e.index,
        time: time(e.index),
        flow: e.flow * 3600.0,
        strokes: e.strokes.clone(),
    }
}

/// The steady grid's tail left out for output `o`'s extremes: the last stroke's largest
/// part continued geometrically, against the bound's size, max(|lower|, |upper|).
fn relative_tail(setup: &Setup, grid: &Grid, ends: &[Extreme; 2], last: f64) -> f64 {
    let Some((_, _, _, r)) = grid.steady else {
        return 0.0;
    };
    let tail = last * largest_factor(setup) * r / (1.0 - r);
    let size = ends[0].value.abs().max(ends[1].value.abs());
    if size > 0.0 {
        tail / size
    } else {
        0.0
    }
}

/// The per-stroke bound of `setup` from rest over `run` and in steady pumping with the
/// period cut into steps of at most `steady_step` (the envelope's), every quantity, on
/// `jobs` threads; with the resolution check of the tip's extremes (cells half as wide).
pub fn compute(
    setup: &Setup,
    run: &RunOptions,
    steady_step: f64,
    jobs: usize,
) -> Result<PerStroke> {
    let started = std::time::Instant::now();
    let cell = StrokeWindow::cell(&setup.pf.pump);
    let rest = Grid::rest(setup, run, cell)?;
    let steady = Grid::steady(setup, steady_step, cell)?;
    let (n, step, strokes, _) = steady.steady.expect("a steady grid");
    let pool = crate::error::thread_pool(jobs)?;
    let per_output: Vec<(QuantityBound, [[Extreme; 2]; 2], SearchCost, f64)> =
        pool.install(|| {
            quantity_outputs()
                .into_par_iter()
                .map(|(name, unit, o)| {
                    cosim::interrupt::check()?;
                    let mut cost = SearchCost::default();
                    let (rest_ext, _) = rest.extremes(setup, o, &mut cost);
                    let (steady_ext, last) = steady.extremes(setup, o, &mut cost);
                    let tail = relative_tail(setup, &steady, &steady_ext, last);
                    let at_rest = |k: usize| run.start + k as f64 * run.step;
                    let into_stroke = |k: usize| (k + 1) as f64 * step;
                    Ok((
                        QuantityBound {
                            name,
                            unit,
                            rest: [0, 1].map(|e| attained(o, &rest_ext[e], at_rest)),
                            steady: [0, 1].map(|e| attained(o, &steady_ext[e], into_stroke)),
                        },
                        [rest_ext, steady_ext],
                        cost,
                        tail,
                    ))
                })
                .collect::<Result<_>>()
        })?;
    let mut cost = SearchCost::default();
    let mut tail: f64 = 0.0;
    let mut quantities = Vec::new();
    for (q, _, c, t) in &per_output {
        cost += *c;
        tail = tail.max(*t);
        quantities.push(q.clone());
    }
    if tail > TAIL {
        return Err(Error::Check(format!(
            "the per-stroke bound in steady pumping: the tail after {strokes} strokes is {tail:.1e} of the bound, above {TAIL:e}"
        )));
    }
    // the search's resolution: the tip's four extremes with cells half as wide
    let mut resolution: f64 = 0.0;
    let tip = &per_output[0].1;
    for (fine, ends) in [
        (Grid::rest(setup, run, cell / 2.0)?, &tip[0]),
        (Grid::steady(setup, steady_step, cell / 2.0)?, &tip[1]),
    ] {
        for (upper, e) in [(false, &ends[0]), (true, &ends[1])] {
            let again = fine.at(setup, DOF, e.index, upper, &mut cost);
            let width = (ends[1].value - ends[0].value).abs().max(f64::MIN_POSITIVE);
            resolution = resolution.max((again.value - e.value).abs() / width);
        }
    }
    Ok(PerStroke {
        varying: setup.varying,
        quantities,
        lengths: std::array::from_fn(|i| setup.boom.length[i + 1]),
        period_steps: (n, step),
        strokes_summed: strokes,
        tail,
        cells: (steady.cells(), cell),
        resolution,
        cost,
        seconds: started.elapsed().as_secs_f64(),
    })
}

/// The tip's per-stroke bound in steady pumping alone (m, lower and upper), the period cut
/// into steps of at most `steady_step`: what the envelope's rows and the resonance chart
/// show.
pub fn steady_tip(setup: &Setup, steady_step: f64) -> Result<[f64; 2]> {
    let steady = Grid::steady(setup, steady_step, StrokeWindow::cell(&setup.pf.pump))?;
    let mut cost = SearchCost::default();
    let (ends, last) = steady.extremes(setup, DOF, &mut cost);
    let tail = relative_tail(setup, &steady, &ends, last);
    if tail > TAIL {
        return Err(Error::Check(format!(
            "the per-stroke bound in steady pumping: the tail is {tail:.1e} of the bound, above {TAIL:e}"
        )));
    }
    Ok([ends[0].value, ends[1].value])
}
