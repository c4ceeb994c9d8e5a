//! One point of an envelope, computed with the two models' libraries directly (no FFI, no
//! archive per point): the Boom and PipelineForce parameters the system gives the FMUs,
//! the point's pose and settings on top; the PipelineForce load over one pump stroke at the
//! pose (directions fixed: the linear model about the pose); the Boom's periodic steady
//! state ([`boom_model::steady`]), with the PipelineForce's allowance `radius_floor` and
//! without it (the physical sources alone); the first mode; the validity; and, when asked,
//! the start-up from rest by time-marching the same Boom run the FMU does.

use super::poses::points;
use crate::at_pose::no_such_boom;
use crate::error::{Error, Result};
use crate::naming::{BOOM, PF};
use boom_model::params::BoomParams;
use boom_model::simulation::{BoomOutputs, BoomSimulation};
use boom_model::steady::{steady_midpoint_of, steady_states_of, PeriodicInputs, SteadyState};
use cosim::settings::Setting;
use model_params::{for_sections, Named};
use pipeline_force_model::forces::{bend_forces_of, pose_independent, section_directions_of};
use pipeline_force_model::params::PipelineParams;

/// What every point of a run shares.
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    /// The Boom's parameter settings (start values, system bindings, overrides), in order.
    pub boom: Vec<(String, String)>,
    /// The PipelineForce's parameter settings, in order.
    pub pf: Vec<(String, String)>,
    /// Largest communication step (s): a stroke is split into ⌈T/step⌉ equal steps.
    pub step: f64,
    /// Height of joint 2 above the ground plane of the turret base (m).
    pub base_height: f64,
    /// Skip a pose with a pin or the tip below the ground plane ([`Status::BelowGround`]:
    /// the envelope's reachable poses); false: compute it all the same (the study's own
    /// points, at its pose: [`super::STUDY_SYSTEM`]; its report says where it is:
    /// [`PointResult::lowest`]).
    pub skip_below_ground: bool,
    /// Start-up horizon (s) of [`startup`].
    pub startup: f64,
    /// What varies per stroke for the tip's per-stroke bound at every point (None: not
    /// computed).
    pub per_stroke: Option<crate::per_stroke::Varying>,
    /// The Boom's structure box to bound the tip's steady bound and the largest rotation
    /// over at every point (`--structure`; None: not computed).
    pub structure: Option<boom_model::uncertain::StructureBox>,
}

impl Case {
    /// The settings of `component`: the Boom's for BOOM, else the PipelineForce's.
    pub fn settings_of(&self, component: &str) -> &[(String, String)] {
        if component == BOOM {
            &self.boom
        } else {
            &self.pf
        }
    }
}

/// One point: a pose (deg, joints 2..N+1) and extra `component.variable = value` settings.
#[derive(Debug, Clone, PartialEq)]
pub struct Point {
    /// D-H joint angles q2..q(N+1) (deg), one per section.
    pub pose: Vec<f64>,
    /// Settings for `boom` or `pf`: (component, variable, value).
    pub settings: Vec<Setting>,
}

/// Why a point has no bounds.
#[derive(Debug, Clone, PartialEq)]
pub enum Status {
    /// Computed.
    Ok,
    /// A pin or the tip is below the ground plane of the turret base.
    BelowGround,
    /// The boom cannot hold the pose (K + K_g not positive definite) or the case is refused.
    Refused(String),
}

/// The steady pumping at one point.
#[derive(Debug, Clone, PartialEq)]
pub struct PointResult {
    /// Computed or why not.
    pub status: Status,
    /// Tip reach from the slewing axis and height above the ground plane (m).
    pub tip: [f64; 2],
    /// Height above the ground plane of the lowest pin or the tip (m; below it: negative).
    pub lowest: f64,
    /// First mode: frequency (Hz) and damping ratio.
    pub first_mode: (f64, f64),
    /// Largest half-width of rods 2..N+1 over a stroke of the steady state (deg), one per
    /// section (empty where not computed).
    pub rod_half_width: Vec<f64>,
    /// The tip's largest half-width (m).
    pub tip_half_width: f64,
    /// The tip midpoint's largest |excursion| (m).
    pub tip_mid_amplitude: f64,
    /// The tip's largest |bound| (m).
    pub tip_bound: f64,
    /// The tip's largest half-width from the physical sources alone: the same load
    /// without the allowance `radius_floor` (m).
    pub physical_tip_half_width: f64,
    /// The tip's largest |bound| from the physical sources alone (m).
    pub physical_tip_bound: f64,
    /// The largest |rotation bound| of rods 2..N+1 (deg).
    pub max_rotation: f64,
    /// True if every rotation bound is within the Boom's validity_limit.
    pub valid: bool,
    /// The tip's largest |bound| over the start-up from rest, if computed (m).
    pub startup_tip_bound: Option<f64>,
    /// The tip's per-stroke bound in steady pumping (lower, upper; m), if computed.
    pub per_stroke_tip: Option<[f64; 2]>,
    /// The steady pumping over the structure box, if computed
    /// ([`super::over_box::evaluate`]).
    pub over_box: Option<OverBox>,
}

