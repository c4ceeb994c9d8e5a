//! Pipe geometry along the boom and the force where the pipe bends.
//!
//! The pipe rises through the turret (section 1, vertical), enters section 2 at the bend of
//! joint 2 and runs along sections 2..7. The bend of joint j (j = 2..7) joins sections j−1
//! and j; its angle φ_j is the change of pipe direction between them, with the flow
//! direction t_i = (cos ψ_i, sin ψ_i) of section i at absolute elevation ψ_i (x horizontal
//! away from the truck, z up; the turret's flow is straight up, ψ_1 = 90°).
//!
//! Force of the concrete on the bend (steady momentum balance of the plug through the bend,
//! pressure p and velocity v equal on both sides): F = (p A + ρ A v²)(t_in − t_out), so
//! |F| = 2 sin(φ/2) (p A + ρ A v²) along the bisector, pointing out of the bend. A straight
//! joint (φ = 0) carries no force; its direction is then reported as the pipe's normal.
//!
//! Pressure at the bend of joint j: p_j = p_out − G_f L_j − ρ g z_j, with the friction
//! gradient G_f, the friction length L_j = inlet_length + Σ_{i=2..j−1} l_i + (j−2)·L_eq (the
//! straight pipe up to the bend plus an equivalent length for each bend passed) and the
//! height z_j = inlet_rise + Σ_{i=2..j−1} l_i sin ψ_i above the pump outlet.

/// Standard gravity (m/s²).
pub const GRAVITY: f64 = 9.80665;

/// Number of bends of the shipped boom (joints 2..7); a boom of N sections has N.
pub const BENDS: usize = 6;

/// Where each bend is along the pipe, for one pose (`N` bends: joints 2..N+1).
#[derive(Debug, Clone, PartialEq)]
pub struct BendGeometry<const N: usize = BENDS> {
    /// Bend angle φ_j (rad), index b = joint b + 2.
    pub angle: [f64; N],
    /// Unit direction (x, z) of the force: the bisector, out of the bend.
    pub direction: [[f64; 2]; N],
    /// Friction length L_j from the pump outlet (m).
    pub friction_length: [f64; N],
    /// Height z_j above the pump outlet (m).
    pub height: [f64; N],
}

/// The fixed pipe layout.
#[derive(Debug, Clone, PartialEq)]
pub struct Pipe {
    /// Section lengths l_2..l_{N+1} (m): one per bend.
    pub length: Vec<f64>,
    /// Inner diameter (m).
    pub diameter: f64,
    /// Pipe length from the pump outlet to the bend of joint 2 (m).
    pub inlet_length: f64,
    /// Height of the bend of joint 2 above the pump outlet (m).
    pub inlet_rise: f64,
    /// Friction-equivalent length of one bend (m).
    pub bend_equivalent_length: f64,
}

impl Pipe {
    /// Cross-section area A = π d²/4 (m²).
    pub fn area(&self) -> f64 {
        std::f64::consts::PI * self.diameter * self.diameter / 4.0
    }

    /// Bend angles, force directions, friction lengths and heights of the `N` bends (the
    /// pipe's sections) for section elevations ψ_1..ψ_{N+1} (rad).
    pub fn geometry<const N: usize>(&self, elevation: &[f64]) -> BendGeometry<N> {
        assert!(
            self.length.len() == N && elevation.len() == N + 1,
            "{N} bends take {N} section lengths and {} elevations, not {} and {}",
            N + 1,
            self.length.len(),
            elevation.len()
        );
        let flow_dir = |psi: f64| [psi.cos(), psi.sin()];
        let mut g = BendGeometry {
            angle: [0.0; N],
            direction: [[0.0; 2]; N],
            friction_length: [0.0; N],
            height: [0.0; N],
        };
        let (mut length, mut height) = (self.inlet_length, self.inlet_rise);
        for b in 0..N {
            let (t_in, t_out) = (flow_dir(elevation[b]), flow_dir(elevation[b + 1]));
            let d = [t_in[0] - t_out[0], t_in[1] - t_out[1]];
            let norm = d[0].hypot(d[1]);
            // |t_in − t_out| = 2 sin(φ/2)
            g.angle[b] = 2.0 * (norm / 2.0).min(1.0).asin();
            g.direction[b] = if norm > 1e-12 {
                [d[0] / norm, d[1] / norm]
            } else {
                [-t_in[1], t_in[0]]
            };
            g.friction_length[b] = length;
            g.height[b] = height;
            length += self.length[b] + self.bend_equivalent_length;
            height += self.length[b] * elevation[b + 1].sin();
        }
        g
    }
}

