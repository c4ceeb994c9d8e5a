//! The force interval at one time: the bend geometry of the pose, the pump pulsation and
//! the exact range over the parameter box (or a force table's envelope).

use crate::bends::{pressure, BendGeometry, BENDS};
use crate::params::PipelineParams;
use crate::table::ForceTable;

/// The force interval and its parts at one time.
#[derive(Debug, Clone)]
pub struct BendForces {
    /// Bend geometry for the pose.
    pub geometry: BendGeometry,
    /// Midpoints (N).
    pub mid: [f64; BENDS],
    /// Radii (N).
    pub radius: [f64; BENDS],
    /// Midpoint pressure at each bend (Pa).
    pub pressure: [f64; BENDS],
}

/// The force interval at time t for section elevations (rad) from the physics model or the
/// table.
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
    let (mid, radius) = match table {
        Some(tab) => tab.interval(t),
        None => {
            let mut mid = [0.0; BENDS];
            let mut radius = [0.0; BENDS];
            for b in 0..BENDS {
                let (lo, hi) = params.uncertain.force_range(
                    s,
                    area,
                    geometry.angle[b],
                    geometry.friction_length[b],
                    geometry.height[b],
                );
                mid[b] = 0.5 * (lo + hi);
                radius[b] = 0.5 * (hi - lo);
            }
            (mid, radius)
        }
    };
    BendForces {
        geometry,
        mid,
        radius,
        pressure,
    }
}
