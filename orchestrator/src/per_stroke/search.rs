//! The search behind the per-stroke bound: the Boom's responses to one held load (stepped,
//! then in modal form), the strokes' windows on a grid, every time's estimate of the sum of
//! the strokes' extremes, and the exact sums at the candidate times.
//!
//! Estimates: each stroke's extremes at every lag from [`StrokeWindow::estimate_sums`]
//! (node sums of the stroke's weights, or of the modal basis where the weights are the
//! modal form, leaving out modes below [`DROP`] of the largest; where the slowest mode
//! alone remains, its table of extremes over the direction of its coefficient, linearly
//! interpolated over [`DIRECTIONS`] directions). They choose the candidate times (those
//! within [`CANDIDATE_MARGIN`] of the best); at each candidate every stroke's extreme is
//! [`StrokeWindow::range`] (exact in the stall, refined in the changeover time, attained).

use super::setup::{Modal, Setup, StrokeChoice, TAIL};
use crate::error::{Error, Result};
use boom_model::impulse::MODAL_FROM;
use cosim::master::RunOptions;
use pipeline_force_model::stroke::{Basis, NodeSums, SearchCost, StrokeExtreme, StrokeWindow};

/// Lags of the Boom's responses computed by stepping its map; beyond them the modal form
/// (fitted to and checked against these) gives them.
const DIRECT_LAGS: usize = 6_000;

/// The largest relative error of the modal form against the stepped map over the direct
/// lags: beyond it every lag is stepped.
pub const MODAL_TOLERANCE: f64 = 1e-10;

/// Modes whose part of an estimate is below this fraction of the largest are left out of
/// it (estimates only choose where to compute exactly).
const DROP: f64 = 1e-6;

/// Directions of the slowest mode's table of extremes (estimates where it alone remains).
const DIRECTIONS: usize = 4096;

/// The relative margin within which a time's estimated bound makes it a candidate for the
/// exact computation: well above the estimates' errors (the interpolants', about 7e-7 of
/// the terms' size, [`pipeline_force_model::stroke`]; the slowest mode's table, about 3e-7;
/// the modes left out, below [`DROP`]).
const CANDIDATE_MARGIN: f64 = 1e-4;

/// A candidate whose estimate is this fraction of the scale below the best exact value is
/// not computed: five times the estimates' errors.
const CONFIRM: f64 = 1e-5;

/// At most this many candidate times per quantity and end.
const MAX_CANDIDATES: usize = 24;

/// The most lags a steady sum may take (strokes × steps per stroke): a boom that needs more
/// to settle is refused as undamped.
const MAX_LAGS: usize = 20_000_000;

/// The Boom's responses h(j), j ≥ 1, to the load shape held over one step: stepped for the
/// first lags, the modal form beyond.
pub(super) struct Responses {
    /// The stepped lags' outputs, `outputs` per lag (rods 2..N+1, then the tip).
    direct: Vec<f64>,
    /// The outputs per lag, N + 1.
    outputs: usize,
    /// The stepped lags.
    lags: usize,
    /// The modal form beyond the stepped lags, if there are any.
    pub(super) modal: Option<Modal>,
}

impl Responses {
    /// Responses for lags 1..=lags; with `stepped` every lag stepped (no modal form).
    fn new(setup: &Setup, step: f64, lags: usize, stepped: bool) -> Result<Responses> {
        let outputs = setup.sections() + 1;
        let of = |direct: Vec<f64>, modal: Option<Modal>| Responses {
            lags: direct.len() / outputs,
            direct,
            outputs,
            modal,
        };
        if stepped {
            return Ok(of(setup.responses(step, lags)?, None));
        }
        let direct = setup.responses(step, lags.min(DIRECT_LAGS))?;
        if lags <= DIRECT_LAGS {
            return Ok(of(direct, None));
        }
        let modal = setup.modal(step, &direct).ok();
        match modal {
            Some(m) if m.fit_error <= MODAL_TOLERANCE => Ok(of(direct, Some(m))),
            // no trustworthy modal form: step the map over every lag
            _ => Ok(of(setup.responses(step, lags)?, None)),
        }
    }

    /// h_o(j) (0 for j = 0).
    fn value(&self, o: usize, j: usize) -> f64 {
        if j == 0 {
            0.0
        } else if j <= self.lags {
            self.direct[(j - 1) * self.outputs + o]
        } else {
            self.modal.as_ref().map_or(0.0, |m| m.value(o, j))
        }
    }
}