/// A point's steady pumping over the structure box.
#[derive(Debug, Clone, PartialEq)]
pub struct OverBox {
    /// The tip's largest |bound| over the box (m).
    pub tip_bound: f64,
    /// The largest |rotation bound| of rods 2..N+1 over the box (deg).
    pub max_rotation: f64,
    /// Structures computed (each a steady state).
    pub evaluations: usize,
}

impl PointResult {
    /// A point without bounds: why, and where its tip is.
    pub fn empty(status: Status, tip: [f64; 2], lowest: f64) -> PointResult {
        PointResult {
            status,
            tip,
            lowest,
            first_mode: (f64::NAN, f64::NAN),
            rod_half_width: Vec::new(),
            tip_half_width: f64::NAN,
            tip_mid_amplitude: f64::NAN,
            tip_bound: f64::NAN,
            physical_tip_half_width: f64::NAN,
            physical_tip_bound: f64::NAN,
            max_rotation: f64::NAN,
            valid: false,
            startup_tip_bound: None,
            per_stroke_tip: None,
            over_box: None,
        }
    }
}

/// One stroke of the inputs the Boom holds at a pose, for a boom of any number N of
/// sections: at every step of the stroke the N bends' force midpoints and radii (N), and
/// the forces' fixed unit directions (x, z).
#[derive(Debug, Clone, PartialEq)]
pub struct Stroke {
    /// The communication step (s): the stroke split into equal steps.
    pub step: f64,
    /// Per step, the midpoint of the force at each bend 2..N+1 (N).
    pub mid: Vec<Vec<f64>>,
    /// Per step, the radius of the force at each bend (N).
    pub radius: Vec<Vec<f64>>,
    /// The unit direction (x, z) of each bend's force.
    pub directions: Vec<[f64; 2]>,
}

impl Stroke {
    /// The stroke as the Boom model's periodic inputs of `N` sections (the same numbers).
    pub fn inputs<const N: usize>(&self) -> PeriodicInputs<N> {
        let fixed = |v: &Vec<f64>| -> [f64; N] { std::array::from_fn(|b| v[b]) };
        PeriodicInputs {
            step: self.step,
            mid: self.mid.iter().map(fixed).collect(),
            radius: self.radius.iter().map(fixed).collect(),
            directions: std::array::from_fn(|b| self.directions[b]),
        }
    }
}

/// The parameters of one point and one stroke of its load.
pub struct Prepared {
    /// The Boom's parameters at the point.
    pub boom: BoomParams,
    /// One stroke of held inputs at the pose.
    pub stroke: Stroke,
    /// The same stroke without the allowance `radius_floor` (the physical sources alone);
    /// None when the allowance is 0 (then it is `stroke`).
    pub physical: Option<Stroke>,
    /// The PipelineForce's parameters at the point.
    pub pf: PipelineParams,
}

impl Prepared {
    /// The boom's number of sections N.
    pub fn sections(&self) -> usize {
        self.boom.sections()
    }

    /// Section lengths l_2..l_{N+1} (m) and their elevations φ_2..φ_{N+1} at the pose
    /// (rad, positive above the horizontal): the sums of the D-H angles q_2..q_{k}.
    pub fn geometry(&self) -> (Vec<f64>, Vec<f64>) {
        let mut phi = 0.0;
        let elevation = self.boom.pose[1..]
            .iter()
            .map(|q| {
                phi += q;
                phi
            })
            .collect();
        (self.boom.length[1..].to_vec(), elevation)
    }

