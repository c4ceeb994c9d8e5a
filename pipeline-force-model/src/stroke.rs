//! One pump stroke with its own changeover: the stroke's communication points, and the
//! exact extremes over the pump box of a weighted sum of its load there — what the
//! per-stroke bound takes of every stroke (each stroke's changeover time and flow stall
//! anywhere in their ranges, independently of the other strokes).
//!
//! The stroke k of period T is [kT, (k+1)T); its changeover occupies the last t_c of it
//! ([`crate::pump`]). A communication point t_i of the stroke, with τ_i its time in the
//! stroke and d_i = T − τ_i the time left, lies in the changeover iff t_c ≥ d_i. There the
//! flow factor's rate is
//!
//! ```text
//! s_q'(t_i; t_c, s) = φ(t_c, s) g_i(t_c),   φ = s / (1 − s t_c/(2T)),
//! g_i(t_c) = (π/t_c) sin(2π d_i/t_c) for t_c ≥ d_i, else 0,
//! ```
//!
//! (the [`crate::pump::Pump::flow_rate_derivative`] of the pump at (t_c, s)), so the load
//! of the stroke, −ρ l q̄ s_q' ([`crate::section`]), depends on that stroke's parameters
//! only. Each stroke delivers q̄ T: the flow's level between changeovers, q̄ φ/s, is the
//! stroke's own; the load is the plug inertia of the changeover's flow change, as the
//! PipelineForce computes it.
//!
//! The extremes of Φ(t_c, s) = Σ_i w_i s_q'(t_i; t_c, s) over the box [t_lo, t_hi] ×
//! [s_lo, s_hi] (weights w_i, e.g. the Boom's response to a load at t_i):
//!
//! - **In s, exact:** Φ = φ(t_c, s) G(t_c) with G = Σ_i w_i g_i independent of s, and φ is
//!   positive and increasing in s (t_c/(2T) < ½): for each t_c the extremes over s are at
//!   s_lo and s_hi. So the extremes over the box are those, over t_c, of the two curves
//!   Φ_lo = φ(·, s_lo) G and Φ_hi = φ(·, s_hi) G.
//! - **In t_c, a search of stated resolution:** each curve is continuous, and smooth
//!   between the kinks t_c = d_i where a point enters the changeover. Its extremes lie at
//!   the box's ends, at kinks, or at stationary points between them. The search cuts every
//!   piece between kinks into cells of at most [`CELL_FRACTION`] · t_lo and evaluates the
//!   curve and its one-sided slopes at their ends; on each cell the cubic Hermite
//!   interpolant of those locates the stationary points. Its error on a cell of width δ is
//!   at most δ⁴/384 · max|Φ⁗|; every term's phase 2π d_i/t_c turns at most 2π δ/t_lo over a
//!   cell, so the error is about (2π/50)⁴/384 ≈ 7e-7 of the terms' size: a stationary point
//!   is missed only where the slope changes sign twice within one cell and the curve moves
//!   by less than that between. Every cell whose interpolant comes within 1e-5 of the
//!   terms' size of the best is refined on the curve itself (Newton's method on its
//!   exact slope from the interpolant's stationary point, to 1e-13 s), and each candidate
//!   is evaluated with the pump's own rate ([`crate::pump::Pump::flow_rate_derivative`] at
//!   the point's time in the stroke): the extreme returned is the weighted sum of a pump in
//!   the box, attained. A test holds the result against a dense grid of the box; the study
//!   reports how far the result moves with cells half as wide.

use crate::changeover::PumpBox;
use std::f64::consts::PI;

/// The widest cell of the changeover-time search as a fraction of the shortest changeover
/// time t_lo: the pieces between the points where a communication point enters the
/// changeover are cut into cells of at most t_lo/50 (4 ms for t_lo = 0.2 s), over which every
/// term's phase 2π d/t_c turns by at most 2π/50.
pub const CELL_FRACTION: f64 = 1.0 / 50.0;

/// Windows of up to this many nodes keep their node values on the stack during a scan.
const MAX_NODES: usize = 128;

/// The relative margin within which a cell's interpolated extreme is refined: well above
/// the interpolant's error (about 7e-7 of the terms' size, module documentation).
const REFINE_MARGIN: f64 = 1e-5;

/// One extreme of a stroke's weighted sum and the point of the box that attains it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StrokeExtreme {
    /// Σ_i w_i s_q'(t_i) (the weights' unit per second).
    pub value: f64,
    /// The changeover time that attains it (s).
    pub changeover: f64,
    /// The flow stall that attains it.
    pub flow_stall: f64,
}

/// The search's work, counted: what the study reports of it.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct SearchCost {
    /// Weighted sums evaluated at the cells' ends (per flow stall end).
    pub node_evaluations: u64,
    /// Cells refined on the curve itself.
    pub refinements: u64,
    /// Evaluations of the exact curve or its slope during the refinements.
    pub exact_evaluations: u64,
}