/// A stroke window, where its first point lies on the grid, and what its search needs of
/// the modal form.
struct Window {
    window: StrokeWindow,
    /// Grid index of the window's first point (from rest), or its index in the period.
    first: usize,
    /// Per mode, the weights z_r^{−i} over the points as (Re, −Im) vectors, their node
    /// sums, and the modes' sizes (largest node sum).
    modal: Option<ModalWindow>,
}

/// A window's modal basis.
struct ModalWindow {
    vectors: Vec<Vec<f64>>,
    basis: Basis,
    sizes: Vec<f64>,
    /// The slowest mode alone: (smallest, largest) of Re(e^{iθ} Γ_1) at θ = 2πk/DIRECTIONS.
    table: Vec<(f64, f64)>,
}

impl Window {
    /// The window with its modal basis for `responses` (when they have a modal form).
    fn new(window: StrokeWindow, first: usize, responses: &Responses) -> Window {
        let modal = responses.modal.as_ref().map(|m| {
            let n = window.times().len();
            let mut vectors = Vec::new();
            for z in &m.z {
                let inverse = z.inv();
                let powers: Vec<_> = (0..n).map(|i| inverse.powi(i as i32)).collect();
                vectors.push(powers.iter().map(|p| p.re).collect());
                vectors.push(powers.iter().map(|p| -p.im).collect());
            }
            let basis = window.basis(&vectors);
            let sizes = (0..m.z.len())
                .map(|r| {
                    let mut sums = NodeSums::default();
                    let mut c = vec![0.0; vectors.len()];
                    c[2 * r] = 1.0;
                    window.sums_in(&basis, &c, &mut sums);
                    let a = sums.largest();
                    c[2 * r] = 0.0;
                    c[2 * r + 1] = 1.0;
                    window.sums_in(&basis, &c, &mut sums);
                    a.max(sums.largest())
                })
                .collect();
            let mut sums = NodeSums::default();
            let mut cost = SearchCost::default();
            let table = (0..DIRECTIONS)
                .map(|k| {
                    let theta = 2.0 * std::f64::consts::PI * k as f64 / DIRECTIONS as f64;
                    let mut c = vec![0.0; vectors.len()];
                    c[0] = theta.cos();
                    c[1] = theta.sin();
                    window.sums_in(&basis, &c, &mut sums);
                    let [lo, hi] = window.estimate_sums(&sums, &mut cost);
                    (lo, hi)
                })
                .collect();
            ModalWindow {
                vectors,
                basis,
                sizes,
                table,
            }
        });
        Window {
            window,
            first,
            modal,
        }
    }

    /// The weights w_i = h(lag − i) of the points for output `o`.
    fn weights(&self, responses: &Responses, o: usize, lag: usize, out: &mut Vec<f64>) {
        let n = self.window.times().len();
        out.clear();
        match (&self.modal, &responses.modal) {
            (Some(mw), Some(m)) if lag > responses.lags => {
                out.resize(n, 0.0);
                for (r, mu) in m.coefficients(o, lag).enumerate() {
                    let (re, im) = (&mw.vectors[2 * r], &mw.vectors[2 * r + 1]);
                    for ((w, a), b) in out.iter_mut().zip(re).zip(im) {
                        *w += mu.re * a + mu.im * b;
                    }
                }
            }
            _ => out.extend((0..n).map(|i| {
                if lag >= i {
                    responses.value(o, lag - i)
                } else {
                    0.0
                }
            })),
        }
    }