/// The state of the concrete that the bend force depends on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Concrete {
    /// Density ρ (kg/m³).
    pub density: f64,
    /// Outlet pressure at this instant (Pa).
    pub outlet_pressure: f64,
    /// Flow rate at this instant (m³/s).
    pub flow: f64,
    /// Friction gradient at this instant (Pa/m).
    pub friction: f64,
}

/// Pressure (Pa) at a bend at friction length `length` and height `height`.
pub fn pressure(c: &Concrete, length: f64, height: f64) -> f64 {
    c.outlet_pressure - c.friction * length - c.density * GRAVITY * height
}

/// Force magnitude (N) on a bend of angle `angle` (rad): 2 sin(φ/2) (p A + ρ A v²).
pub fn force(c: &Concrete, area: f64, angle: f64, length: f64, height: f64) -> f64 {
    let v = c.flow / area;
    2.0 * (angle / 2.0).sin() * (pressure(c, length, height) * area + c.density * area * v * v)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pipe() -> Pipe {
        Pipe {
            length: vec![11.85, 9.25, 9.0, 11.635, 7.31, 4.25],
            diameter: 0.125,
            inlet_length: 8.0,
            inlet_rise: 4.0,
            bend_equivalent_length: 1.0,
        }
    }

    fn concrete() -> Concrete {
        Concrete {
            density: 2400.0,
            outlet_pressure: 6e6,
            flow: 60.0 / 3600.0,
            friction: 0.015e6,
        }
    }

    #[test]
    fn straight_pipe_carries_no_force() {
        let g = pipe().geometry::<BENDS>(&[90f64.to_radians(); 7]);
        for b in 0..BENDS {
            assert!(g.angle[b].abs() < 1e-12);
            assert!(
                force(
                    &concrete(),
                    pipe().area(),
                    g.angle[b],
                    g.friction_length[b],
                    g.height[b]
                )
                .abs()
                    < 1e-6
            );
        }
    }

    #[test]
    fn right_angle_gives_sqrt2_and_the_bisector() {
        // turret up, section 2 horizontal: a 90° bend at joint 2
        let mut e = [0.0f64; 7];
        e[0] = 90f64.to_radians();
        let p = pipe();
        let g = p.geometry::<BENDS>(&e);
        assert!((g.angle[0] - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        let c = concrete();
        let a = p.area();
        let v = c.flow / a;
        let want = 2f64.sqrt()
            * (pressure(&c, g.friction_length[0], g.height[0]) * a + c.density * a * v * v);
        let got = force(&c, a, g.angle[0], g.friction_length[0], g.height[0]);
        assert!((got - want).abs() < 1e-9 * want);
        // t_in = (0, 1), t_out = (1, 0): out of the bend is (−1, 1)/√2
        let s = 0.5f64.sqrt();
        assert!((g.direction[0][0] + s).abs() < 1e-12 && (g.direction[0][1] - s).abs() < 1e-12);
        // the remaining joints are straight
        assert!(g.angle[1..].iter().all(|x| x.abs() < 1e-12));
    }

    #[test]
    fn pressure_falls_with_height_by_rho_g_dz() {
        let p = Pipe {
            bend_equivalent_length: 0.0,
            ..pipe()
        };
        let c = Concrete {
            friction: 0.0,
            ..concrete()
        };
        let e = [90f64, 50.0, 20.0, -10.0, -20.0, -45.0, -80.0].map(f64::to_radians);
        let g = p.geometry::<BENDS>(&e);
        for b in 1..BENDS {
            let dz = g.height[b] - g.height[b - 1];
            assert!((dz - p.length[b - 1] * e[b].sin()).abs() < 1e-12);
            let dp = pressure(&c, g.friction_length[b], g.height[b])
                - pressure(&c, g.friction_length[b - 1], g.height[b - 1]);
            assert!((dp + c.density * GRAVITY * dz).abs() < 1e-6, "{dp}");
        }
    }

    #[test]
    fn friction_length_counts_pipe_and_bends_passed() {
        let p = pipe();
        let g = p.geometry::<BENDS>(&[1.0; 7]);
        assert_eq!(g.friction_length[0], 8.0);
        assert!((g.friction_length[2] - (8.0 + 11.85 + 9.25 + 2.0)).abs() < 1e-12);
    }
}
