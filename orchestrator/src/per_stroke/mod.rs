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
    /// The tip, then rods 2..N+1 (the boom's N sections).
    pub quantities: Vec<QuantityBound>,
    /// Section lengths l_2..l_{N+1} (m), for the end offsets l sin θ.
    pub lengths: Vec<f64>,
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

/// The quantities of a boom of `sections` sections N in order: the tip (output N, m), then
/// rods 2..N+1 (outputs 0..N−1, deg).
fn quantity_outputs(sections: usize) -> Vec<(String, &'static str, usize)> {
    let mut q = vec![("tip".to_string(), "m", sections)];
    q.extend((0..sections).map(|i| (format!("theta[{}]", i + 2), "deg", i)));
    q
}

/// A value in the report's unit `unit` (rods in deg, from rad).
fn in_unit(unit: &str, x: f64) -> f64 {
    if unit == "deg" {
        x.to_degrees()
    } else {
        x
    }
}

/// The extreme of a quantity in `unit` as reported, its time (s) from `time(index)`.
fn attained(unit: &str, e: &Extreme, time: impl Fn(usize) -> f64) -> Attained {
    Attained {
        value: in_unit(unit, e.value),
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
            quantity_outputs(setup.sections())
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
                            rest: [0, 1].map(|e| attained(unit, &rest_ext[e], at_rest)),
                            steady: [0, 1].map(|e| attained(unit, &steady_ext[e], into_stroke)),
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
            let again = fine.at(setup, setup.sections(), e.index, upper, &mut cost);
            let width = (ends[1].value - ends[0].value).abs().max(f64::MIN_POSITIVE);
            resolution = resolution.max((again.value - e.value).abs() / width);
        }
    }
    Ok(PerStroke {
        varying: setup.varying,
        quantities,
        lengths: setup.boom.length[1..].to_vec(),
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
    let (ends, last) = steady.extremes(setup, setup.sections(), &mut cost);
    let tail = relative_tail(setup, &steady, &ends, last);
    if tail > TAIL {
        return Err(Error::Check(format!(
            "the per-stroke bound in steady pumping: the tail is {tail:.1e} of the bound, above {TAIL:e}"
        )));
    }
    Ok([ends[0].value, ends[1].value])
}

#[cfg(test)]
mod tests {
    use super::*;
    use boom_model::params::BoomParams;
    use cosim::master::Algorithm;
    use model_params::Named;
    use pipeline_force_model::params::PipelineParams;

    /// The two models' parameters of the truck of `booms/<file>`: the start values of the
    /// joints it has, with its own values over them.
    fn truck(file: &str) -> (BoomParams, PipelineParams) {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../booms")
            .join(file);
        let truck = crate::boom_file::BoomFile::load(&path).unwrap();
        let joints = truck.sections.len() + 1;
        let named = |starts: &[(&str, &str)], values: &[(String, f64)]| {
            // an array element `name[j]` beyond the truck's joints is not the truck's
            let joint = |name: &str| {
                let (_, j) = name.strip_suffix(']')?.split_once('[')?;
                j.parse::<usize>().ok()
            };
            let mut v: Vec<(String, String)> = starts
                .iter()
                .filter(|(n, _)| joint(n).is_none_or(|j| j <= joints))
                .map(|(n, s)| (n.to_string(), s.to_string()))
                .collect();
            v.extend(values.iter().map(|(n, x)| (n.clone(), format!("{x:?}"))));
            Named(v)
        };
        let boom =
            BoomParams::from_parameters(&named(boom_model::starts::STARTS, truck.boom_values()))
                .unwrap();
        let pf = PipelineParams::from_parameters(&named(
            pipeline_force_model::starts::STARTS,
            truck.pipeline_values(),
        ))
        .unwrap();
        (boom, pf)
    }

    /// Output `o` of the linear model at communication point `n` of `run` for the forces of
    /// `history` (rest_history's, along the pose's axes): Σ_{m<n} h(n − m) x_m, x_m the
    /// load's scale of the shape l.
    fn response(
        setup: &Setup,
        run: &RunOptions,
        history: &[(f64, Vec<f64>)],
        o: usize,
    ) -> Vec<f64> {
        let outputs = setup.sections() + 1;
        let h = setup.responses(run.step, history.len()).unwrap();
        let l = setup.pf.pipe.length[0];
        let x: Vec<f64> = history.iter().map(|(_, f)| f[0] / l).collect();
        (0..history.len())
            .map(|n| (0..n).map(|m| h[(n - m - 1) * outputs + o] * x[m]).sum())
            .collect()
    }

    /// The per-stroke bound of a four-section boom: its quantities are the tip and rods
    /// 2..5 with the truck's lengths; from rest every upper bound is met by the linear
    /// response to its own pump history, and the response to every stroke at the box's
    /// midpoint (at the middle flow and density) lies inside every bound at every time;
    /// steady pumping bounds more than from rest, and `steady_tip` is compute's tip.
    #[test]
    fn a_four_section_boom_has_its_own_bound() {
        let (boom, pf) = truck("illustrative-4-section-28m.toml");
        let setup = Setup::new(boom, pf, Varying { density: false }).unwrap();
        assert_eq!(setup.sections(), 4);
        assert_eq!(setup.directions.len(), 4);
        let run = RunOptions {
            start: 0.0,
            stop: 12.0,
            step: 0.01,
            algorithm: Algorithm::Jacobi,
        };
        let b = compute(&setup, &run, 0.01, 2).unwrap();
        let names: Vec<&str> = b.quantities.iter().map(|q| q.name.as_str()).collect();
        assert_eq!(
            names,
            ["tip", "theta[2]", "theta[3]", "theta[4]", "theta[5]"]
        );
        assert_eq!(b.lengths, setup.boom.length[1..]);
        assert!((b.lengths[0] - 9.659388646288209).abs() < 1e-12);
        let csv = report::csv(&b);
        assert_eq!(csv.lines().count(), 1 + 5 + 4, "{csv}");
        assert!(
            csv.contains("\noffset[5],m,") && !csv.contains("theta[6]"),
            "{csv}"
        );
        let nominal = Attained {
            value: f64::NAN,
            index: 0,
            time: 0.0,
            flow: setup.pf.uncertain.flow.mid() * 3600.0,
            strokes: Vec::new(),
        };
        let nominal_history = attained::rest_history(&setup, &run, &nominal);
        assert_eq!(nominal_history[0].1.len(), 4);
        for (q, o) in b.quantities.iter().zip([4, 0, 1, 2, 3]) {
            let unit = |x: f64| in_unit(q.unit, x);
            let [lower, upper] = &q.rest;
            assert!(lower.value < 0.0 && upper.value > 0.0, "{}", q.name);
            assert!(
                q.steady[1].value > upper.value && q.steady[0].value < lower.value,
                "{}",
                q.name
            );
            // the upper bound's own history attains it
            let history = attained::rest_history(&setup, &run, upper);
            let table = attained::force_table(q, upper, &history);
            assert!(table.contains("\ntime,F2,F3,F4,F5\n0.0,"), "{}", q.name);
            let y = unit(response(&setup, &run, &history, o)[upper.index]);
            let width = upper.value - lower.value;
            assert!(
                (y - upper.value).abs() <= 1e-9 * width,
                "{}: {y} against {}",
                q.name,
                upper.value
            );
            // the box's midpoint in every stroke is one of the set's histories
            for (n, y) in response(&setup, &run, &nominal_history, o)
                .into_iter()
                .enumerate()
            {
                let y = unit(y);
                assert!(
                    lower.value - 1e-12 * width <= y && y <= upper.value + 1e-12 * width,
                    "{} at {n}: {y} outside [{}, {}]",
                    q.name,
                    lower.value,
                    upper.value
                );
            }
        }
        let tip = steady_tip(&setup, 0.01).unwrap();
        assert_eq!(
            tip,
            [
                b.quantities[0].steady[0].value,
                b.quantities[0].steady[1].value
            ]
        );
    }

    /// A PipelineForce of another section count than the Boom's is refused.
    #[test]
    fn the_two_models_must_have_the_same_sections() {
        let (boom, _) = truck("illustrative-4-section-28m.toml");
        let e = Setup::new(boom, PipelineParams::defaults(), Varying { density: false })
            .unwrap_err()
            .to_string();
        assert!(e.contains("6 sections, the Boom 4"), "{e}");
    }
}