    /// The estimated (lower, upper) of −Φ for output `o` at every lag 0..=lags.
    fn estimates(
        &self,
        responses: &Responses,
        o: usize,
        lags: usize,
        cost: &mut SearchCost,
    ) -> Vec<(f64, f64)> {
        let n = self.window.times().len();
        let mut weights = Vec::new();
        let mut sums = NodeSums::default();
        let mut out = Vec::with_capacity(lags + 1);
        let modal_from = n + MODAL_FROM;
        let (Some(mw), Some(m)) = (&self.modal, &responses.modal) else {
            for lag in 0..=lags {
                self.weights(responses, o, lag, &mut weights);
                let [lo, hi] = self.window.estimate(&weights, cost);
                out.push((-hi, -lo));
            }
            return out;
        };
        let modes = m.z.len();
        let mut mu = Vec::new();
        let mut c = vec![0.0; 2 * modes];
        let mut parts = vec![0.0; modes];
        let tau = 2.0 * std::f64::consts::PI;
        // arg μ_0 = arg β_0 + lag · arg z_0, kept in [0, 2π) as the lag grows
        let z0_arg = m.z[0].arg().rem_euclid(tau);
        let mut theta = (m.beta[0][o].arg() + modal_from as f64 * z0_arg).rem_euclid(tau);
        let mut theta_lag = modal_from;
        for lag in 0..=lags {
            if lag < modal_from {
                self.weights(responses, o, lag, &mut weights);
                self.window.sums(&weights, &mut sums);
                let [lo, hi] = self.window.estimate_sums(&sums, cost);
                out.push((-hi, -lo));
                continue;
            }
            if mu.is_empty() || (lag - modal_from).is_multiple_of(4096) {
                mu = m.coefficients(o, lag).collect();
            } else {
                for (x, z) in mu.iter_mut().zip(&m.z) {
                    *x *= z;
                }
            }
            // each mode's part of the estimate, squared
            let mut largest: f64 = 0.0;
            for (r, (x, size)) in mu.iter().zip(&mw.sizes).enumerate() {
                parts[r] = x.norm_sqr() * size * size;
                largest = largest.max(parts[r]);
            }
            let drop = DROP * DROP * largest;
            while theta_lag < lag {
                theta += z0_arg;
                if theta >= tau {
                    theta -= tau;
                }
                theta_lag += 1;
            }
            if parts[1..].iter().all(|p| *p < drop) && parts[0] >= drop {
                // the slowest mode alone from here on (the others decay faster): its table,
                // interpolated in the direction of μ_0, scaled by |μ_0|
                let mut scale = mu[0].norm();
                let (decay, per_lag) = (m.z[0].norm(), z0_arg);
                for _ in lag..=lags {
                    let x = theta * (DIRECTIONS as f64 / tau);
                    let k = (x as usize).min(DIRECTIONS - 1);
                    let w = x - k as f64;
                    let (a, b) = (mw.table[k], mw.table[(k + 1) % DIRECTIONS]);
                    let lo = scale * (a.0 + w * (b.0 - a.0));
                    let hi = scale * (a.1 + w * (b.1 - a.1));
                    out.push((-hi, -lo));
                    scale *= decay;
                    theta += per_lag;
                    if theta >= tau {
                        theta -= tau;
                    }
                }
                break;
            }
            for r in 0..modes {
                let keep = parts[r] >= drop;
                c[2 * r] = if keep { mu[r].re } else { 0.0 };
                c[2 * r + 1] = if keep { mu[r].im } else { 0.0 };
            }
            self.window.sums_in(&mw.basis, &c, &mut sums);
            let [lo, hi] = self.window.estimate_sums(&sums, cost);
            out.push((-hi, -lo));
        }
        out
    }
}

/// A stroke's extreme: its value and the (changeover, stall, density) that attain it.
type Pick = (f64, (f64, f64, f64));

/// One stroke's extremes of the contribution per unit of the run's factor: (upper, lower)
/// = (−min Φ, −max Φ) with the points attaining them, and with the density per stroke its
/// ends chosen by the sign. Returns ((upper, choice), (lower, choice)).
fn stroke_extremes(setup: &Setup, ext: [StrokeExtreme; 2]) -> (Pick, Pick) {
    let [min, max] = ext;
    let rho = setup.pf.uncertain.density;
    let pick = |value: f64, e: StrokeExtreme, larger: bool| {
        if setup.varying.density {
            let (a, b) = (rho.lower * value, rho.upper * value);
            let (v, r) = if (a > b) == larger {
                (a, rho.lower)
            } else {
                (b, rho.upper)
            };
            (v, (e.changeover, e.flow_stall, r))
        } else {
            (value, (e.changeover, e.flow_stall, f64::NAN))
        }
    };
    (pick(-min.value, min, true), pick(-max.value, max, false))
}

/// One stroke's estimated (lower, upper) per unit of the run's factor: with the density per
/// stroke, each end times the density end that makes it smaller, larger.
fn stroke_value(setup: &Setup, (lower, upper): (f64, f64)) -> (f64, f64) {
    if setup.varying.density {
        let rho = setup.pf.uncertain.density;
        (
            (rho.lower * lower).min(rho.upper * lower),
            (rho.lower * upper).max(rho.upper * upper),
        )
    } else {
        (lower, upper)
    }
}