    /// The periodic steady state of the Boom under the stroke and, where there is one,
    /// under the stroke without the allowance ([`boom_model::steady`]; the map built once).
    pub fn steady_states(&self) -> Result<Vec<SteadyState>> {
        let strokes: Vec<&Stroke> = std::iter::once(&self.stroke)
            .chain(&self.physical)
            .collect();
        self.steady_states_of(&strokes)
    }

    /// The periodic steady state of the Boom under the stroke (with the allowance).
    pub fn steady_state(&self) -> Result<SteadyState> {
        Ok(self.steady_states_of(&[&self.stroke])?.remove(0))
    }

    /// The periodic steady states of the Boom under each of `strokes` (they share the step
    /// and the directions: one map).
    fn steady_states_of(&self, strokes: &[&Stroke]) -> Result<Vec<SteadyState>> {
        fn of<const N: usize, const Z: usize>(
            boom: &BoomParams,
            strokes: &[&Stroke],
        ) -> Result<Vec<SteadyState>> {
            let inputs: Vec<PeriodicInputs<N>> = strokes.iter().map(|s| s.inputs()).collect();
            let periods: Vec<&PeriodicInputs<N>> = inputs.iter().collect();
            steady_states_of::<N, Z>(boom, &periods).map_err(Error::Model)
        }
        for_sections!(self.sections(), N => { const Z: usize = 3 * N; of::<N, Z>(&self.boom, strokes) },
            n => Err(no_such_boom(n)))
    }

    /// The periodic steady state of the midpoint alone: rods 2..N+1 (rad) and the tip's
    /// vertical displacement (m) at the end of every step of the stroke.
    pub fn steady_midpoint(&self) -> Result<Vec<Vec<f64>>> {
        for_sections!(self.sections(), N => {
            const Z: usize = 3 * N;
            steady_midpoint_of::<N, Z>(&self.boom, &self.stroke.inputs::<N>()).map_err(Error::Model)
        }, n => Err(no_such_boom(n)))
    }
}

/// The settings of `component` for `point`: the case's, the point's, then its pose.
fn settings(case: &Case, point: &Point, component: &str) -> Vec<(String, String)> {
    let mut s = case.settings_of(component).to_vec();
    s.extend(
        point
            .settings
            .iter()
            .filter(|s| s.component == component)
            .map(|s| (s.variable.clone(), s.value.clone())),
    );
    if component == BOOM {
        s.extend(
            (point.pose.iter().enumerate())
                .map(|(d, q)| (format!("pose[{}]", d + 2), format!("{q:?}"))),
        );
    }
    s
}

/// The Boom parameters and one stroke of the PipelineForce load at `point`.
pub fn prepare(case: &Case, point: &Point) -> Result<Prepared> {
    let boom = BoomParams::from_parameters(&Named(settings(case, point, BOOM)))
        .map_err(|e| Error::parameters(BOOM, e))?;
    let pf = PipelineParams::from_parameters(&Named(settings(case, point, PF)))
        .map_err(|e| Error::parameters(PF, e))?;
    if !pf.force_table.is_empty() {
        return Err(Error::Input(
            "pf.force_table is set: the envelope needs the PipelineForce model's periodic load (a stroke), not a table".into(),
        ));
    }
    if pf.pipe.length.len() != boom.sections() {
        return Err(Error::Input(format!(
            "the Boom has {} sections and the PipelineForce's pipe {} (its l[]): a point takes the loads of the boom's own bends",
            boom.sections(),
            pf.pipe.length.len()
        )));
    }
    let elevation = crate::at_pose::section_angles(&boom)?;
    let period = pf.pump.stroke_period;
    let n = (period / case.step - 1e-9).ceil().max(1.0) as usize;
    let step = period / n as f64;
    // one pass of the load without the allowance: the physical sources alone; the allowance
    // only raises the radius to at least radius_floor (as the PipelineForce applies it)
    let floor = pf.radius_floor;
    let exact = PipelineParams {
        radius_floor: 0.0,
        ..pf.clone()
    };
    let (load, directions) = for_sections!(boom.sections(),
        N => stroke_load::<N>(&exact, &elevation, n, step),
        n => return Err(no_such_boom(n)));
    let stroke = |radius: &dyn Fn(f64) -> f64| Stroke {
        step,
        mid: load.iter().map(|(mid, _)| mid.clone()).collect(),
        radius: load
            .iter()
            .map(|(_, r)| r.iter().map(|&r| radius(r)).collect())
            .collect(),
        directions: directions.clone(),
    };
    let physical = (floor > 0.0).then(|| stroke(&|r| r));
    Ok(Prepared {
        stroke: stroke(&|r| r.max(floor)),
        physical,
        boom,
        pf,
    })
}

