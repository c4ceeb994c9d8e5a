//! The force interval at one time: the geometry of the pose, the pump pulsation and the
//! exact range over the parameter box (or a force table's envelope), for the chosen load
//! model ([`ForceModel`]).
//!
//! - Section model (default): force j is the plug-inertia load on section j along its axis
//!   t_j = (cos ψ_j, sin ψ_j), applied at the pin of joint j ([`crate::section`]); its
//!   range is exact over density, mean flow, changeover time and flow stall
//!   ([`crate::changeover`], [`crate::interval`]). Every admissible force has zero mean
//!   over a stroke; the interval's midpoint, (lower + upper)/2, need not.
//! - Elbow model: force j is the thrust on the elbow at joint j along its bisector
//!   ([`crate::bends`]); the changeover is known there (a single changeover time and flow
//!   stall, checked when the parameters are read).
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
pub struct BendForces<const N: usize = BENDS> {
    /// Bend geometry for the pose.
    pub geometry: BendGeometry<N>,
    /// Unit direction (x, z) of each force as applied: the section axis (section model) or
    /// the elbow's bisector (elbow model).
    pub direction: [[f64; 2]; N],
    /// Midpoints (N).
    pub mid: [f64; N],
    /// Radii (N).
    pub radius: [f64; N],
    /// Midpoint pressure at each bend (Pa).
    pub pressure: [f64; N],
    /// Acceleration of the concrete along the pipe at the box's midpoint (m/s²).
    pub acceleration: f64,
}

/// [`section_directions_of`] for the shipped boom's six sections.
pub fn section_directions(elevation: &[f64]) -> [[f64; 2]; BENDS] {
    section_directions_of(elevation)
}

/// The directions (x, z) of the section model's loads: along each section's axis, at
/// elevations ψ_2..ψ_{N+1} (rad, `elevation` ψ_1..ψ_{N+1}).
pub fn section_directions_of<const N: usize>(elevation: &[f64]) -> [[f64; 2]; N] {
    std::array::from_fn(|b| {
        let psi = elevation[b + 1];
        [psi.cos(), psi.sin()]
    })
}

/// True when the load's midpoints and radii do not depend on the pose: the section model
/// without a force table (its loads are the plug's inertia along each section, whose size
/// depends on the pipe's lengths and the pump, not on the sections' elevations; only their
/// directions turn with the pose: [`section_directions`]).
pub fn pose_independent(params: &PipelineParams) -> bool {
    params.force_model == ForceModel::Section && params.force_table.is_empty()
}

/// [`bend_forces_of`] for the shipped boom's six sections.
pub fn bend_forces(
    params: &PipelineParams,
    table: Option<&ForceTable>,
    elevation: &[f64],
    t: f64,
) -> BendForces {
    bend_forces_of(params, table, elevation, t)
}