/// The largest |ρ q̄| of the run (|q̄| with the density per stroke).
pub(super) fn largest_factor(setup: &Setup) -> f64 {
    let [lo, hi] = setup.run_factor();
    lo.0.abs().max(hi.0.abs())
}

/// The run's factor end that makes `sum` (per unit factor) largest (`upper`) or smallest:
/// (value, density, flow).
fn run_end(setup: &Setup, sum: f64, upper: bool) -> (f64, f64, f64) {
    let [lo, hi] = setup.run_factor();
    let (a, b) = (lo.0 * sum, hi.0 * sum);
    if (a >= b) == upper {
        (a, lo.1, lo.2)
    } else {
        (b, hi.1, hi.2)
    }
}

/// The contributions at one time: (window, lag, stroke number) triples.
type Parts = Vec<(usize, usize, usize)>;

/// An extreme of one output over a grid's times, attained: its value (rad or m), the time
/// index, the run's mean flow (m³/s) and every loading stroke's parameters.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Extreme {
    pub value: f64,
    pub index: usize,
    pub flow: f64,
    pub strokes: Vec<StrokeChoice>,
}

/// One computation's strokes over its times: from rest, or a steady period.
pub(super) struct Grid {
    windows: Vec<Window>,
    times: Vec<Parts>,
    responses: Responses,
    /// Steady pumping: steps per stroke, their length (s), strokes summed, the slowest
    /// mode's decay per stroke.
    pub steady: Option<(usize, f64, usize, f64)>,
}

impl Grid {
    /// The run from rest over `run`: the strokes since its start; the windows' cells at
    /// most `cell` s.
    pub fn rest(setup: &Setup, run: &RunOptions, cell: f64) -> Result<Grid> {
        let steps = cosim::master::step_count(run);
        let responses = Responses::new(setup, run.step, steps, false)?;
        let pump = &setup.pf.pump;
        let nominal = pump.nominal();
        let period = pump.stroke_period;
        let time = |n: usize| run.start + n as f64 * run.step;
        // the points 0..steps by stroke (a load at the last point reaches no output)
        let mut strokes: Vec<(usize, Vec<usize>)> = Vec::new();
        for n in 0..steps {
            let t = time(n);
            let k = ((t - nominal.time_in_stroke(t)) / period).round() as usize;
            match strokes.last_mut() {
                Some((kk, points)) if *kk == k => points.push(n),
                _ => strokes.push((k, vec![n])),
            }
        }
        let mut windows = Vec::new();
        let mut numbers = Vec::new();
        for (k, points) in strokes {
            let times: Vec<f64> = points.iter().map(|&n| time(n)).collect();
            let window = StrokeWindow::with_cell(pump, &times, cell).map_err(Error::Model)?;
            let Some(&t0) = window.times().first() else {
                continue;
            };
            let first = points[times.iter().position(|&t| t == t0).expect("a point")];
            windows.push(Window::new(window, first, &responses));
            numbers.push(k);
        }
        let times = (0..=steps)
            .map(|n| {
                windows
                    .iter()
                    .enumerate()
                    .filter(|(_, w)| w.first < n)
                    .map(|(i, w)| (i, n - w.first, numbers[i]))
                    .collect()
            })
            .collect();
        Ok(Grid {
            windows,
            times,
            responses,
            steady: None,
        })
    }

    /// Steady pumping: one stroke [0, T) cut into equal steps of at most `step` s, the
    /// outputs at the end of each step of the current stroke, every past stroke summed
    /// until the tail is below [`TAIL`]; cells at most `cell` s.
    pub fn steady(setup: &Setup, step: f64, cell: f64) -> Result<Grid> {
        Grid::steady_with(setup, step, cell, false)
    }

