//! The pump with an uncertain changeover, and the exact range of the rate at which its flow
//! changes: the quantity that, times ρ l q̄, is the plug-inertia load on a section.
//!
//! The stroke period T is set by the operator (the stroke rate) and is fixed; the
//! changeover time t_c and the flow stall s of the S-valve swing are uncertain, each an
//! interval ([`PumpBox`]). At one point of the box the pump is a [`Pump`], whose flow factor
//! changes at ([`Pump::flow_rate_derivative`])
//!
//! ```text
//! s_q'(t) = s/(1 − s t_c/(2T)) · (π/t_c) · sin(2π d/t_c)   if t_c ≥ d,   else 0,
//! ```
//!
//! with d = T − (t mod T) ∈ (0, T] the time left in the stroke (the changeover occupies the
//! last t_c of every stroke). The rate is not monotone in t_c: the deceleration's timing
//! moves with it. Its exact range over the box at one time t:
//!
//! - In s, for fixed t_c, the rate is the factor s/(1 − s w̄) (w̄ = t_c/(2T) < ½, so the
//!   factor increases with s, from 0) times a quantity that does not depend on s: its
//!   extremes over s lie at the two ends s_lo, s_hi. So the extremes over the box are the
//!   extremes, over t_c, of the two curves s = s_lo and s = s_hi.
//! - In t_c, for fixed s: with u = 2π d/t_c ∈ (0, 2π] on the part of the interval where the
//!   window is active, the rate is (s/(2d)) · h(u). Because t_c < T and s ≤ 1,
//!   u > 2πd/T ≥ 2κ, and
//!
//! ```text
//! h(u) = u² sin u / (u − κ),   κ = sπd/T,   h'(u) = u Q(u) / (u − κ)²,
//! Q(u) = (u − 2κ) sin u + u (u − κ) cos u,
//! Q'(u) = 3 (u − κ) cos u + (1 − u (u − κ)) sin u.
//! ```
//!
//!   On (0, π/2] both terms of Q are non-negative and the first positive: Q is positive. On
//!   [π, 3π/2] both are non-positive and the second negative: Q is negative. On (π/2, π)
//!   Q' is negative (cos u is negative, and u(u − κ) exceeds u²/2, more than π²/8, itself
//!   more than 1); on (3π/2, 2π) Q' is positive (both terms). So h has exactly two
//!   stationary points, a maximum u₁ in (π/2, π) and a minimum u₂ in (3π/2, 2π), each the
//!   root of a strictly monotone Q in its bracket, found by bisection to the last bit. The
//!   extremes over [t_lo, t_hi] are among the ends (where t_lo < d the window is inactive
//!   and the rate 0) and the stationary points inside.
//!
//! Every candidate is evaluated with [`Pump::flow_rate_derivative`] itself (the direct
//! form), so each extreme is the rate of a pump in the box: the range is attained. A test
//! holds it against a dense grid of the box.

use crate::interval::Interval;
use crate::pump::Pump;
use std::f64::consts::PI;

/// The pump with its uncertain changeover: stroke period and pressure drop fixed, the
/// changeover time and the flow stall intervals.
#[derive(Debug, Clone, PartialEq)]
pub struct PumpBox {
    /// Stroke period T (s), set by the operator.
    pub stroke_period: f64,
    /// Fraction of the outlet pressure lost at the deepest point of the changeover.
    pub pressure_drop: f64,
    /// Changeover time t_c (s): 0 < lower ≤ upper < T, or [0, 0] (no changeover).
    pub changeover: Interval,
    /// Fraction of the flow lost at the deepest point of the changeover, in [0, 1].
    pub flow_stall: Interval,
}

/// One end of the rate's range and the point of the box that attains it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Extreme {
    /// The flow factor's rate s_q'(t) (1/s).
    pub rate: f64,
    /// The changeover time that attains it (s).
    pub changeover: f64,
    /// The flow stall that attains it.
    pub flow_stall: f64,
}

