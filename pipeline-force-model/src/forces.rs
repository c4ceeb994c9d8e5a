//! The force interval at one time: the geometry of the pose, the pump pulsation and the
//! exact range over the parameter box (or a force table's envelope), for the chosen load
//! model ([`ForceModel`]).
//!
//! - Section model (default): force j is the plug-inertia load on section j along its axis
//!   t_j = (cos ψ_j, sin ψ_j), applied at the pin of joint j ([`crate::section`]); its
//!   midpoint has zero mean over a stroke.
//! - Elbow model: force j is the thrust on the elbow at joint j along its bisector
//!   ([`crate::bends`]).
//!
//! The radius is max(exact radius, `radius_floor`): the floor is the allowance for what
//! the model leaves out (partly empty end sections, slug impacts), stated as a parameter.
//! A force table replaces midpoint and radius (its own envelope, no floor); the directions
//! still come from the model and the pose.

use crate::bends::{pressure, BendGeometry, BENDS};
use crate::params::{ForceModel, PipelineParams};
use crate::table::ForceTable;

/// The force interval and its parts at one time.
#[derive(Debug, Clone)]
pub struct BendForces {
    /// Bend geometry for the pose.
    pub geometry: BendGeometry,
    /// Unit direction (x, z) of each force as applied: the section axis (section model) or
    /// the elbow's bisector (elbow model).
    pub direction: [[f64; 2]; BENDS],
    /// Midpoints (N).
    pub mid: [f64; BENDS],
    /// Radii (N).
    pub radius: [f64; BENDS],
    /// Midpoint pressure at each bend (Pa).
    pub pressure: [f64; BENDS],
    /// Midpoint acceleration of the concrete along the pipe (m/s²).
    pub acceleration: f64,
}

/// The force interval at time t for section elevations ψ_1..ψ_7 (rad).
pub fn bend_forces(
    params: &PipelineParams,
    table: Option<&ForceTable>,
    elevation: &[f64; 7],
    t: f64,
) -> BendForces {
    let geometry = params.pipe.geometry(elevation);
    let s = params.pump.at(t);
    let area = params.pipe.area();
    let mid_state = params.uncertain.midpoint(s);
    let pressure = std::array::from_fn(|b| {
        pressure(&mid_state, geometry.friction_length[b], geometry.height[b])
    });
    let rate = params.pump.flow_rate_derivative(t);
    let direction = match params.force_model {
        ForceModel::Section => std::array::from_fn(|b| {
            let psi = elevation[b + 1];
            [psi.cos(), psi.sin()]
        }),
        ForceModel::Elbow => geometry.direction,
    };
    // a table carries its own envelope; the model's radius has the floor
    let (mid, radius) = match table {
        Some(tab) => tab.interval(t),
        None => {
            let mut mid = [0.0; BENDS];
            let mut radius = [0.0; BENDS];
            for b in 0..BENDS {
                let (lo, hi) = match params.force_model {
                    ForceModel::Section => {
                        params.uncertain.section_range(params.pipe.length[b], rate)
                    }
                    ForceModel::Elbow => params.uncertain.force_range(
                        s,
                        area,
                        geometry.angle[b],
                        geometry.friction_length[b],
                        geometry.height[b],
                    ),
                };
                mid[b] = 0.5 * (lo + hi);
                radius[b] = (0.5 * (hi - lo)).max(params.radius_floor);
            }
            (mid, radius)
        }
    };
    BendForces {
        geometry,
        direction,
        mid,
        radius,
        pressure,
        acceleration: params.uncertain.flow.mid() * rate / area,
    }
}