impl std::ops::AddAssign for SearchCost {
    fn add_assign(&mut self, o: SearchCost) {
        self.node_evaluations += o.node_evaluations;
        self.refinements += o.refinements;
        self.exact_evaluations += o.exact_evaluations;
    }
}

/// One stroke's communication points as the changeovers of a pump box see them, with the
/// search's cells over the changeover time.
#[derive(Debug, Clone)]
pub struct StrokeWindow {
    pump: PumpBox,
    /// The points (s, absolute times) that the longest changeover of the box reaches, in
    /// increasing time.
    times: Vec<f64>,
    /// Their time left in the stroke, d_i = T − τ_i (s).
    left: Vec<f64>,
    /// Their time in the stroke τ_i (s), as the pump takes it.
    into: Vec<f64>,
    /// The cells' ends over [t_lo, t_hi] (s), kinks and box ends among them.
    nodes: Vec<f64>,
    /// g_i at every node, point-major (point, node).
    value: Vec<f64>,
    /// The slope g_i' at every node from its right (the point active at a kink),
    /// point-major.
    slope: Vec<f64>,
    /// The points that enter the changeover at a node: (node, point).
    entering: Vec<(usize, usize)>,
    /// The flow stall ends, one when the stall is known.
    stalls: Vec<f64>,
    /// φ and its slope at every node, per stall end: (stall, node).
    factors: Vec<(f64, f64)>,
    /// The cells' widths (s).
    widths: Vec<f64>,
}

/// The weighted sums G = Σ_i w_i g_i at every node and their slopes from the right and from
/// the left (a reusable buffer).
#[derive(Debug, Clone, Default)]
pub struct NodeSums {
    g: Vec<f64>,
    right: Vec<f64>,
    left: Vec<f64>,
}

impl NodeSums {
    /// The largest |G| over the nodes.
    pub fn largest(&self) -> f64 {
        self.g.iter().fold(0.0, |m, x| m.max(x.abs()))
    }
}

/// The node sums of a set of weight vectors, for weights that are their combinations
/// ([`StrokeWindow::basis`]).
#[derive(Debug, Clone)]
pub struct Basis {
    sums: Vec<NodeSums>,
}

/// g(t_c) = (π/t_c) sin(2π d/t_c) and its slope in t_c, for a point d before the end of
/// its stroke that the changeover reaches (t_c ≥ d).
fn term(d: f64, t: f64) -> (f64, f64) {
    let phase = 2.0 * PI * d / t;
    let (sin, cos) = phase.sin_cos();
    (PI / t * sin, -PI / (t * t) * (sin + phase * cos))
}

impl StrokeWindow {
    /// The window of the stroke whose communication points are `times` (s, any order; those
    /// no changeover of the box reaches are dropped). The box must satisfy the domain of
    /// [`PumpBox::rate_range`] (0 < t_lo ≤ t_hi < T or [0, 0], 0 ≤ s_lo ≤ s_hi ≤ 1), and the
    /// times must lie in one stroke.
    pub fn new(pump: &PumpBox, times: &[f64]) -> Result<StrokeWindow, String> {
        StrokeWindow::with_cell(pump, times, StrokeWindow::cell(pump))
    }

    /// The widest cell of the search for `pump` (s): [`CELL_FRACTION`] of the shortest
    /// changeover time (1 s without a changeover: there is nothing to search).
    pub fn cell(pump: &PumpBox) -> f64 {
        if pump.changeover.lower > 0.0 {
            CELL_FRACTION * pump.changeover.lower
        } else {
            1.0
        }
    }

    /// [`StrokeWindow::new`] with cells of at most `cell` s (the resolution check): the box
    /// checked, the points some changeover reaches, the cells' nodes, the terms at them, the
    /// stalls' factors.
    pub fn with_cell(pump: &PumpBox, times: &[f64], cell: f64) -> Result<StrokeWindow, String> {
        let (lo, hi) = (pump.changeover.lower, pump.changeover.upper);
        check_window(pump, cell)?;
        let (times, into) = reached_points(pump, times)?;
        let period = pump.stroke_period;
        let mut left: Vec<f64> = into.iter().map(|tau| (period - tau).min(hi)).collect();
        let nodes = cell_nodes(&mut left, (lo, hi), cell);
        let (value, slope, entering) = node_terms(&left, &nodes);
        let (s_lo, s_hi) = (pump.flow_stall.lower, pump.flow_stall.upper);
        let stalls = if s_lo == s_hi {
            vec![s_lo]
        } else {
            vec![s_lo, s_hi]
        };
        let mut window = StrokeWindow {
            pump: pump.clone(),
            times,
            left,
            into,
            nodes,
            value,
            slope,
            entering,
            stalls,
            factors: Vec::new(),
            widths: Vec::new(),
        };
        window.widths = window.nodes.windows(2).map(|w| w[1] - w[0]).collect();
        window.factors = (0..window.stalls.len())
            .flat_map(|j| {
                let s = window.stalls[j];
                window
                    .nodes
                    .iter()
                    .map(move |&t| (s, t))
                    .collect::<Vec<_>>()
            })
            .map(|(s, t)| window.factor(t, s))
            .collect();
        Ok(window)
    }