impl PumpBox {
    /// The pump at one point of the box.
    pub fn at(&self, changeover: f64, flow_stall: f64) -> Pump {
        Pump {
            stroke_period: self.stroke_period,
            changeover,
            pressure_drop: self.pressure_drop,
            flow_stall,
        }
    }

    /// The pump at the box's midpoint (the midpoint state's pulsation).
    pub fn nominal(&self) -> Pump {
        self.at(self.changeover.mid(), self.flow_stall.mid())
    }

    /// True when both intervals are single values.
    pub fn is_point(&self) -> bool {
        self.changeover.lower == self.changeover.upper
            && self.flow_stall.lower == self.flow_stall.upper
    }

    /// The exact (smallest, largest) flow factor rate s_q'(t) over the box at time t (s),
    /// with the points that attain them (see the module documentation). The proof needs
    /// 0 < t_lo ≤ t_hi < T (or [0, 0]) and 0 ≤ s_lo ≤ s_hi ≤ 1, which
    /// [`crate::params::PipelineParams`] checks when it reads the parameters.
    pub fn rate_range(&self, t: f64) -> [Extreme; 2] {
        assert!(
            self.changeover.upper < self.stroke_period
                && self.flow_stall.lower >= 0.0
                && self.flow_stall.upper <= 1.0,
            "rate_range outside its proof's domain: {self:?}"
        );
        let mut lo = Extreme {
            rate: f64::INFINITY,
            changeover: f64::NAN,
            flow_stall: f64::NAN,
        };
        let mut hi = Extreme {
            rate: f64::NEG_INFINITY,
            ..lo
        };
        for s in self.flow_stall.ends() {
            for changeover in self.candidates(t, s) {
                let rate = self.at(changeover, s).flow_rate_derivative(t);
                let e = Extreme {
                    rate,
                    changeover,
                    flow_stall: s,
                };
                if rate < lo.rate {
                    lo = e;
                }
                if rate > hi.rate {
                    hi = e;
                }
            }
        }
        [lo, hi]
    }

    /// The changeover times among which the rate's extremes over [t_lo, t_hi] lie, for the
    /// flow stall `s` at time t: the two ends and the stationary points inside.
    fn candidates(&self, t: f64, s: f64) -> Vec<f64> {
        let (a, b) = (self.changeover.lower, self.changeover.upper);
        let mut out = vec![a, b];
        let period = self.stroke_period;
        let d = period - self.at(a, s).time_in_stroke(t);
        if !(a > 0.0) || !(s > 0.0) || d >= period {
            return out;
        }
        // the window is active for t_c ≥ d: u = 2π d / t_c over [max(a, d), b]
        let (u_lo, u_hi) = (2.0 * PI * d / b, (2.0 * PI * d / a).min(2.0 * PI));
        if !(u_lo < u_hi) {
            return out;
        }
        let kappa = s * PI * d / period;
        let q = |u: f64| (u - 2.0 * kappa) * u.sin() + u * (u - kappa) * u.cos();
        // where 2κ > π/2 (d > T/4 and s near 1) the bracket (π/2, π) reaches below the
        // domain u > 2κ; Q is negative on the domain's part of it (no stationary point),
        // and whatever point the bisection returns there is only one more candidate,
        // evaluated directly: the range stays exact
        for (from, to) in [(0.5 * PI, PI), (1.5 * PI, 2.0 * PI)] {
            let u = bisect(q, from, to);
            if u > u_lo && u < u_hi {
                out.push(2.0 * PI * d / u);
            }
        }
        out
    }
}

