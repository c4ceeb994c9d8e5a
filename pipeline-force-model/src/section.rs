//! The net load that the concrete in one boom section's pipe puts on that section: a
//! momentum balance from swivel to swivel (`../shared/design/physics.md` §3).
//!
//! The delivery line is clamped along the section with couplings that carry axial tension,
//! and it crosses every articulation through a rotary joint on the hinge axis. Cut the line
//! at the two swivels of section i (a straight pipe of length l_i, area A, axis t along the
//! flow) and take two free bodies:
//!
//! - the concrete plug: ρ A l a t = (p_in − p_out) A t − F_f t, so the wall friction on the
//!   concrete is F_f = (p_in − p_out) A − ρ A l a (backwards);
//! - the pipe wall (its weight aside): the friction of the concrete +F_f t, the axial wall
//!   tension at the cuts N_out t − N_in t, and the clamps' force from the boom F_c. In a
//!   continuous line the wall carries the line pressure's end thrust, N = p A at each cut, so
//!   F_c = −F_f t − (N_out − N_in) t = ρ A l a t.
//!
//! The load on the boom section is −F_c = −ρ A l a t: the plug inertia. Pressure and steady
//! flow give no in-plane resultant (the elbow thrusts at the two ends cancel through the
//! pipe wall; the pressure drop is balanced by the wall friction). What remains besides
//! the plug inertia is the concrete's weight, a static load held by the cylinders at the
//! loaded pose, and so not an excitation.
//!
//! A force along section i's axis has the same moment about every proximal joint wherever
//! it acts on that axis, so it is applied at the pin of joint i (the base of section i): the
//! Boom FMU's force "at the bend of joint i" with the section's direction.
//!
//! (The tests write the two free bodies out and check [`plug_force`] against them.)
//!
//! With the pump's flow q(t) = q̄ s_q(t) ([`crate::pump`]) the concrete accelerates at
//! a(t) = q̄ s_q'(t) / A, so the load along t is F_i(t) = −ρ l_i q̄ s_q'(t) (N).

/// The plug-inertia load along the section's flow direction (N): −ρ l q̄ s_q'(t), for
/// density ρ (kg/m³), mean flow q̄ (m³/s), section length l (m) and the flow factor's rate
/// s_q'(t) (1/s, [`crate::pump::Pump::flow_rate_derivative`]).
pub fn plug_force(density: f64, mean_flow: f64, length: f64, flow_rate_derivative: f64) -> f64 {
    -density * length * mean_flow * flow_rate_derivative
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pump::Pump;

    // The two free bodies of the module documentation, written out as a direct form: the
    // reference that `plug_force` is checked against.
    /// One section's pipe at one instant (SI units).
    #[derive(Debug, Clone, Copy, PartialEq)]
    struct SectionFlow {
        /// Concrete density ρ (kg/m³).
        density: f64,
        /// Pipe cross-section A (m²).
        area: f64,
        /// Pipe length between the swivels l (m).
        length: f64,
        /// Unit flow direction t along the section (x horizontal, z up).
        direction: [f64; 2],
        /// Pressure at the inlet swivel (Pa).
        inlet_pressure: f64,
        /// Pressure at the outlet swivel (Pa).
        outlet_pressure: f64,
        /// Acceleration of the concrete along t (m/s²).
        acceleration: f64,
    }

    /// The in-plane load (x, z) of the concrete in the section's pipe on the boom section (N),
    /// weight aside, from the two free bodies of the module documentation.
    fn section_load(s: &SectionFlow) -> [f64; 2] {
        let a = s.area;
        let plug_mass = s.density * a * s.length;
        // friction of the wall on the concrete (backwards), from the plug's momentum balance
        let friction = (s.inlet_pressure - s.outlet_pressure) * a - plug_mass * s.acceleration;
        // the wall: the concrete's friction forwards, the wall tension p A at each cut
        let (n_in, n_out) = (s.inlet_pressure * a, s.outlet_pressure * a);
        let on_wall = friction + n_out - n_in;
        // the clamps hold the wall: F_c = −on_wall t; the boom feels −F_c
        [on_wall * s.direction[0], on_wall * s.direction[1]]
    }

    fn section(acceleration: f64) -> SectionFlow {
        let s = 30f64.to_radians();
        SectionFlow {
            density: 2400.0,
            area: std::f64::consts::PI * 0.125f64.powi(2) / 4.0,
            length: 9.25,
            direction: [s.cos(), s.sin()],
            inlet_pressure: 5.2e6,
            outlet_pressure: 4.9e6,
            acceleration,
        }
    }

    #[test]
    fn steady_flow_through_a_straight_section_gives_no_load() {
        // 0.3 MPa of friction drop and 5 MPa of line pressure: nothing reaches the boom
        let f = section_load(&section(0.0));
        assert!(f[0].abs() < 1e-7 && f[1].abs() < 1e-7, "{f:?}");
    }

    #[test]
    fn a_prescribed_pulse_gives_the_plug_inertia() {
        let s = section(-16.0);
        let f = section_load(&s);
        let m = s.density * s.area * s.length;
        // −ρ A l a along t: decelerating concrete pushes the section forwards
        for k in 0..2 {
            assert!((f[k] - (-m * -16.0 * s.direction[k])).abs() < 1e-6, "{f:?}");
        }
        assert!((m * 16.0 - 4359.0).abs() < 1.0, "{}", m * 16.0);
    }

    #[test]
    fn plug_force_is_the_section_load_of_the_pump_acceleration() {
        let pump = Pump {
            stroke_period: 2.2,
            changeover: 0.25,
            pressure_drop: 0.5,
            flow_stall: 0.9,
        };
        let q = 60.0 / 3600.0;
        for k in 0..50 {
            let t = 1.95 + 0.005 * k as f64;
            let rate = pump.flow_rate_derivative(t);
            let mut s = section(q * rate / section(0.0).area);
            s.inlet_pressure = 6e6 * pump.at(t).pressure;
            let along = section_load(&s)[0] / s.direction[0];
            let plug = plug_force(s.density, q, s.length, rate);
            assert!((along - plug).abs() < 1e-6 * plug.abs().max(1.0), "t = {t}");
        }
        // physics.md §3: about 16 m/s² at the deepest changeover, 4.4 kN on section 3
        let deepest = pump.flow_rate_derivative(2.2 - 0.25 + 0.0625);
        let a = q * deepest / section(0.0).area;
        assert!((a + 16.2).abs() < 0.2, "{a}");
        assert!((plug_force(2400.0, q, 9.25, deepest) - 4.4e3).abs() < 0.1e3);
    }
}