    /// The communication points that some changeover of the box reaches (s), increasing:
    /// the weights of [`StrokeWindow::range`] follow this order.
    pub fn times(&self) -> &[f64] {
        &self.times
    }

    /// Their time left in the stroke (s), in the same order: two windows with the same
    /// times left are searched alike.
    pub fn time_left(&self) -> &[f64] {
        &self.left
    }

    /// The number of cells of the search over the changeover time.
    pub fn cells(&self) -> usize {
        self.nodes.len().saturating_sub(1)
    }

    /// φ(t_c, s) = s/(1 − s t_c/(2T)) and its slope in t_c.
    fn factor(&self, t: f64, s: f64) -> (f64, f64) {
        let f = s / (1.0 - s * t / (2.0 * self.pump.stroke_period));
        (f, f * f / (2.0 * self.pump.stroke_period))
    }

    /// Σ_i w_i s_q'(t_i) of the pump at (t_c, s), each rate from
    /// [`crate::pump::Pump::flow_rate_derivative`] itself: the direct form.
    pub fn weighted_sum(&self, weights: &[f64], changeover: f64, flow_stall: f64) -> f64 {
        let pump = self.pump.at(changeover, flow_stall);
        self.into
            .iter()
            .zip(weights)
            .map(|(&tau, w)| w * pump.flow_rate_derivative_in_stroke(tau))
            .sum()
    }

    /// The stroke's rates s_q'(t_i) at its points for the pump at (t_c, s) (1/s).
    pub fn rates(&self, changeover: f64, flow_stall: f64) -> Vec<f64> {
        let pump = self.pump.at(changeover, flow_stall);
        self.times
            .iter()
            .map(|&t| pump.flow_rate_derivative(t))
            .collect()
    }

    /// The slope and the curvature in t_c of the curve Φ_s at t (s), with the points of
    /// `left ≤ active` active (those of the cell being refined).
    fn slope_at(&self, weights: &[f64], t: f64, s: f64, active: f64) -> (f64, f64) {
        let (mut g, mut dg, mut ddg) = (0.0, 0.0, 0.0);
        let u = 1.0 / t;
        for (&d, w) in self.left.iter().zip(weights) {
            if d <= active && *w != 0.0 {
                let psi = 2.0 * PI * d * u;
                let (sin, cos) = psi.sin_cos();
                g += w * sin;
                dg += w * (sin + psi * cos);
                ddg += w * ((2.0 - psi * psi) * sin + 4.0 * psi * cos);
            }
        }
        let (g, dg, ddg) = (PI * u * g, -PI * u * u * dg, PI * u * u * u * ddg);
        let (f, df) = self.factor(t, s);
        let ddf = 2.0 * df * f / (2.0 * self.pump.stroke_period);
        (df * g + f * dg, ddf * g + 2.0 * df * dg + f * ddg)
    }

    /// An upper bound of |Φ| over the box: Σ |w_i| · max φ · π/t_lo, the scale of the
    /// search's margins.
    fn scale(&self, weights: &[f64]) -> f64 {
        let t_lo = self.pump.changeover.lower.max(f64::MIN_POSITIVE);
        let s = self.pump.flow_stall.upper;
        let (f, _) = self.factor(self.pump.changeover.upper, s);
        weights.iter().map(|w| w.abs()).sum::<f64>() * f * PI / t_lo
    }

    /// The node sums of `weights` into `out`.
    pub fn sums(&self, weights: &[f64], out: &mut NodeSums) {
        let nn = self.nodes.len();
        out.g.clear();
        out.g.resize(nn, 0.0);
        out.right.clear();
        out.right.resize(nn, 0.0);
        for (i, &w) in weights.iter().enumerate() {
            if w == 0.0 {
                continue;
            }
            let (v, s) = (
                &self.value[i * nn..(i + 1) * nn],
                &self.slope[i * nn..(i + 1) * nn],
            );
            axpy(w, v, &mut out.g);
            axpy(w, s, &mut out.right);
        }
        out.left.clear();
        out.left.extend_from_slice(&out.right);
        for &(k, i) in &self.entering {
            out.left[k] -= weights[i] * self.slope[i * nn + k];
        }
    }