/// The root of `f` in [from, to], where f changes sign once and is monotone, to the last
/// bit (bisection until the midpoint is an end).
fn bisect(f: impl Fn(f64) -> f64, mut from: f64, mut to: f64) -> f64 {
    let rising = f(from) < f(to);
    for _ in 0..200 {
        let mid = 0.5 * (from + to);
        if mid <= from || mid >= to {
            break;
        }
        if (f(mid) < 0.0) == rising {
            from = mid;
        } else {
            to = mid;
        }
    }
    0.5 * (from + to)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pump_box(changeover: (f64, f64), stall: (f64, f64)) -> PumpBox {
        PumpBox {
            stroke_period: 2.2,
            pressure_drop: 0.5,
            changeover: Interval::new("changeover_time", "s", changeover.0, changeover.1).unwrap(),
            flow_stall: Interval::new("flow_stall", "", stall.0, stall.1).unwrap(),
        }
    }

    fn lin(i: Interval, k: usize, n: usize) -> f64 {
        i.lower + (i.upper - i.lower) * k as f64 / (n - 1) as f64
    }

    /// A dense grid of (t_c, s) never leaves the range and comes within the grid's
    /// resolution of both ends, at times all over the changeover (and where some changeover
    /// times have not started); each end is the rate of the pump at its attaining point.
    #[test]
    fn dense_grid_stays_inside_and_reaches_both_ends() {
        let bx = pump_box((0.2, 0.3), (0.8, 1.0));
        let n = 401;
        for k in 0..160 {
            let t = 2.2 * 7.0 - 0.32 + 0.002 * k as f64;
            let [lo, hi] = bx.rate_range(t);
            for e in [lo, hi] {
                assert_eq!(
                    e.rate,
                    bx.at(e.changeover, e.flow_stall).flow_rate_derivative(t)
                );
                assert!(bx.changeover.lower <= e.changeover && e.changeover <= bx.changeover.upper);
            }
            let (mut seen_lo, mut seen_hi) = (f64::INFINITY, f64::NEG_INFINITY);
            for i in 0..n {
                for j in 0..21 {
                    let r = bx
                        .at(lin(bx.changeover, i, n), lin(bx.flow_stall, j, 21))
                        .flow_rate_derivative(t);
                    let tol = 1e-12 * hi.rate.abs().max(lo.rate.abs()).max(1.0);
                    assert!(
                        r >= lo.rate - tol && r <= hi.rate + tol,
                        "t = {t}: {r} outside [{}, {}]",
                        lo.rate,
                        hi.rate
                    );
                    seen_lo = seen_lo.min(r);
                    seen_hi = seen_hi.max(r);
                }
            }
            // the grid's t_c step is 2.5e-4 s: near a stationary point the rate differs by
            // O(step²) from its extreme, elsewhere the extreme is a grid point
            let scale = hi.rate.abs().max(lo.rate.abs()).max(1e-3);
            assert!(
                (seen_lo - lo.rate).abs() < 2e-5 * scale,
                "t = {t}: {seen_lo} vs {}",
                lo.rate
            );
            assert!(
                (seen_hi - hi.rate).abs() < 2e-5 * scale,
                "t = {t}: {seen_hi} vs {}",
                hi.rate
            );
        }
    }

    /// Random boxes — stroke periods 1–8 s, changeover ranges from a point to most of the
    /// stroke, flow stalls touching 0 and 1 — at random times: a dense grid never leaves
    /// the range and comes within its own resolution of both ends.
    #[test]
    fn random_boxes_against_a_dense_grid() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(22);
        let mut worst: f64 = 0.0;
        for case in 0..400 {
            let period = rng.gen_range(1.0..8.0);
            let a = rng.gen_range(0.02..0.6 * period);
            let b = if case % 10 == 0 {
                a
            } else {
                rng.gen_range(a..0.95 * period)
            };
            let (s0, s1) = match case % 4 {
                0 => (0.0, rng.gen_range(0.0..1.0)),
                1 => (rng.gen_range(0.0..1.0), 1.0),
                _ => {
                    let x: f64 = rng.gen_range(0.0..1.0);
                    (x, rng.gen_range(x..1.0))
                }
            };
            let bx = PumpBox {
                stroke_period: period,
                pressure_drop: 0.5,
                changeover: Interval::new("changeover_time", "s", a, b).unwrap(),
                flow_stall: Interval::new("flow_stall", "", s0, s1).unwrap(),
            };
            let peak = PI / a;
            for _ in 0..5 {
                // a time in the last b of a stroke, where the changeovers run
                let t = rng.gen_range(0.0..40.0_f64).floor() * period + period
                    - rng.gen_range(0.0..1.05 * b);
                let [lo, hi] = bx.rate_range(t);
                let n = 801;
                let (mut g_lo, mut g_hi, mut step) = (f64::INFINITY, f64::NEG_INFINITY, 0.0_f64);
                for j in 0..11 {
                    let mut previous = f64::NAN;
                    for i in 0..n {
                        let r = bx
                            .at(lin(bx.changeover, i, n), lin(bx.flow_stall, j, 11))
                            .flow_rate_derivative(t);
                        g_lo = g_lo.min(r);
                        g_hi = g_hi.max(r);
                        if i > 0 {
                            step = step.max((r - previous).abs());
                        }
                        previous = r;
                    }
                }
                let tol = 1e-12 * peak;
                assert!(
                    g_lo >= lo.rate - tol && g_hi <= hi.rate + tol,
                    "case {case}, t = {t}: grid [{g_lo}, {g_hi}] outside [{}, {}]",
                    lo.rate,
                    hi.rate
                );
                assert!(
                    g_lo - lo.rate <= step + tol && hi.rate - g_hi <= step + tol,
                    "case {case}, t = {t}"
                );
                worst = worst.max((g_lo - lo.rate).max(hi.rate - g_hi) / peak);
            }
        }
        assert!(worst < 1e-2, "{worst}");
    }

    /// The stationary points are interior extremes: at a time where the fastest changeover
    /// peaks late, the extreme lies strictly inside the t_c interval, and beats both ends.
    #[test]
    fn interior_extremes_are_found() {
        let bx = pump_box((0.2, 0.3), (0.9, 0.9));
        let mut interior = 0;
        for k in 0..300 {
            let t = 2.2 - 0.3 + 0.001 * k as f64;
            let ends = [0.2, 0.3].map(|c| bx.at(c, 0.9).flow_rate_derivative(t));
            let [lo, hi] = bx.rate_range(t);
            for (e, beats) in [(lo, -1.0), (hi, 1.0)] {
                if e.changeover > 0.2 + 1e-9 && e.changeover < 0.3 - 1e-9 {
                    interior += 1;
                    assert!(ends.iter().all(|r| beats * (e.rate - r) > 0.0), "t = {t}");
                }
            }
        }
        assert!(interior > 50, "{interior}");
    }

    #[test]
    fn a_point_box_is_the_pump_itself() {
        let bx = pump_box((0.25, 0.25), (0.9, 0.9));
        assert!(bx.is_point());
        for k in 0..500 {
            let t = 0.0047 * k as f64;
            let [lo, hi] = bx.rate_range(t);
            let r = bx.nominal().flow_rate_derivative(t);
            assert_eq!((lo.rate, hi.rate), (r, r), "t = {t}");
        }
        // no changeover at all: no pulsation
        let none = pump_box((0.0, 0.0), (0.8, 1.0));
        assert!((0..100).all(|k| none.rate_range(0.023 * k as f64) == none.rate_range(0.0)));
        assert_eq!(none.rate_range(2.1)[1].rate, 0.0);
    }

    /// The deepest deceleration of the fastest, fullest changeover: −s π/t_c/(1 − s w̄) at
    /// t_c = 0.2 s, s = 1, a quarter into it (the box's smallest rate over a stroke).
    #[test]
    fn the_deepest_deceleration_is_the_fastest_fullest_changeover() {
        let bx = pump_box((0.2, 0.3), (0.8, 1.0));
        let t = 2.2 - 0.2 + 0.05;
        let [lo, _] = bx.rate_range(t);
        let want = -PI / 0.2 / (1.0 - 0.2 / 4.4);
        assert!(
            (lo.rate - want).abs() < 1e-9 * want.abs(),
            "{} vs {want}",
            lo.rate
        );
        assert_eq!((lo.changeover, lo.flow_stall), (0.2, 1.0));
        let deepest = (0..2200)
            .map(|k| bx.rate_range(0.001 * k as f64)[0].rate)
            .fold(f64::INFINITY, f64::min);
        assert!(deepest >= want - 1e-9 * want.abs());
    }
}
