//! The exact range of the bend force over the box of uncertain parameters.
//!
//! Section model (the default, [`ParameterBox::section_range`]): the load on section i is
//! the plug inertia F = −ρ l_i q̄ s_q'(t) ([`crate::section`]). The uncertain inputs that
//! enter it are the density ρ, the mean flow q̄ and, through s_q'(t), the changeover time
//! and the flow stall (outlet pressure and friction do not: they load no section, see the
//! momentum balance). The exact range of s_q'(t) over the changeover's box is
//! [r_lo, r_hi] ([`crate::changeover::PumpBox::rate_range`], attained); (ρ, q̄) and
//! (t_c, s) are independent, so the set of (ρ, q̄, s_q') is the box
//! [ρ] × [q̄] × [r_lo, r_hi], and F is multilinear (affine in each coordinate) on it: its
//! extremes are at the eight vertices, which are evaluated.
//!
//! Elbow model ([`ParameterBox::force_range`], the load on one elbow): uncertain inputs,
//! each an interval: density ρ, outlet pressure p, mean flow q̄, friction gradient G_f. At time t the pump scales p and q̄ by the positive, parameter-free
//! factors s_p(t), s_q(t) ([`crate::pump`]), and the friction loss scales with the flow, so
//! the force on a bend of angle φ at friction length L and height z is
//!
//! ```text
//! F(ρ, p, q̄, G_f) = 2 sin(φ/2) A [ s_p p − s_q G_f L + ρ (v² − g z) ],   v = s_q q̄ / A.
//! ```
//!
//! Claim: its minimum and maximum over the box are attained at vertices.
//! Proof: F is affine in p and in G_f, and affine in ρ for fixed q̄; for fixed ρ it is a
//! monotone function of q̄ (it depends on q̄ only through ρ v², and v² is increasing in
//! q̄ ≥ 0). A function that is monotone in each coordinate separately (affine functions
//! are monotone) attains its extremes over a box at a vertex: take any maximiser, move
//! its first coordinate to the endpoint where F does not decrease (monotonicity in that
//! coordinate with the others fixed), then the second, and so on; after four moves the
//! point is a vertex and F has not decreased. Likewise for the minimum. Note that the
//! direction of monotonicity in ρ depends on q̄ (the sign of v² − g z), which is why all
//! 16 vertices are evaluated rather than two corners chosen by sign.

use crate::bends::{force, Concrete};
use crate::pump::Pulsation;

/// A closed interval [lower, upper].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Interval {
    /// Lower end.
    pub lower: f64,
    /// Upper end.
    pub upper: f64,
}

impl Interval {
    /// Checks lower ≤ upper (both finite); the error names the parameter pair.
    pub fn new(name: &str, unit: &str, lower: f64, upper: f64) -> Result<Interval, String> {
        if !lower.is_finite() || !upper.is_finite() {
            return Err(format!(
                "{name}_lower = {lower}, {name}_upper = {upper}: both ends must be finite numbers"
            ));
        }
        if !(lower <= upper) {
            let with_unit = |x: f64| {
                if unit.is_empty() {
                    format!("{x}")
                } else {
                    format!("{x} {unit}")
                }
            };
            return Err(format!(
                "{name}_lower = {} must not exceed {name}_upper = {}",
                with_unit(lower),
                with_unit(upper)
            ));
        }
        Ok(Interval { lower, upper })
    }

    /// Midpoint.
    pub fn mid(&self) -> f64 {
        0.5 * (self.lower + self.upper)
    }

    /// The two ends.
    pub fn ends(&self) -> [f64; 2] {
        [self.lower, self.upper]
    }
}

/// The box of uncertain concrete parameters (SI units: kg/m³, Pa, m³/s, Pa/m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ParameterBox {
    /// Density.
    pub density: Interval,
    /// Outlet pressure during delivery.
    pub outlet_pressure: Interval,
    /// Mean flow rate.
    pub flow: Interval,
    /// Friction gradient at the mean flow.
    pub friction: Interval,
}

impl ParameterBox {
    /// The concrete state at one vertex (or any point) of the box at pulsation `s`.
    pub fn concrete(
        &self,
        s: Pulsation,
        density: f64,
        pressure: f64,
        flow: f64,
        friction: f64,
    ) -> Concrete {
        Concrete {
            density,
            outlet_pressure: s.pressure * pressure,
            flow: s.flow * flow,
            friction: s.flow * friction,
        }
    }

    /// The midpoint state at pulsation `s`.
    pub fn midpoint(&self, s: Pulsation) -> Concrete {
        self.concrete(
            s,
            self.density.mid(),
            self.outlet_pressure.mid(),
            self.flow.mid(),
            self.friction.mid(),
        )
    }

    /// Exact (min, max) over the box of the plug-inertia load (N) on a section of length
    /// `length` (m) when the flow factor's rate ranges over `rate` = [r_lo, r_hi] (1/s, the
    /// changeover's exact range): the eight (ρ, q̄, s_q') vertices.
    pub fn section_range(&self, length: f64, rate: [f64; 2]) -> (f64, f64) {
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for rho in self.density.ends() {
            for q in self.flow.ends() {
                for r in rate {
                    let x = crate::section::plug_force(rho, q, length, r);
                    lo = lo.min(x);
                    hi = hi.max(x);
                }
            }
        }
        (lo, hi)
    }