    /// The node sums of each of `vectors` (weights over [`StrokeWindow::times`]): the
    /// weights c · vectors then have the node sums c · basis ([`StrokeWindow::sums_in`]).
    pub fn basis(&self, vectors: &[Vec<f64>]) -> Basis {
        Basis {
            sums: vectors
                .iter()
                .map(|v| {
                    let mut s = NodeSums::default();
                    self.sums(v, &mut s);
                    s
                })
                .collect(),
        }
    }

    /// The node sums of the weights Σ_k c_k v_k, from the basis of the v_k (coefficients
    /// that are 0 cost nothing).
    pub fn sums_in(&self, basis: &Basis, coefficients: &[f64], out: &mut NodeSums) {
        let nn = self.nodes.len();
        for v in [&mut out.g, &mut out.right, &mut out.left] {
            v.clear();
            v.resize(nn, 0.0);
        }
        for (b, &c) in basis.sums.iter().zip(coefficients) {
            if c == 0.0 {
                continue;
            }
            axpy(c, &b.g, &mut out.g);
            axpy(c, &b.right, &mut out.right);
            axpy(c, &b.left, &mut out.left);
        }
    }

    /// The estimated (smallest, largest) Φ over the box: the best of the cells' ends and
    /// their interpolants' extremes (not attained; within the interpolant's error of the
    /// exact extremes, module documentation). For choosing where to refine.
    pub fn estimate(&self, weights: &[f64], cost: &mut SearchCost) -> [f64; 2] {
        let mut sums = NodeSums::default();
        self.sums(weights, &mut sums);
        self.estimate_sums(&sums, cost)
    }

    /// [`StrokeWindow::estimate`] from the node sums.
    pub fn estimate_sums(&self, sums: &NodeSums, cost: &mut SearchCost) -> [f64; 2] {
        let nn = self.nodes.len();
        if self.times.is_empty() || nn > MAX_NODES {
            let mut out = [f64::INFINITY, f64::NEG_INFINITY];
            self.scan(sums, cost, true, |_, _, lo, hi| {
                out[0] = out[0].min(lo.0);
                out[1] = out[1].max(hi.0);
            });
            return out;
        }
        cost.node_evaluations += (nn * self.stalls.len()) as u64;
        let (g, right, left) = (&sums.g[..nn], &sums.right[..nn], &sums.left[..nn]);
        let mut values = [0.0_f64; 2 * MAX_NODES];
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for j in 0..self.stalls.len() {
            let f = &self.factors[j * nn..(j + 1) * nn];
            for ((v, fk), gk) in values[j * nn..(j + 1) * nn].iter_mut().zip(f).zip(g) {
                *v = fk.0 * gk;
                lo = lo.min(*v);
                hi = hi.max(*v);
            }
        }
        let (best_lo, best_hi) = (lo, hi);
        for j in 0..self.stalls.len() {
            let f = &self.factors[j * nn..(j + 1) * nn];
            let v = &values[j * nn..(j + 1) * nn];
            for c in 0..nn - 1 {
                let (p0, p1) = (v[c], v[c + 1]);
                let width = self.widths[c];
                let m0 = (f[c].1 * g[c] + f[c].0 * right[c]) * width;
                let m1 = (f[c + 1].1 * g[c + 1] + f[c + 1].0 * left[c + 1]) * width;
                let reach = 4.0 / 27.0 * (m0.abs() + m1.abs());
                if p0.max(p1) + reach < best_hi && p0.min(p1) - reach > best_lo {
                    continue;
                }
                let (l, h) = hermite_extremes(p0, m0, p1, m1);
                lo = lo.min(l.0);
                hi = hi.max(h.0);
            }
        }
        [lo, hi]
    }