    /// [`Grid::steady`]; with `stepped` the responses are stepped over every lag.
    fn steady_with(setup: &Setup, step: f64, cell: f64, stepped: bool) -> Result<Grid> {
        let period = setup.pf.pump.stroke_period;
        let n = (period / step - 1e-9).ceil().max(1.0) as usize;
        let step = period / n as f64;
        let period_times: Vec<f64> = (0..n).map(|k| k as f64 * step).collect();
        let (strokes, r) = strokes_to_sum(setup, n)?;
        let responses = Responses::new(setup, step, n * (strokes + 1), stepped)?;
        let window =
            StrokeWindow::with_cell(&setup.pf.pump, &period_times, cell).map_err(Error::Model)?;
        let first = window.times().first().map_or(0, |&t0| {
            period_times
                .iter()
                .position(|&t| t == t0)
                .expect("a point of the period")
        });
        let times = (0..n)
            .map(|phase| {
                (0..=strokes)
                    .filter(|j| phase + 1 + j * n > first)
                    .map(|j| (0, phase + 1 + j * n - first, j))
                    .collect()
            })
            .collect();
        Ok(Grid {
            windows: vec![Window::new(window, first, &responses)],
            times,
            responses,
            steady: Some((n, step, strokes + 1, r)),
        })
    }

    /// The cells of the first window's search.
    pub fn cells(&self) -> usize {
        self.windows.first().map_or(0, |w| w.window.cells())
    }

    /// The estimated (lower, upper) of every window's −Φ at every lag for output `o`;
    /// windows searched alike share theirs.
    fn estimates(&self, o: usize, cost: &mut SearchCost) -> (Vec<Vec<(f64, f64)>>, Vec<usize>) {
        let last = self.times.len() - 1;
        let mut shared: Vec<(usize, Vec<(f64, f64)>)> = Vec::new();
        let mut of_window = Vec::with_capacity(self.windows.len());
        for (i, w) in self.windows.iter().enumerate() {
            let same = shared
                .iter()
                .position(|(j, _)| self.windows[*j].window.time_left() == w.window.time_left());
            of_window.push(same.unwrap_or_else(|| {
                let lags = self
                    .times
                    .iter()
                    .flatten()
                    .filter(|p| p.0 == i)
                    .map(|p| p.1)
                    .max();
                let lags = lags.unwrap_or(0).max(last.saturating_sub(w.first));
                shared.push((i, w.estimates(&self.responses, o, lags, cost)));
                shared.len() - 1
            }));
        }
        (shared.into_iter().map(|(_, e)| e).collect(), of_window)
    }

    /// The (lower, upper) extremes of output `o` over the times, attained; and the largest
    /// estimated size of one stroke's part at the last stroke's lags (steady pumping: the
    /// tail's scale, per unit of the run's factor).
    pub fn extremes(&self, setup: &Setup, o: usize, cost: &mut SearchCost) -> ([Extreme; 2], f64) {
        let (shared, of_window) = self.estimates(o, cost);
        let est = |w: usize, lag: usize| stroke_value(setup, shared[of_window[w]][lag]);
        let estimated: Vec<(f64, f64)> = self
            .times
            .iter()
            .map(|parts| {
                let (mut lo, mut hi) = (0.0, 0.0);
                for &(w, lag, _) in parts {
                    let (l, u) = est(w, lag);
                    lo += l;
                    hi += u;
                }
                (run_end(setup, lo, false).0, run_end(setup, hi, true).0)
            })
            .collect();
        let scale = self
            .times
            .iter()
            .map(|parts| {
                parts
                    .iter()
                    .map(|&(w, lag, _)| {
                        let (l, u) = est(w, lag);
                        l.abs().max(u.abs())
                    })
                    .sum::<f64>()
            })
            .fold(0.0, f64::max)
            * largest_factor(setup);
        let mut out = Vec::with_capacity(2);
        for upper in [false, true] {
            let sign = if upper { 1.0 } else { -1.0 };
            let value = |k: usize| {
                sign * if upper {
                    estimated[k].1
                } else {
                    estimated[k].0
                }
            };
            let best = (0..self.times.len())
                .map(value)
                .fold(f64::NEG_INFINITY, f64::max);
            let mut candidates: Vec<usize> = (0..self.times.len())
                .filter(|&k| value(k) >= best - CANDIDATE_MARGIN * scale)
                .collect();
            candidates.sort_by(|&a, &b| value(b).total_cmp(&value(a)));
            candidates.truncate(MAX_CANDIDATES);
            // in order of their estimates; a candidate whose estimate lies below the best
            // exact value by more than the estimates' error cannot beat it
            let mut chosen: Option<Extreme> = None;
            for k in candidates {
                if let Some(c) = &chosen {
                    if value(k) < sign * c.value - CONFIRM * scale {
                        continue;
                    }
                }
                let e = self.at(setup, o, k, upper, cost);
                if chosen
                    .as_ref()
                    .is_none_or(|c| sign * e.value > sign * c.value)
                {
                    chosen = Some(e);
                }
            }
            out.push(chosen.expect("a grid has a time"));
        }
        let tail = match self.steady {
            Some((n, ..)) => {
                let lags = shared[0].len();
                shared[0][lags.saturating_sub(n)..]
                    .iter()
                    .map(|&e| {
                        let (l, u) = stroke_value(setup, e);
                        l.abs().max(u.abs())
                    })
                    .fold(0.0, f64::max)
            }
            None => 0.0,
        };
        let upper = out.pop().expect("two ends");
        ([out.pop().expect("two ends"), upper], tail)
    }