/// The force midpoints and radii (N, one per bend) at one time.
type Load = (Vec<f64>, Vec<f64>);

/// One stroke's force midpoints and radii at the `n` steps of `step` (s).
type StrokeLoad = std::sync::Arc<Vec<Load>>;

thread_local! {
    /// The last pose-independent stroke load this thread computed, with its parameters,
    /// step count and step: the points of an envelope share one.
    static LAST_LOAD: std::cell::RefCell<Option<(PipelineParams, usize, u64, StrokeLoad)>> =
        const { std::cell::RefCell::new(None) };
}

/// One stroke of the PipelineForce load at the pose of `elevation` (rad), and the loads'
/// directions. Where the load's size does not depend on the pose
/// ([`pose_independent`]: the section model) it is computed once per thread for the
/// parameters and reused at every pose (the same numbers: the rate extremes of the pump's
/// box at each time are most of a point's load); otherwise per pose. `N`: the pipe's bends.
fn stroke_load<const N: usize>(
    pf: &PipelineParams,
    elevation: &[f64],
    n: usize,
    step: f64,
) -> (StrokeLoad, Vec<[f64; 2]>) {
    let compute = || -> StrokeLoad {
        std::sync::Arc::new(
            (0..n)
                .map(|k| load_at::<N>(pf, elevation, k as f64 * step).0)
                .collect(),
        )
    };
    if !pose_independent(pf) {
        return (compute(), load_at::<N>(pf, elevation, 0.0).1);
    }
    let load = LAST_LOAD.with_borrow_mut(|last| match last {
        Some((p, count, bits, load)) if p == pf && *count == n && *bits == step.to_bits() => {
            load.clone()
        }
        _ => {
            let load = compute();
            *last = Some((pf.clone(), n, step.to_bits(), load.clone()));
            load
        }
    });
    (load, section_directions_of::<N>(elevation).to_vec())
}

/// The PipelineForce's force midpoints and radii at time `t` (s) at the pose of
/// `elevation` (rad, ψ_1..ψ_{N+1}), and their directions, for its pipe's `N` bends.
fn load_at<const N: usize>(
    pf: &PipelineParams,
    elevation: &[f64],
    t: f64,
) -> (Load, Vec<[f64; 2]>) {
    let f = bend_forces_of::<N>(pf, None, elevation, t);
    ((f.mid.to_vec(), f.radius.to_vec()), f.direction.to_vec())
}

/// The steady pumping at `point` (the start-up only with `with_startup`).
pub fn evaluate(case: &Case, point: &Point, with_startup: bool) -> Result<PointResult> {
    evaluate_prepared(case, &prepare(case, point)?, with_startup)
}

/// [`evaluate`] of a point already prepared.
pub fn evaluate_prepared(
    case: &Case,
    prepared: &Prepared,
    with_startup: bool,
) -> Result<PointResult> {
    let boom = &prepared.boom;
    let (length, elevation) = prepared.geometry();
    let p = points(&length, &elevation);
    let end = p[p.len() - 1];
    let tip = [end[0], case.base_height + end[1]];
    let lowest = case.base_height + p.iter().map(|q| q[1]).fold(f64::INFINITY, f64::min);
    if case.skip_below_ground && p.iter().any(|q| q[1] < -case.base_height) {
        return Ok(PointResult::empty(Status::BelowGround, tip, lowest));
    }
    let mode = match crate::at_pose::modes(boom, false) {
        Ok(m) => m[0],
        Err(e) => return Ok(PointResult::empty(Status::Refused(e), tip, lowest)),
    };
    let mut states = prepared.steady_states()?.into_iter();
    let steady = states.next().expect("one period, one steady state");
    let physical = states.next().unwrap_or_else(|| steady.clone());
    let tip_index = prepared.sections();
    let deg = f64::to_degrees;
    let max_rotation = deg(steady.max_rotation());
    Ok(PointResult {
        status: Status::Ok,
        tip,
        lowest,
        first_mode: (mode.frequency, mode.damping),
        rod_half_width: steady.half_width[..tip_index]
            .iter()
            .map(|&h| deg(h))
            .collect(),
        tip_half_width: steady.half_width[tip_index],
        tip_mid_amplitude: steady.mid_amplitude[tip_index],
        tip_bound: steady.bound[tip_index],
        physical_tip_half_width: physical.half_width[tip_index],
        physical_tip_bound: physical.bound[tip_index],
        max_rotation,
        valid: max_rotation <= deg(boom.validity_limit),
        over_box: None,
        per_stroke_tip: match case.per_stroke {
            Some(varying) if crate::per_stroke::Setup::not_applicable(&prepared.pf).is_none() => {
                let setup =
                    crate::per_stroke::Setup::new(boom.clone(), prepared.pf.clone(), varying)?;
                Some(crate::per_stroke::steady_tip(&setup, case.step)?)
            }
            _ => None,
        },
        startup_tip_bound: if with_startup {
            Some(
                march(prepared, case.startup)?
                    .iter()
                    .map(|o| o.tip_lower.abs().max(o.tip_upper.abs()))
                    .fold(0.0, f64::max),
            )
        } else {
            None
        },
    })
}