    /// Every cell and flow stall end: `visit(cell, stall index, (interpolated minimum, at),
    /// (interpolated maximum, at))`, the cells' ends included in both, `at` in [0, 1]
    /// across the cell. With a single node (a known changeover time) one visit of cell 0.
    /// With `filter`, the cells whose interpolant cannot beat the best node (its deviation
    /// from the ends' values is at most 4/27 of the sum of its end slopes per cell) are
    /// visited with their ends only.
    fn scan(
        &self,
        sums: &NodeSums,
        cost: &mut SearchCost,
        filter: bool,
        mut visit: impl FnMut(usize, usize, (f64, f64), (f64, f64)),
    ) {
        if self.times.is_empty() {
            for j in 0..self.stalls.len() {
                visit(0, j, (0.0, 0.0), (0.0, 0.0));
            }
            return;
        }
        let nn = self.nodes.len();
        cost.node_evaluations += (nn * self.stalls.len()) as u64;
        let (g, right, left) = (&sums.g, &sums.right, &sums.left);
        if nn == 1 {
            for j in 0..self.stalls.len() {
                let v = self.factors[j].0 * g[0];
                visit(0, j, (v, 0.0), (v, 0.0));
            }
            return;
        }
        // the curve's values at the nodes, per stall, and the best of them
        let mut values = [0.0_f64; 2 * MAX_NODES];
        let (mut best_lo, mut best_hi) = (f64::INFINITY, f64::NEG_INFINITY);
        let small = nn <= MAX_NODES;
        if small {
            for j in 0..self.stalls.len() {
                let f = &self.factors[j * nn..(j + 1) * nn];
                for k in 0..nn {
                    let v = f[k].0 * g[k];
                    values[j * nn + k] = v;
                    best_lo = best_lo.min(v);
                    best_hi = best_hi.max(v);
                }
            }
        }
        let filter = filter && small;
        for j in 0..self.stalls.len() {
            let f = &self.factors[j * nn..(j + 1) * nn];
            for c in 0..nn - 1 {
                let width = self.nodes[c + 1] - self.nodes[c];
                let (fa, fb) = (f[c], f[c + 1]);
                let (p0, p1) = if small {
                    (values[j * nn + c], values[j * nn + c + 1])
                } else {
                    (fa.0 * g[c], fb.0 * g[c + 1])
                };
                let m0 = (fa.1 * g[c] + fa.0 * right[c]) * width;
                let m1 = (fb.1 * g[c + 1] + fb.0 * left[c + 1]) * width;
                if filter {
                    let reach = 4.0 / 27.0 * (m0.abs() + m1.abs());
                    if p0.max(p1) + reach < best_hi && p0.min(p1) - reach > best_lo {
                        let (lo, hi) = if p0 <= p1 {
                            ((p0, 0.0), (p1, 1.0))
                        } else {
                            ((p1, 1.0), (p0, 0.0))
                        };
                        visit(c, j, lo, hi);
                        continue;
                    }
                }
                let (lo, hi) = hermite_extremes(p0, m0, p1, m1);
                visit(c, j, lo, hi);
            }
        }
    }

    /// The exact (smallest, largest) Φ over the box with the points that attain them
    /// (module documentation: exact in the flow stall, a search of cells of [`CELL_FRACTION`] t_lo in
    /// the changeover time); `weights` follow [`StrokeWindow::times`].
    pub fn range(&self, weights: &[f64], cost: &mut SearchCost) -> [StrokeExtreme; 2] {
        assert_eq!(weights.len(), self.times.len(), "one weight per point");
        let mut best = [
            StrokeExtreme {
                value: f64::INFINITY,
                changeover: f64::NAN,
                flow_stall: f64::NAN,
            },
            StrokeExtreme {
                value: f64::NEG_INFINITY,
                changeover: f64::NAN,
                flow_stall: f64::NAN,
            },
        ];
        if self.times.is_empty() {
            // no changeover reaches a point: the stroke loads none of them
            let e = StrokeExtreme {
                value: 0.0,
                changeover: self.pump.changeover.lower,
                flow_stall: self.pump.flow_stall.lower,
            };
            return [e, e];
        }
        // the cells' interpolated extremes, then the candidates within the margin
        let mut sums = NodeSums::default();
        self.sums(weights, &mut sums);
        let mut cells: Vec<CellExtremes> = Vec::new();
        let mut estimate = [f64::INFINITY, f64::NEG_INFINITY];
        self.scan(&sums, cost, true, |c, j, lo, hi| {
            estimate[0] = estimate[0].min(lo.0);
            estimate[1] = estimate[1].max(hi.0);
            cells.push((c, j, [lo, hi]));
        });
        let margin = REFINE_MARGIN * self.scale(weights);
        // the candidates of each side, refined where inside a cell, evaluated by the direct
        // form once each
        for side in 0..2 {
            let mut points: Vec<(f64, f64)> = Vec::new();
            for &(c, j, ext) in &cells {
                let (v, at) = ext[side];
                let near = if side == 0 {
                    v <= estimate[0] + margin
                } else {
                    v >= estimate[1] - margin
                };
                if !near {
                    continue;
                }
                let s = self.stalls[j];
                let t = if self.nodes.len() == 1 {
                    self.nodes[0]
                } else if at <= 0.0 || at >= 1.0 {
                    self.nodes[c + at as usize]
                } else {
                    cost.refinements += 1;
                    self.refine(weights, c, s, at, cost)
                };
                if !points.contains(&(t, s)) {
                    points.push((t, s));
                }
            }
            for (t, s) in points {
                cost.exact_evaluations += 1;
                let e = StrokeExtreme {
                    value: self.weighted_sum(weights, t, s),
                    changeover: t,
                    flow_stall: s,
                };
                let better = if side == 0 {
                    e.value < best[0].value
                } else {
                    e.value > best[1].value
                };
                if better {
                    best[side] = e;
                }
            }
        }
        best
    }