    /// The exact upper (or lower) bound of output `o` at time index `k`: every stroke's
    /// extreme, the run's factor at its end, attained.
    pub fn at(
        &self,
        setup: &Setup,
        o: usize,
        k: usize,
        upper: bool,
        cost: &mut SearchCost,
    ) -> Extreme {
        let mut buffer = Vec::new();
        let mut sum = 0.0;
        let mut strokes = Vec::with_capacity(self.times[k].len());
        for &(w, lag, stroke) in &self.times[k] {
            self.windows[w].weights(&self.responses, o, lag, &mut buffer);
            let (up, lo) = stroke_extremes(setup, self.windows[w].window.range(&buffer, cost));
            let (v, (changeover, flow_stall, density)) = if upper { up } else { lo };
            sum += v;
            strokes.push(StrokeChoice {
                stroke,
                changeover,
                flow_stall,
                density,
            });
        }
        let (value, rho, flow) = run_end(setup, sum, upper);
        if !setup.varying.density {
            for s in &mut strokes {
                s.density = rho;
            }
        }
        Extreme {
            value,
            index: k,
            flow,
            strokes,
        }
    }
}

/// Strokes to sum in steady pumping so that the tail is below [`TAIL`]: from the
/// slowest mode's decay per stroke r = exp(−min ζω · T), the tail after J strokes is at
/// most r^(J+1)/(1 − r) of the first stroke's size; J with that below TAIL/10.
fn strokes_to_sum(setup: &Setup, steps_per_stroke: usize) -> Result<(usize, f64)> {
    let sigma = setup.slowest_decay()?;
    let r = (-sigma * setup.pf.pump.stroke_period).exp();
    let tail = TAIL;
    let strokes = if r < 1.0 {
        ((tail / 10.0 * (1.0 - r)).ln() / r.ln()).ceil().max(1.0)
    } else {
        f64::INFINITY
    };
    if !(strokes * steps_per_stroke as f64 <= MAX_LAGS as f64) {
        return Err(Error::Check(format!(
            "the per-stroke bound in steady pumping: the slowest mode decays by a factor {r:.6} per stroke; summing past strokes to a tail of {tail:e} takes {strokes:.0} strokes (the boom is undamped or nearly so)"
        )));
    }
    Ok((strokes as usize, r))
}

#[cfg(test)]
mod tests {
    use super::*;
    use boom_model::params::BoomParams;
    use pipeline_force_model::params::PipelineParams;

    /// The steady bound with the responses in modal form beyond the stepped lags equals the
    /// one with every lag stepped (and no modal estimates), for the tip and two rods.
    #[test]
    fn the_modal_form_gives_the_stepped_bound() {
        let setup = Setup::new(
            BoomParams::defaults(),
            PipelineParams::defaults(),
            super::super::setup::Varying { density: false },
        )
        .unwrap();
        let cell = StrokeWindow::cell(&setup.pf.pump);
        let modal = Grid::steady_with(&setup, 0.01, cell, false).unwrap();
        let stepped = Grid::steady_with(&setup, 0.01, cell, true).unwrap();
        assert!(modal.responses.modal.is_some() && stepped.responses.modal.is_none());
        let tip = setup.sections();
        for o in [tip, 0, tip - 1] {
            let mut cost = SearchCost::default();
            let (a, _) = modal.extremes(&setup, o, &mut cost);
            let (b, _) = stepped.extremes(&setup, o, &mut cost);
            for (x, y) in a.iter().zip(&b) {
                assert_eq!(x.index, y.index, "output {o}");
                assert!(
                    (x.value - y.value).abs() <= 1e-9 * y.value.abs(),
                    "output {o}: {} against {}",
                    x.value,
                    y.value
                );
            }
        }
    }
}