/// The Boom run from rest over `horizon` seconds with the stroke repeated, as the FMU runs
/// it: its outputs at every communication point.
pub fn march(prepared: &Prepared, horizon: f64) -> Result<Vec<BoomOutputs>> {
    fn of<const N: usize>(prepared: &Prepared, horizon: f64) -> Result<Vec<BoomOutputs>> {
        let s = prepared.stroke.inputs::<N>();
        let mut sim =
            BoomSimulation::<N>::of_sections(prepared.boom.clone()).map_err(Error::Model)?;
        let steps = (horizon / s.step).round() as usize;
        let mut out = Vec::with_capacity(steps + 1);
        out.push(sim.outputs());
        for k in 0..steps {
            sim.step(k as f64 * s.step, s.step, &s.at_step(k))
                .map_err(Error::Model)?;
            out.push(sim.outputs());
        }
        Ok(out)
    }
    for_sections!(prepared.sections(), N => of::<N>(prepared, horizon), n => Err(no_such_boom(n)))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn elevation(pose_deg: [f64; 6]) -> [f64; 7] {
        let mut e = [0.0; 7];
        let mut sum = 0.0;
        for (j, q) in pose_deg.iter().enumerate() {
            sum += q.to_radians();
            e[j + 1] = sum;
        }
        e
    }

    /// The stroke load as computed fresh at one pose, with no cache.
    fn fresh(pf: &PipelineParams, e: &[f64; 7], n: usize, step: f64) -> Vec<(Vec<f64>, Vec<f64>)> {
        (0..n)
            .map(|k| {
                let f = pipeline_force_model::forces::bend_forces(pf, None, e, k as f64 * step);
                (f.mid.to_vec(), f.radius.to_vec())
            })
            .collect()
    }

    #[test]
    fn the_cached_stroke_load_is_the_fresh_one_at_each_pose() {
        let pf = PipelineParams::defaults();
        assert!(
            pose_independent(&pf),
            "the shipped load is the section model's"
        );
        let (a, b) = (
            elevation([50.0, -20.0, -30.0, -40.0, -50.0, -60.0]),
            elevation([70.0, 10.0, -80.0, 20.0, -10.0, 5.0]),
        );
        let (n, step) = (40, 0.2);
        let _ = stroke_load::<6>(&pf, &a, n, step);
        let (load, dirs) = stroke_load::<6>(&pf, &b, n, step);
        assert_eq!(
            *load,
            fresh(&pf, &b, n, step),
            "cached load at the second pose"
        );
        assert_eq!(
            dirs,
            pipeline_force_model::forces::bend_forces(&pf, None, &b, 0.0).direction
        );
        // a changed parameter, step count or step computes anew
        let mut floored = pf.clone();
        floored.radius_floor *= 2.0;
        let (load, _) = stroke_load::<6>(&floored, &b, n, step);
        assert_eq!(*load, fresh(&floored, &b, n, step));
        assert_ne!(
            *load,
            fresh(&pf, &b, n, step),
            "the allowance changes the load"
        );
        let (load, _) = stroke_load::<6>(&floored, &b, n + 3, step);
        assert_eq!(*load, fresh(&floored, &b, n + 3, step));
        let (load, _) = stroke_load::<6>(&floored, &b, n + 3, 0.15);
        assert_eq!(*load, fresh(&floored, &b, n + 3, 0.15));
    }
}