    /// The stationary point of Φ_s in cell `c` from the interpolant's, `at` across the
    /// cell: Newton's method on the exact slope, kept inside the cell, until the step is
    /// below 1e-13 s (the interpolant's point is within about 1e-6 s of it, so one or two
    /// steps).
    fn refine(&self, weights: &[f64], c: usize, s: f64, at: f64, cost: &mut SearchCost) -> f64 {
        let (a, b) = (self.nodes[c], self.nodes[c + 1]);
        let mut t = a + at * (b - a);
        for _ in 0..8 {
            cost.exact_evaluations += 1;
            let (d1, d2) = self.slope_at(weights, t, s, a);
            if !(d2 != 0.0) {
                break;
            }
            let next = (t - d1 / d2).clamp(a, b);
            let moved = (next - t).abs();
            t = next;
            if moved <= 1e-13 {
                break;
            }
        }
        t
    }
}

/// Checks the changeover box of `pump` (0 < lower ≤ upper < stroke_period, or none) and
/// the `cell` (s).
fn check_window(pump: &PumpBox, cell: f64) -> Result<(), String> {
    let (lo, hi) = (pump.changeover.lower, pump.changeover.upper);
    if !(hi < pump.stroke_period && (lo > 0.0 || hi == 0.0)) {
        return Err(format!(
            "changeover_time [{lo}, {hi}] s: the per-stroke search needs 0 < lower ≤ upper < stroke_period = {} s (or no changeover)",
            pump.stroke_period
        ));
    }
    if !(cell > 0.0) {
        return Err(format!("cell = {cell} s must be positive"));
    }
    Ok(())
}

/// The points of `times` (s) that the longest changeover of `pump` reaches, increasing, and
/// their times into the stroke (s); an error if they span more than one stroke.
fn reached_points(pump: &PumpBox, times: &[f64]) -> Result<(Vec<f64>, Vec<f64>), String> {
    let hi = pump.changeover.upper;
    // a point is kept when the longest changeover reaches it, by the pump's own test
    // (τ ≥ T − t_c); its kink T − τ is held inside the box (it may differ from the
    // pump's threshold by rounding, where the point's rate is 0 to rounding either way)
    let nominal = pump.nominal();
    let period = pump.stroke_period;
    let mut points: Vec<(f64, f64)> = times
        .iter()
        .map(|&t| (t, nominal.time_in_stroke(t)))
        .filter(|&(_, tau)| hi > 0.0 && tau >= period - hi)
        .collect();
    points.sort_by(|a, b| a.0.total_cmp(&b.0));
    if let (Some(first), Some(last)) = (points.first(), points.last()) {
        if last.0 - first.0 >= pump.stroke_period {
            return Err("the times of a stroke window span more than one stroke".into());
        }
    }
    Ok(points.into_iter().unzip())
}

/// The nodes of the cells (at most `cell` s) between the box's ends `(lo, hi)` and the kinks
/// `left` inside; each kink moved exactly onto its break.
fn cell_nodes(left: &mut [f64], (lo, hi): (f64, f64), cell: f64) -> Vec<f64> {
    // the cells: every piece between the box's ends and the kinks inside, cut evenly;
    // breaks closer than 1e-12 s are one, and each kink sits exactly on its break
    let mut breaks: Vec<f64> = left.iter().copied().filter(|&d| d > lo && d < hi).collect();
    breaks.extend([lo, hi]);
    breaks.sort_by(f64::total_cmp);
    breaks.dedup_by(|b, a| *b - *a <= 1e-12);
    for d in left.iter_mut() {
        if let Some(&b) = breaks.iter().find(|&&b| (b - *d).abs() <= 1e-12) {
            *d = b;
        }
    }
    let mut nodes = vec![breaks[0]];
    for w in breaks.windows(2) {
        let cells = ((w[1] - w[0]) / cell * (1.0 - 1e-9)).ceil().max(1.0) as usize;
        for c in 1..cells {
            nodes.push(w[0] + (w[1] - w[0]) * c as f64 / cells as f64);
        }
        nodes.push(w[1]);
    }
    nodes
}

/// The terms g and their slopes dg of every kink `left` at every node (kink by kink), and
/// the (node, kink) pairs where a kink sits on its node.
fn node_terms(left: &[f64], nodes: &[f64]) -> (Vec<f64>, Vec<f64>, Vec<(usize, usize)>) {
    let (n, nn) = (left.len(), nodes.len());
    let mut value = vec![0.0; n * nn];
    let mut slope = vec![0.0; n * nn];
    let mut entering = Vec::new();
    for (i, &d) in left.iter().enumerate() {
        for (k, &t) in nodes.iter().enumerate() {
            if d <= t && t > 0.0 {
                let (g, dg) = term(d, t);
                value[i * nn + k] = g;
                slope[i * nn + k] = dg;
                if d == t {
                    entering.push((k, i));
                }
            }
        }
    }
    (value, slope, entering)
}

/// A cell's interpolated extremes: (cell, stall index, [(minimum, at), (maximum, at)]).
type CellExtremes = (usize, usize, [(f64, f64); 2]);