/// The force interval at time t for section elevations ψ_1..ψ_{N+1} (rad) of a boom of
/// `N` sections (the pipe's bends, `params.pipe.length`).
pub fn bend_forces_of<const N: usize>(
    params: &PipelineParams,
    table: Option<&ForceTable<N>>,
    elevation: &[f64],
    t: f64,
) -> BendForces<N> {
    let geometry = params.pipe.geometry(elevation);
    let nominal = params.pump.nominal();
    let s = nominal.at(t);
    let area = params.pipe.area();
    let mid_state = params.uncertain.midpoint(s);
    let pressure = std::array::from_fn(|b| {
        pressure(&mid_state, geometry.friction_length[b], geometry.height[b])
    });
    let rate = nominal.flow_rate_derivative(t);
    let direction = match params.force_model {
        ForceModel::Section => section_directions_of(elevation),
        ForceModel::Elbow => geometry.direction,
    };
    // a table carries its own envelope; the model's radius has the floor
    let (mid, radius) = match table {
        Some(tab) => tab.interval(t),
        None => {
            let mut mid = [0.0; N];
            let mut radius = [0.0; N];
            let rates = match params.force_model {
                ForceModel::Section => params.pump.rate_range(t).map(|e| e.rate),
                ForceModel::Elbow => [rate; 2],
            };
            for b in 0..N {
                let (lo, hi) = match params.force_model {
                    ForceModel::Section => {
                        params.uncertain.section_range(params.pipe.length[b], rates)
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::interval::Interval;
    use crate::section::plug_force;

    const ELEVATION: [f64; 7] = [90.0, 50.0, 20.0, -10.0, -20.0, -45.0, -80.0];

    fn elevation() -> [f64; 7] {
        ELEVATION.map(f64::to_radians)
    }

    /// Point k of n equally spaced over the interval, its ends exactly.
    fn lin(i: Interval, k: usize, n: usize) -> f64 {
        if k + 1 == n {
            i.upper
        } else {
            i.lower + (i.upper - i.lower) * k as f64 / (n - 1).max(1) as f64
        }
    }

    /// The plug force of every point of a grid of the four-parameter box (ρ, q̄, t_c, s),
    /// computed directly (the pump at the point, its flow rate, the plug force): per bend
    /// the smallest and largest value, and the grid's resolution there (the largest change
    /// between neighbours in t_c, the steepest direction: how far the grid's extremes may
    /// lie inside the exact ones).
    fn grid_range(p: &PipelineParams, t: f64, n: [usize; 4]) -> [(f64, f64, f64); BENDS] {
        let u = &p.uncertain;
        let mut out = [(f64::INFINITY, f64::NEG_INFINITY, 0.0_f64); BENDS];
        for a in 0..n[0] {
            for b in 0..n[1] {
                for d in 0..n[3] {
                    let mut previous = [f64::NAN; BENDS];
                    for c in 0..n[2] {
                        let pump = p.pump.at(
                            lin(p.pump.changeover, c, n[2]),
                            lin(p.pump.flow_stall, d, n[3]),
                        );
                        let rate = pump.flow_rate_derivative(t);
                        for (j, o) in out.iter_mut().enumerate() {
                            let f = plug_force(
                                lin(u.density, a, n[0]),
                                lin(u.flow, b, n[1]),
                                p.pipe.length[j],
                                rate,
                            );
                            let step = if c > 0 { (f - previous[j]).abs() } else { 0.0 };
                            *o = (o.0.min(f), o.1.max(f), o.2.max(step));
                            previous[j] = f;
                        }
                    }
                }
            }
        }
        out
    }

    /// Each end of the interval is the plug force of a point of the box: one of the eight
    /// (ρ, q̄, attaining changeover) vertices, evaluated directly.
    fn attained(p: &PipelineParams, t: f64, j: usize) -> (f64, f64) {
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for e in p.pump.rate_range(t) {
            let rate = p
                .pump
                .at(e.changeover, e.flow_stall)
                .flow_rate_derivative(t);
            for rho in p.uncertain.density.ends() {
                for q in p.uncertain.flow.ends() {
                    let f = plug_force(rho, q, p.pipe.length[j], rate);
                    lo = lo.min(f);
                    hi = hi.max(f);
                }
            }
        }
        (lo, hi)
    }

    /// The default box (density, mean flow, changeover time, flow stall) without the
    /// allowance: a dense grid of the box never leaves [F_mid − F_rad, F_mid + F_rad] and
    /// comes to both ends (within the grid's O(step²) at an interior extreme in t_c), at
    /// times over a whole stroke, the changeovers of every duration included.
    #[test]
    fn a_dense_grid_of_the_box_stays_inside_the_interval_and_touches_both_ends() {
        let mut p = PipelineParams::defaults();
        p.radius_floor = 0.0;
        let period = p.pump.stroke_period;
        let mut touched = 0;
        for k in 0..=220 {
            // a finer spacing over the changeovers (the last 0.3 s of the stroke)
            let t = 3.0 * period
                + if k < 60 {
                    k as f64 * (period - 0.35) / 60.0
                } else {
                    period - 0.35 + (k - 60) as f64 * 0.35 / 160.0
                };
            let f = bend_forces(&p, None, &elevation(), t);
            let grid = grid_range(&p, t, [5, 5, 201, 9]);
            for j in 0..BENDS {
                let (lo, hi) = (f.mid[j] - f.radius[j], f.mid[j] + f.radius[j]);
                let tol = 1e-9 * hi.abs().max(lo.abs()).max(1.0);
                let (g_lo, g_hi, resolution) = grid[j];
                assert!(
                    g_lo >= lo - tol && g_hi <= hi + tol,
                    "t = {t}, bend {}: grid [{g_lo}, {g_hi}] outside [{lo}, {hi}]",
                    j + 2
                );
                // touching: the grid comes to within its own resolution of both ends
                assert!(g_lo - lo <= resolution + tol && hi - g_hi <= resolution + tol, "t = {t}, bend {}: grid [{g_lo}, {g_hi}] vs [{lo}, {hi}], resolution {resolution}", j + 2);
                // and each end is attained by a point of the box
                let (a_lo, a_hi) = attained(&p, t, j);
                assert!(
                    (a_lo - lo).abs() <= tol && (a_hi - hi).abs() <= tol,
                    "t = {t}"
                );
                if f.radius[j] > 100.0 {
                    touched += 1;
                }
            }
        }
        assert!(
            touched > 300,
            "{touched} bend-times with a radius above 100 N"
        );
    }

    #[test]
    fn collapsed_ranges_without_the_allowance_leave_the_midpoint_only() {
        let mut p = PipelineParams::defaults();
        p.radius_floor = 0.0;
        let point = |i: Interval| Interval {
            lower: i.mid(),
            upper: i.mid(),
        };
        for i in [
            &mut p.uncertain.density,
            &mut p.uncertain.flow,
            &mut p.uncertain.outlet_pressure,
            &mut p.uncertain.friction,
            &mut p.pump.changeover,
            &mut p.pump.flow_stall,
        ] {
            *i = point(*i);
        }
        let nominal = p.pump.nominal();
        for k in 0..2200 {
            let t = 0.001 * k as f64;
            let f = bend_forces(&p, None, &elevation(), t);
            for j in 0..BENDS {
                assert_eq!(f.radius[j], 0.0, "t = {t}");
                let direct = plug_force(
                    2400.0,
                    60.0 / 3600.0,
                    p.pipe.length[j],
                    nominal.flow_rate_derivative(t),
                );
                assert!(
                    (f.mid[j] - direct).abs() <= 1e-9 * direct.abs().max(1.0),
                    "t = {t}"
                );
            }
        }
    }

    /// A wider changeover-time range gives a radius at least as large at every time, and
    /// larger somewhere.
    #[test]
    fn widening_the_changeover_range_widens_the_interval() {
        let mut narrow = PipelineParams::defaults();
        narrow.radius_floor = 0.0;
        narrow.pump.changeover = Interval::new("changeover_time", "s", 0.24, 0.26).unwrap();
        let mut wide = narrow.clone();
        wide.pump.changeover = Interval::new("changeover_time", "s", 0.2, 0.3).unwrap();
        let mut larger = 0;
        for k in 0..2200 {
            let t = 0.001 * k as f64;
            let (a, b) = (
                bend_forces(&narrow, None, &elevation(), t),
                bend_forces(&wide, None, &elevation(), t),
            );
            for j in 0..BENDS {
                let (lo_a, hi_a) = (a.mid[j] - a.radius[j], a.mid[j] + a.radius[j]);
                let (lo_b, hi_b) = (b.mid[j] - b.radius[j], b.mid[j] + b.radius[j]);
                assert!(lo_b <= lo_a + 1e-9 && hi_b >= hi_a - 1e-9, "t = {t}");
                if b.radius[j] > a.radius[j] + 1.0 {
                    larger += 1;
                }
            }
        }
        assert!(larger > 100, "{larger}");
    }

    /// Where [`pose_independent`] says so, two poses give the same midpoints and radii at
    /// every time, and the directions of [`section_directions`].
    #[test]
    fn section_loads_do_not_depend_on_the_pose() {
        let p = PipelineParams::defaults();
        assert!(pose_independent(&p));
        let other = [90.0, 70.0, 5.0, -30.0, 10.0, -60.0, -85.0].map(f64::to_radians);
        for k in 0..400 {
            let t = k as f64 * 0.01;
            let (a, b) = (
                bend_forces(&p, None, &elevation(), t),
                bend_forces(&p, None, &other, t),
            );
            assert_eq!((a.mid, a.radius), (b.mid, b.radius), "t = {t}");
            assert_eq!(b.direction, section_directions(&other));
        }
        let elbow = PipelineParams {
            force_model: ForceModel::Elbow,
            ..p
        };
        assert!(!pose_independent(&elbow));
    }

    /// A pipe of `N` sections, the shipped one's cut or extended (a seventh of 3.5 m), at
    /// elevations cut or extended likewise (a seventh section 30° below the sixth).
    fn sections<const N: usize>(model: ForceModel) -> (PipelineParams, Vec<f64>) {
        let p = PipelineParams {
            force_model: model,
            ..PipelineParams::defaults()
        };
        let mut length = p.pipe.length.clone();
        length.resize(N.max(6), 3.5);
        length.truncate(N);
        let mut e = elevation().to_vec();
        e.push(e[6] - 30f64.to_radians());
        e.truncate(N + 1);
        let pipe = crate::bends::Pipe {
            length,
            ..p.pipe.clone()
        };
        (PipelineParams { pipe, ..p }, e)
    }

    /// Booms of 3 to 7 sections: a bend's load depends on the pipe up to it, not beyond, so
    /// the loads of the sections a boom shares with the shipped one are the shipped one's
    /// to the bit (the section model and the elbow model), and the added section's load
    /// is its own length's share.
    fn shared_loads<const N: usize>() {
        for model in [ForceModel::Section, ForceModel::Elbow] {
            let (p, e) = sections::<N>(model);
            let (six, six_e) = sections::<6>(model);
            for k in 0..200 {
                let t = k as f64 * 0.011;
                let (a, b) = (
                    bend_forces_of::<N>(&p, None, &e, t),
                    bend_forces(&six, None, &six_e, t),
                );
                for j in 0..N.min(6) {
                    assert_eq!(
                        (a.mid[j], a.radius[j], a.direction[j]),
                        (b.mid[j], b.radius[j], b.direction[j]),
                        "{N}: bend {}",
                        j + 2
                    );
                }
                if N == 7 && model == ForceModel::Section {
                    // the plug's inertia load scales with the section's length
                    let per_metre =
                        |f: &BendForces<N>, j: usize, l: f64| (f.mid[j] / l, f.radius[j]);
                    let (m6, _) = per_metre(&a, 5, p.pipe.length[5]);
                    let (m7, r7) = per_metre(&a, 6, p.pipe.length[6]);
                    assert!((m6 - m7).abs() <= 1e-12 * m6.abs().max(1.0), "{m6} {m7}");
                    assert!(r7 >= p.radius_floor);
                }
            }
        }
    }

    #[test]
    fn booms_of_three_to_seven_sections_share_the_loads_of_their_common_sections() {
        shared_loads::<3>();
        shared_loads::<4>();
        shared_loads::<5>();
        shared_loads::<6>();
        shared_loads::<7>();
    }
}