    /// Exact (min, max) of the force magnitude over the box for one bend.
    pub fn force_range(
        &self,
        s: Pulsation,
        area: f64,
        angle: f64,
        length: f64,
        height: f64,
    ) -> (f64, f64) {
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for rho in self.density.ends() {
            for p in self.outlet_pressure.ends() {
                for q in self.flow.ends() {
                    for f in self.friction.ends() {
                        let x = force(&self.concrete(s, rho, p, q, f), area, angle, length, height);
                        lo = lo.min(x);
                        hi = hi.max(x);
                    }
                }
            }
        }
        (lo, hi)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn boxed() -> ParameterBox {
        ParameterBox {
            density: Interval::new("density", "kg/m3", 2350.0, 2450.0).unwrap(),
            outlet_pressure: Interval::new("p_outlet", "Pa", 5.5e6, 6.5e6).unwrap(),
            flow: Interval::new("flow", "m3/s", 55.0 / 3600.0, 65.0 / 3600.0).unwrap(),
            friction: Interval::new("friction", "Pa/m", 1e4, 2e4).unwrap(),
        }
    }

    fn lin(i: Interval, k: usize, n: usize) -> f64 {
        i.lower + (i.upper - i.lower) * k as f64 / (n - 1) as f64
    }

    /// A dense grid of the box never leaves the vertex range; cases where ρ's direction flips
    /// inside the box (v² ≈ g z) included.
    #[test]
    fn dense_grid_stays_inside_and_range_is_attained() {
        let area = std::f64::consts::PI * 0.125f64.powi(2) / 4.0;
        let mut cases = vec![(boxed(), 40f64.to_radians(), 30.0, 12.0)];
        // a fast flow in a tiny pipe at low height: v² − g z changes sign across the box
        let mut fast = boxed();
        fast.flow = Interval::new("flow", "m3/s", 0.001, 0.05).unwrap();
        fast.outlet_pressure = Interval::new("p_outlet", "Pa", 0.0, 1e3).unwrap();
        cases.push((fast, 1.2, 0.0, 1.0));
        let s = Pulsation {
            pressure: 0.7,
            flow: 0.8,
        };
        for (bx, angle, length, height) in cases {
            let area = if height == 1.0 { 0.0005 } else { area };
            let (lo, hi) = bx.force_range(s, area, angle, length, height);
            let n = 11;
            let (mut seen_lo, mut seen_hi) = (f64::INFINITY, f64::NEG_INFINITY);
            for a in 0..n {
                for b in 0..n {
                    for c in 0..n {
                        for d in 0..n {
                            let st = bx.concrete(
                                s,
                                lin(bx.density, a, n),
                                lin(bx.outlet_pressure, b, n),
                                lin(bx.flow, c, n),
                                lin(bx.friction, d, n),
                            );
                            let f = force(&st, area, angle, length, height);
                            let tol = 1e-9 * hi.abs().max(lo.abs()).max(1.0);
                            assert!(f >= lo - tol && f <= hi + tol, "{f} outside [{lo}, {hi}]");
                            seen_lo = seen_lo.min(f);
                            seen_hi = seen_hi.max(f);
                        }
                    }
                }
            }
            // the grid includes the vertices, so the range is attained (to rounding)
            let tol = 1e-12 * hi.abs().max(lo.abs());
            assert!((seen_lo - lo).abs() <= tol && (seen_hi - hi).abs() <= tol);
        }
    }

    /// The section load over a dense grid of (ρ, q̄, and the other two, which must not
    /// matter) never leaves the vertex range, for both signs of the flow-rate change.
    #[test]
    fn section_range_is_exact_on_a_dense_grid() {
        let bx = boxed();
        for rate in [-11.3, 0.0, 4.2] {
            let (lo, hi) = bx.section_range(9.25, [rate, rate]);
            let n = 21;
            let (mut seen_lo, mut seen_hi) = (f64::INFINITY, f64::NEG_INFINITY);
            for a in 0..n {
                for c in 0..n {
                    let f = crate::section::plug_force(
                        lin(bx.density, a, n),
                        lin(bx.flow, c, n),
                        9.25,
                        rate,
                    );
                    let tol = 1e-12 * hi.abs().max(lo.abs()).max(1.0);
                    assert!(f >= lo - tol && f <= hi + tol, "{f} outside [{lo}, {hi}]");
                    seen_lo = seen_lo.min(f);
                    seen_hi = seen_hi.max(f);
                }
            }
            assert_eq!(
                (seen_lo, seen_hi),
                (lo, hi),
                "attained at the grid's vertices"
            );
            if rate != 0.0 {
                // the spread is the density × flow spread of the box
                let want = 9.25 * rate.abs() * (2450.0 * 65.0 - 2350.0 * 55.0) / 3600.0;
                assert!(
                    ((hi - lo) - want).abs() < 1e-9 * want,
                    "{} vs {want}",
                    hi - lo
                );
            }
        }
    }

    #[test]
    fn reversed_interval_is_refused_by_name() {
        let e = Interval::new("density", "kg/m3", 2500.0, 2400.0).unwrap_err();
        assert!(
            e.contains("density_lower = 2500 kg/m3 must not exceed density_upper = 2400 kg/m3"),
            "{e}"
        );
    }
}