/// y += a x, element by element.
fn axpy(a: f64, x: &[f64], y: &mut [f64]) {
    for (yk, xk) in y.iter_mut().zip(x) {
        *yk += a * xk;
    }
}

/// The extremes over [0, 1] of the cubic Hermite interpolant of p(0) = p0, p'(0) = m0,
/// p(1) = p1, p'(1) = m1 (slopes per unit of the cell): ((minimum, at), (maximum, at)),
/// the ends included.
fn hermite_extremes(p0: f64, m0: f64, p1: f64, m1: f64) -> ((f64, f64), (f64, f64)) {
    // p(x) = p0 + m0 x + c2 x² + c3 x³
    let c2 = 3.0 * (p1 - p0) - 2.0 * m0 - m1;
    let c3 = 2.0 * (p0 - p1) + m0 + m1;
    let p = |x: f64| p0 + x * (m0 + x * (c2 + x * c3));
    let mut lo = if p0 <= p1 { (p0, 0.0) } else { (p1, 1.0) };
    let mut hi = if p0 >= p1 { (p0, 0.0) } else { (p1, 1.0) };
    // p'(x) = m0 + 2 c2 x + 3 c3 x² = 0
    let (qa, qb, qc) = (3.0 * c3, 2.0 * c2, m0);
    let mut roots = [f64::NAN; 2];
    if qa.abs() <= 1e-14 * (qb.abs() + qc.abs()) {
        if qb != 0.0 {
            roots[0] = -qc / qb;
        }
    } else {
        let disc = qb * qb - 4.0 * qa * qc;
        if disc >= 0.0 {
            let q = -0.5 * (qb + qb.signum() * disc.sqrt());
            roots = [q / qa, if q != 0.0 { qc / q } else { f64::NAN }];
        }
    }
    for x in roots {
        if x > 0.0 && x < 1.0 {
            let v = p(x);
            if v < lo.0 {
                lo = (v, x);
            }
            if v > hi.0 {
                hi = (v, x);
            }
        }
    }
    (lo, hi)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::interval::Interval;
    use rand::{Rng, SeedableRng};

    fn pump_box(period: f64, changeover: (f64, f64), stall: (f64, f64)) -> PumpBox {
        PumpBox {
            stroke_period: period,
            pressure_drop: 0.5,
            changeover: Interval::new("changeover_time", "s", changeover.0, changeover.1).unwrap(),
            flow_stall: Interval::new("flow_stall", "", stall.0, stall.1).unwrap(),
        }
    }

    /// The communication points of stroke `k` on a grid of `step` (s).
    fn stroke_times(period: f64, step: f64, k: usize) -> Vec<f64> {
        let first = (k as f64 * period / step).ceil() as usize;
        (first..)
            .map(|n| n as f64 * step)
            .take_while(|&t| t < (k + 1) as f64 * period - 1e-12)
            .collect()
    }

    fn lin(i: Interval, k: usize, n: usize) -> f64 {
        if k + 1 == n {
            i.upper
        } else {
            i.lower + (i.upper - i.lower) * k as f64 / (n - 1) as f64
        }
    }

    /// Random weights on random boxes (grids and strokes of several kinds): a dense grid of
    /// the box (4001 changeover times, 9 stalls) never leaves the range and comes within its
    /// own resolution of both ends; each end is the direct form at its attaining point, a
    /// point of the box.
    #[test]
    fn the_range_holds_a_dense_grid_and_is_attained() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(32);
        let mut refined = 0;
        for case in 0..60 {
            let period = rng.gen_range(1.5..6.0);
            let a = rng.gen_range(0.1..0.3);
            let b = if case % 7 == 0 {
                a
            } else {
                a + rng.gen_range(0.0..0.3)
            };
            let (s0, s1) = match case % 3 {
                0 => (0.8, 1.0),
                1 => (0.0, rng.gen_range(0.0..1.0)),
                _ => (0.9, 0.9),
            };
            let bx = pump_box(period, (a, b), (s0, s1));
            let step = [0.01, 0.005, 0.013][case % 3];
            let window = StrokeWindow::new(&bx, &stroke_times(period, step, 3 + case % 5)).unwrap();
            let n = window.times().len();
            let w: Vec<f64> = (0..n)
                .map(|i| (i as f64 * rng.gen_range(0.1..0.5) + rng.gen_range(0.0..6.0)).sin())
                .collect();
            let mut cost = SearchCost::default();
            let [lo, hi] = window.range(&w, &mut cost);
            refined += cost.refinements;
            for e in [lo, hi] {
                assert_eq!(e.value, window.weighted_sum(&w, e.changeover, e.flow_stall));
                assert!(a <= e.changeover && e.changeover <= b, "case {case}");
                assert!(s0 <= e.flow_stall && e.flow_stall <= s1);
            }
            let (mut g_lo, mut g_hi, mut step_max) = (f64::INFINITY, f64::NEG_INFINITY, 0.0_f64);
            let grid = 4001;
            for j in 0..9 {
                let mut previous = f64::NAN;
                for i in 0..grid {
                    let v = window.weighted_sum(
                        &w,
                        lin(bx.changeover, i, grid),
                        lin(bx.flow_stall, j, 9),
                    );
                    g_lo = g_lo.min(v);
                    g_hi = g_hi.max(v);
                    if i > 0 {
                        step_max = step_max.max((v - previous).abs());
                    }
                    previous = v;
                }
            }
            let tol = 1e-12 * window.scale(&w);
            assert!(
                g_lo >= lo.value - tol && g_hi <= hi.value + tol,
                "case {case}: grid [{g_lo}, {g_hi}] outside [{}, {}]",
                lo.value,
                hi.value
            );
            assert!(g_lo - lo.value <= step_max + tol && hi.value - g_hi <= step_max + tol);
        }
        assert!(refined > 5, "{refined} refinements");
    }

    /// Where the extreme lies inside a cell, the refined point beats every node and the
    /// slope vanishes there; a point changeover time or a point stall leaves one curve.
    #[test]
    fn interior_extremes_are_stationary_points() {
        let bx = pump_box(2.2, (0.2, 0.3), (0.8, 1.0));
        let window = StrokeWindow::new(&bx, &stroke_times(2.2, 0.01, 2)).unwrap();
        assert_eq!(window.times().len(), 30);
        assert_eq!(window.cells(), 30);
        let mut interior = 0;
        for k in 0..30 {
            let w: Vec<f64> = (0..30).map(|i| ((i + k) as f64 * 0.31).cos()).collect();
            let mut cost = SearchCost::default();
            let [lo, hi] = window.range(&w, &mut cost);
            for (e, sign) in [(lo, -1.0), (hi, 1.0)] {
                let on_node = window.nodes.contains(&e.changeover);
                if !on_node {
                    interior += 1;
                    let (d, _) = window.slope_at(&w, e.changeover, e.flow_stall, e.changeover);
                    let scale = window.scale(&w);
                    assert!(d.abs() < 1e-7 * scale, "slope {d} at {}", e.changeover);
                    for &t in &window.nodes {
                        let v = window.weighted_sum(&w, t, e.flow_stall);
                        assert!(sign * (e.value - v) >= -1e-12 * scale);
                    }
                }
            }
        }
        assert!(interior > 10, "{interior}");
        let point = StrokeWindow::new(
            &pump_box(2.2, (0.25, 0.25), (0.9, 0.9)),
            &stroke_times(2.2, 0.01, 1),
        )
        .unwrap();
        let w = vec![1.0; point.times().len()];
        let [lo, hi] = point.range(&w, &mut SearchCost::default());
        assert_eq!(lo, hi);
        assert_eq!(lo.value, point.weighted_sum(&w, 0.25, 0.9));
    }

    /// With a single weight the range is the rate's own exact range at that time
    /// ([`PumpBox::rate_range`], which finds its stationary points in closed form).
    #[test]
    fn one_weight_gives_the_rate_range() {
        let bx = pump_box(2.2, (0.2, 0.3), (0.8, 1.0));
        let times = stroke_times(2.2, 0.01, 4);
        let window = StrokeWindow::new(&bx, &times).unwrap();
        for (i, &t) in window.times().iter().enumerate() {
            let mut w = vec![0.0; window.times().len()];
            w[i] = 1.0;
            let [lo, hi] = window.range(&w, &mut SearchCost::default());
            let [rlo, rhi] = bx.rate_range(t);
            let scale = window.scale(&w);
            assert!(
                (lo.value - rlo.rate).abs() <= 1e-12 * scale,
                "t = {t}: {} vs {}",
                lo.value,
                rlo.rate
            );
            assert!(
                (hi.value - rhi.rate).abs() <= 1e-12 * scale,
                "t = {t}: {} vs {}",
                hi.value,
                rhi.rate
            );
        }
    }

    /// No changeover: nothing to reach; a window over two strokes is refused.
    #[test]
    fn degenerate_windows() {
        let none = StrokeWindow::new(
            &pump_box(2.2, (0.0, 0.0), (0.8, 1.0)),
            &stroke_times(2.2, 0.01, 0),
        )
        .unwrap();
        assert!(none.times().is_empty());
        let [lo, hi] = none.range(&[], &mut SearchCost::default());
        assert_eq!((lo.value, hi.value), (0.0, 0.0));
        let mut two = stroke_times(2.2, 0.01, 0);
        two.extend(stroke_times(2.2, 0.01, 1));
        let e = StrokeWindow::new(&pump_box(2.2, (0.2, 0.3), (0.8, 1.0)), &two).unwrap_err();
        assert!(e.contains("more than one stroke"), "{e}");
    }
}
