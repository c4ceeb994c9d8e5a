//! The boom run itself, independent of FMI: held bend forces in, midpoint, sample and
//! bounds out. The FMU adapter ([`crate::model`]) and tests drive it the same way.
//!
//! Time stepping: a communication step Δ is split into m = ⌈Δ / h_internal⌉ equal
//! sub-steps of Δ/m (so any Δ > 0 is accepted and the internal step never exceeds
//! `h_internal`); the Newmark matrices are rebuilt only when Δ/m changes. The midpoint and
//! the sample take the m sub-steps; the bound, needed only at communication points, takes
//! them at once through the lifted map A^m, L_m ([`crate::bounds::Lift`], equal to the
//! sub-steps up to rounding, tested), for m = 1 too. Inputs are held
//! over the step (FMI 2.0 without input derivatives). The boom starts at rest, undeformed,
//! at the working pose (gravity is balanced by the hydraulics at the pose; θ are
//! deviations), with the initial acceleration M⁻¹ τ(t₀) from the inputs of the first step.
//!
//! Bounds: θ_i ± sqrt(Σ_ii) (deg); offsets l_i sin θ (monotone for |θ| ≤ 90°, so the bounds
//! of the offset are the offsets of the angle bounds); the tip's vertical displacement is
//! bounded as its own linear output gᵀ θ, not as a sum of offsets. With bounds disabled
//! the bound outputs are NaN (not a number that could be mistaken for a bound).
//!
//! Validity: the model is linear about the pose, so it is trusted only for small
//! rotations. After every step each rotation bound of rods 2..7 (with bounds disabled: the
//! midpoint and the sample) is held against ±`validity_limit`; the first time one leaves
//! it, [`BoomSimulation::take_warnings`] hands out one warning (rod, time, value) and
//! [`BoomOutputs::valid`] stays false for the rest of the run.

use crate::bounds::{uniform_correlation, Covariance, Lift};
use crate::kinematics::Chain;
use crate::newmark::{Motion, Newmark};
use crate::params::{BoomParams, Coupling};
use crate::sine;
use crate::structure::{Mode, Structure};
use crate::{Mat, Vector, DOF};

/// Tolerance on |dir| − 1 for the force direction inputs.
const DIRECTION_TOLERANCE: f64 = 1e-6;

/// The bound recursion(s) of the chosen coupling.
#[derive(Debug, Clone)]
enum Bounds<const N: usize> {
    Joint(Box<Covariance<N, N>>),
    Independent(Box<[Covariance<N, 1>; N]>),
}

/// The bend forces held over one communication step (index b = bend of joint b + 2).
#[derive(Debug, Clone, PartialEq)]
pub struct BendInputs<const N: usize = DOF> {
    /// Force magnitude midpoints Fm (N).
    pub mid: [f64; N],
    /// Force magnitude radii Fr ≥ 0 (N).
    pub radius: [f64; N],
    /// One admissible realisation of the magnitudes (N).
    pub sample: [f64; N],
    /// Unit directions (x horizontal, z up) of the forces.
    pub directions: [[f64; 2]; N],
}

impl<const N: usize> BendInputs<N> {
    /// No force; directions straight up.
    pub fn zero() -> BendInputs<N> {
        BendInputs {
            mid: [0.0; N],
            radius: [0.0; N],
            sample: [0.0; N],
            directions: [[0.0, 1.0]; N],
        }
    }

    /// Checks radii and directions (|dir| = 1 within 1e-6, then normalised exactly);
    /// the error names the FMU variable.
    pub fn checked(mut self) -> Result<BendInputs<N>, String> {
        for (b, dir) in self.directions.iter_mut().enumerate() {
            let [x, z] = *dir;
            let norm = x.hypot(z);
            if !((norm - 1.0).abs() <= DIRECTION_TOLERANCE) {
                return Err(format!(
                    "dir_x[{j}] = {x}, dir_z[{j}] = {z} is not a unit direction (norm {norm})",
                    j = b + 2
                ));
            }
            *dir = [x / norm, z / norm];
        }
        for (b, r) in self.radius.iter().enumerate() {
            if !(*r >= 0.0) {
                return Err(format!("F_rad[{}] = {r} N must not be negative", b + 2));
            }
        }
        Ok(self)
    }
}

/// Every output at one time, in the FMU's units (deg, m); index i = rod i + 1 (the rod
/// arrays have an entry per rod: the turret and the boom's sections).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct BoomOutputs {
    /// Angular offsets under the midpoint force (deg).
    pub theta_mid: Vec<f64>,
    /// Exact lower bounds of the angular offsets (deg).
    pub theta_lower: Vec<f64>,
    /// Exact upper bounds of the angular offsets (deg).
    pub theta_upper: Vec<f64>,
    /// Angular offsets under the sample force (deg).
    pub theta_sample: Vec<f64>,
    /// Boom end offsets l sin θ_mid (m).
    pub offset_mid: Vec<f64>,
    /// Lower bounds of the end offsets (m).
    pub offset_lower: Vec<f64>,
    /// Upper bounds of the end offsets (m).
    pub offset_upper: Vec<f64>,
    /// End offsets under the sample force (m).
    pub offset_sample: Vec<f64>,
    /// Vertical tip displacement under the midpoint force (m).
    pub tip_mid: f64,
    /// Exact lower bound of the vertical tip displacement (m).
    pub tip_lower: f64,
    /// Exact upper bound of the vertical tip displacement (m).
    pub tip_upper: f64,
    /// Vertical tip displacement under the sample force (m).
    pub tip_sample: f64,
    /// Absolute section elevations, pose plus θ_mid (deg); section 1 is the turret, 90°.
    pub section_angle: Vec<f64>,
    /// True while every rotation bound has stayed within ±validity_limit since the start.
    pub valid: bool,
}

/// One boom run: the structure about its pose, the midpoint and sample motions and the
/// bound recursion.
#[derive(Debug, Clone)]
pub struct BoomSimulation<const N: usize = DOF> {
    params: BoomParams,
    chain: Chain<N>,
    structure: Structure<N>,
    mass_inverse: Mat<N, N>,
    tip_gradient: Vector<N>,
    newmark: Option<Newmark<N>>,
    /// The lifted sub-step map for the bound recursion (rebuilt when h or m changes).
    lift: Option<Lift<N>>,
    mid: Motion<N>,
    sample: Motion<N>,
    /// True while every sample input so far has been the midpoint's to the bit (F_sample =
    /// F_mid: the PipelineForce with its sample off): the sample's motion is then the
    /// midpoint's to the bit, and is copied instead of stepped.
    sample_is_mid: bool,
    bounds: Option<Bounds<N>>,
    /// Time of the previous communication point (the process advances from it).
    previous_point: Option<f64>,
    /// The damped modes at the pose, computed once.
    modes: [Mode; N],
    /// Every rotation bound within ±validity_limit so far.
    valid: bool,
    /// Warnings not yet handed out.
    warnings: Vec<String>,
}

impl BoomSimulation<DOF> {
    /// The shipped boom's run (six sections) for checked parameters; fails if M, K or K̂ is
    /// not positive definite ([`BoomSimulation::of_sections`] for any number).
    pub fn new(params: BoomParams) -> Result<BoomSimulation, String> {
        BoomSimulation::of_sections(params)
    }
}

impl<const N: usize> BoomSimulation<N> {
    /// Builds the run of a boom of `N` sections for checked parameters (joint arrays of
    /// N + 1 entries); fails if M, K or K̂ is not positive definite.
    pub fn of_sections(params: BoomParams) -> Result<BoomSimulation<N>, String> {
        if params.sections() != N {
            return Err(format!(
                "a boom of {} sections in a run of {N}",
                params.sections()
            ));
        }
        let chain = Chain::<N>::of_sections(&params.length, &params.pose);
        let structure = Structure::new(&params, &chain)?;
        let mass_inverse = structure
            .mass
            .try_inverse()
            .ok_or("mass matrix is singular")?;
        let modes = structure.try_modes()?;
        let sim = BoomSimulation {
            tip_gradient: chain.tip_vertical_gradient(),
            params,
            chain,
            structure,
            mass_inverse,
            newmark: None,
            lift: None,
            mid: Motion::rest(),
            sample: Motion::rest(),
            sample_is_mid: true,
            bounds: None,
            previous_point: None,
            modes,
            valid: true,
            warnings: Vec::new(),
        };
        // build the first step's matrices now so that a bad combination fails here
        Newmark::<N>::new(
            &sim.structure.mass,
            &sim.structure.damping,
            &sim.structure.stiffness,
            sim.params.h_internal,
            sim.params.beta,
            sim.params.gamma,
        )?;
        Ok(sim)
    }

    /// The parameters of this run.
    pub fn params(&self) -> &BoomParams {
        &self.params
    }

    /// The structure (M, C, K) of this run.
    pub fn structure(&self) -> &Structure<N> {
        &self.structure
    }

    /// The geometry of this run.
    pub fn chain(&self) -> &Chain<N> {
        &self.chain
    }

    /// The N damped modes at the pose, ascending in frequency.
    pub fn modes(&self) -> &[Mode; N] {
        &self.modes
    }

    /// The warnings raised since the last call (the validity warning, once per run).
    pub fn take_warnings(&mut self) -> Vec<String> {
        std::mem::take(&mut self.warnings)
    }

    /// Holds every rotation bound (bounds off: the midpoint and the sample) at `time`
    /// against ±validity_limit; the first excursion clears `valid` and raises a warning.
    fn check_validity(&mut self, time: f64) {
        if !self.valid {
            return;
        }
        let limit = self.params.validity_limit;
        for i in 0..N {
            let extremes = if self.params.bounds_enabled {
                let hw = self.half_width(&self.tip_gradient, Some(i));
                [self.mid.d[i] - hw, self.mid.d[i] + hw]
            } else {
                [self.mid.d[i], self.sample.d[i]]
            };
            if let Some(x) = extremes.into_iter().find(|x| !(x.abs() <= limit)) {
                self.valid = false;
                self.warnings.push(format!(
                    "the linear model is outside its range: the rotation bound of rod {} is {:.4} deg at t = {time:.4} s, beyond validity_limit = ±{} deg (small rotations about the pose); results past this time are those of the linear model, not of the boom",
                    i + 2,
                    x.to_degrees(),
                    limit.to_degrees()
                ));
                return;
            }
        }
    }

    /// The Newmark step for sub-step h, rebuilt only when h changes.
    fn newmark_for(&mut self, h: f64) -> Result<(), String> {
        let current = self.newmark.as_ref().map(|n| n.h);
        if current.is_none_or(|c| (c - h).abs() > 1e-12 * h) {
            let s = &self.structure;
            let p = &self.params;
            self.newmark = Some(Newmark::new(
                &s.mass,
                &s.damping,
                &s.stiffness,
                h,
                p.beta,
                p.gamma,
            )?);
        }
        Ok(())
    }

    /// Starts (first step) or advances (later steps) the moments and initial accelerations.
    fn begin_step(&mut self, time: f64, g: &Mat<N, N>, inputs: &BendInputs<N>) {
        match self.previous_point {
            None => {
                self.mid.a = self.mass_inverse * (g * Vector::from(inputs.mid));
                self.sample.a = self.mass_inverse * (g * Vector::from(inputs.sample));
                if self.params.bounds_enabled {
                    let per_u =
                        self.mass_inverse * g * Mat::from_diagonal(&Vector::from(inputs.radius));
                    self.bounds = Some(match self.params.coupling {
                        Coupling::Joint => Bounds::Joint(Box::new(Covariance::start(
                            uniform_correlation(self.params.corr_cross),
                            &per_u,
                        ))),
                        Coupling::Independent => {
                            Bounds::Independent(Box::new(std::array::from_fn(|b| {
                                Covariance::start(Mat::<1, 1>::new(1.0), &column(&per_u, b))
                            })))
                        }
                    });
                }
            }
            Some(t_prev) => {
                let a = (-on_nanoseconds(time - t_prev) / self.params.corr_time).exp();
                match &mut self.bounds {
                    Some(Bounds::Joint(c)) => c.advance_process(a),
                    Some(Bounds::Independent(cs)) => {
                        cs.iter_mut().for_each(|c| c.advance_process(a))
                    }
                    None => {}
                }
            }
        }
        self.previous_point = Some(time);
    }

    /// Advances from `time` by `step` (s) with `inputs` (checked by [`BendInputs::checked`])
    /// held over the step.
    pub fn step(&mut self, time: f64, step: f64, inputs: &BendInputs<N>) -> Result<(), String> {
        if !(step > 0.0) || !step.is_finite() {
            return Err(format!("communication step {step} s must be positive"));
        }
        let substeps = substeps(step, self.params.h_internal)? as f64;
        self.newmark_for(on_nanoseconds(step) / substeps)?;
        let g = self.chain.force_map(&inputs.directions);
        self.begin_step(time, &g, inputs);
        let nm = self.newmark.as_ref().expect("built above");
        let kg = nm.khat_inv * g;
        let (load_mid, load_sample) = (
            kg * Vector::from(inputs.mid),
            kg * Vector::from(inputs.sample),
        );
        // on locals: the motions stay in registers instead of being copied back each sub-step
        let (mut mid, mut sample) = (self.mid, self.sample);
        self.sample_is_mid &= (0..N).all(|b| inputs.sample[b].to_bits() == inputs.mid[b].to_bits());
        if self.sample_is_mid {
            for _ in 0..substeps as u64 {
                mid = nm.step_preloaded(&mid, &load_mid);
            }
            sample = mid;
        } else {
            for _ in 0..substeps as u64 {
                mid = nm.step_preloaded(&mid, &load_mid);
                sample = nm.step_preloaded(&sample, &load_sample);
            }
        }
        (self.mid, self.sample) = (mid, sample);
        // the bound: the m sub-steps at once (the u-block stays R_c and the inputs are held)
        if self.bounds.is_some() {
            let m = substeps as usize;
            if self.lift.as_ref().is_none_or(|l| l.m != m || l.h != nm.h) {
                self.lift = Some(Lift::new(nm, m));
            }
            let lift = self.lift.as_ref().expect("built above");
            let gd = Mat::<N, N>::from_fn(|i, b| g[(i, b)] * inputs.radius[b]);
            match &mut self.bounds {
                Some(Bounds::Joint(c)) => c.lifted_step(lift, &gd),
                Some(Bounds::Independent(cs)) => {
                    for (b, c) in cs.iter_mut().enumerate() {
                        c.lifted_step(lift, &column(&gd, b));
                    }
                }
                None => {}
            }
        }
        self.check_validity(time + step);
        Ok(())
    }

    /// Half-width (rad or m) of gᵀ θ, or of θ_i when `component` is given: NaN with
    /// bounds disabled, 0 before the first step (the start state is exact).
    fn half_width(&self, g: &Vector<N>, component: Option<usize>) -> f64 {
        if !self.params.bounds_enabled {
            return f64::NAN;
        }
        match &self.bounds {
            None => 0.0,
            Some(Bounds::Joint(c)) => match component {
                Some(i) => c.component_variance(i).sqrt(),
                None => c.displacement_variance(g).sqrt(),
            },
            Some(Bounds::Independent(cs)) => cs
                .iter()
                .map(|c| match component {
                    Some(i) => c.component_variance(i).sqrt(),
                    None => c.displacement_variance(g).sqrt(),
                })
                .sum(),
        }
    }

    /// Every output at the current time (deg, m).
    pub fn outputs(&self) -> BoomOutputs {
        let mut out = BoomOutputs::default();
        self.write_outputs(&mut out);
        out
    }

    /// [`BoomSimulation::outputs`] into `out`, its arrays kept (no allocation once they
    /// have the boom's N + 1 rods: the FMU's every step).
    pub fn write_outputs(&self, out: &mut BoomOutputs) {
        let deg = f64::to_degrees;
        let l = &self.params.length;
        // l sin θ is monotone on [−90°, 90°]; a bound beyond that is clamped to ±l
        let quarter = std::f64::consts::FRAC_PI_2;
        let offset = |i: usize, theta: f64| l[i + 1] * sine::sin(theta.clamp(-quarter, quarter));
        for rods in [
            &mut out.theta_mid,
            &mut out.theta_lower,
            &mut out.theta_upper,
            &mut out.theta_sample,
            &mut out.offset_mid,
            &mut out.offset_lower,
            &mut out.offset_upper,
            &mut out.offset_sample,
            &mut out.section_angle,
        ] {
            rods.clear();
            rods.resize(N + 1, 0.0);
        }
        out.section_angle[0] = 90.0;
        for i in 0..N {
            let (mid, sample) = (self.mid.d[i], self.sample.d[i]);
            let hw = self.half_width(&self.tip_gradient, Some(i));
            let (lo, hi) = (mid - hw, mid + hw);
            let k = i + 1;
            out.theta_mid[k] = deg(mid);
            out.theta_lower[k] = deg(lo);
            out.theta_upper[k] = deg(hi);
            out.theta_sample[k] = deg(sample);
            out.offset_mid[k] = offset(i, mid);
            out.offset_lower[k] = offset(i, lo);
            out.offset_upper[k] = offset(i, hi);
            out.offset_sample[k] = offset(i, sample);
            out.section_angle[k] = deg(self.chain.elevation()[i] + mid);
        }
        let g = &self.tip_gradient;
        out.tip_mid = g.dot(&self.mid.d);
        let hw = self.half_width(g, None);
        out.tip_lower = out.tip_mid - hw;
        out.tip_upper = out.tip_mid + hw;
        out.tip_sample = g.dot(&self.sample.d);
        out.valid = self.valid;
    }
}

/// The number of equal internal sub-steps of a communication step `step` (s):
/// ⌈step / h_internal⌉ (so a sub-step never exceeds `h_internal`); refused beyond 10⁹.
pub fn substeps(step: f64, h_internal: f64) -> Result<usize, String> {
    let m = (on_nanoseconds(step) / h_internal * (1.0 - 1e-12))
        .ceil()
        .max(1.0);
    if !(m <= 1e9) {
        return Err(format!(
            "communication step {step} s needs {m} internal steps of h_internal = {h_internal} s"
        ));
    }
    Ok(m as usize)
}

/// A duration (s) taken to the whole nanosecond when it lies within 1e-9 of its own size of
/// one: a communication step or the time since the previous point, which masters compute a
/// few ulps apart (t₀ + k·h in floating point, or differences of times counted in integer
/// nanoseconds as libcosim does; beyond 64 s one ulp of the time exceeds 1e-12 of a 10 ms
/// step). The same duration then gives the same number of sub-steps, the same integrator
/// and the same process decay, so two masters' runs stay equal to the last bit. Durations
/// off the nanosecond grid are left as they are.
pub fn on_nanoseconds(duration: f64) -> f64 {
    let snapped = (duration * 1e9).round() / 1e9;
    if (snapped - duration).abs() <= 1e-9 * duration.abs() {
        snapped
    } else {
        duration
    }
}

/// Column b of an N × N matrix as an N × 1 matrix.
fn column<const N: usize>(m: &Mat<N, N>, b: usize) -> Mat<N, 1> {
    Mat::<N, 1>::from_column_slice(m.column(b).as_slice())
}

#[cfg(test)]
mod extreme_scale {
    use super::*;

    /// Fuzz finding (fmi_boom): a section length of 1.6e-83 m made the modes'
    /// Schur iteration run forever inside fmi2GetInteger during initialisation. It must end
    /// (an error, or modes) at once.
    #[test]
    fn a_tiny_section_length_ends_with_an_error_not_a_hang() {
        let mut p = BoomParams::defaults();
        p.length[3] = 1.6283261805209704e-83;
        match BoomSimulation::new(p) {
            Err(e) => assert!(e.contains("modes"), "{e}"),
            Ok(sim) => assert!(sim.modes().iter().all(|m| m.frequency.is_finite())),
        }
    }
}

/// Two runs of the default boom (for tests that compare runs).
#[cfg(test)]
fn two_default_runs() -> (BoomSimulation, BoomSimulation) {
    let p = BoomParams::defaults();
    (
        BoomSimulation::new(p.clone()).unwrap(),
        BoomSimulation::new(p).unwrap(),
    )
}

#[cfg(test)]
mod master_time {
    use super::*;
    use crate::BENDS;

    /// Two masters' ways to the same communication points — t₀ + k·h with a constant step
    /// (boomsim) and times counted in integer nanoseconds with steps as their differences
    /// (libcosim) — give the same run to the last bit past 64 s, where one ulp of the time
    /// exceeds 1e-12 of the step.
    #[test]
    fn steps_a_few_ulps_apart_give_the_same_run() {
        let (mut a, mut b) = two_default_runs();
        let ns = |k: u64| (k * 10_000_000) as f64 / 1e9;
        let mut differing_steps = 0;
        for k in 0..14_000u64 {
            let inputs = BendInputs {
                mid: std::array::from_fn(|j| 1e3 * ((k as f64 * 0.013 + j as f64).sin())),
                radius: [500.0; BENDS],
                sample: [0.0; BENDS],
                directions: [[0.0, 1.0]; BENDS],
            };
            let (t, h) = (ns(k), ns(k + 1) - ns(k));
            if (h - 0.01).abs() > 1e-12 * 0.01 {
                differing_steps += 1;
            }
            a.step(k as f64 * 0.01, 0.01, &inputs).unwrap();
            b.step(t, h, &inputs).unwrap();
        }
        // beyond 64 s steps differ from 10 ms by more than 1e-12 of it
        assert!(differing_steps > 100, "{differing_steps}");
        let (oa, ob) = (a.outputs(), b.outputs());
        assert_eq!(oa.tip_mid, ob.tip_mid);
        assert_eq!(oa.tip_upper, ob.tip_upper);
        assert_eq!(oa.theta_mid, ob.theta_mid);
        assert_eq!(substeps(0.010000000000000028, 1e-3).unwrap(), 10);
        assert_eq!(substeps(0.0100001, 1e-3).unwrap(), 11);
        assert_eq!(on_nanoseconds(1.5e-10), 1.5e-10);
    }
}

#[cfg(test)]
mod sample_motion {
    use super::*;
    use crate::BENDS;

    /// While the sample input is the midpoint's the sample's motion is copied, not stepped;
    /// when it departs the sample is stepped from there on. Either way it is to the bit the
    /// midpoint motion of a run whose midpoint input is that sample history.
    #[test]
    fn a_sample_equal_to_the_midpoint_is_the_midpoint_motion_to_the_bit() {
        let (mut run, mut reference) = two_default_runs();
        for k in 0..400 {
            let mid: [f64; BENDS] =
                std::array::from_fn(|b| 2e3 * (1.0 + (0.05 * k as f64 + b as f64).sin()));
            let sample = if k < 150 { mid } else { mid.map(|f| 1.1 * f) };
            let inputs = BendInputs {
                mid,
                radius: [300.0; BENDS],
                sample,
                directions: [[0.6, -0.8]; BENDS],
            };
            run.step(k as f64 * 0.01, 0.01, &inputs).unwrap();
            let as_mid = BendInputs {
                mid: sample,
                sample,
                ..inputs
            };
            reference.step(k as f64 * 0.01, 0.01, &as_mid).unwrap();
            let (o, r) = (run.outputs(), reference.outputs());
            assert_eq!(o.theta_sample, r.theta_mid, "step {k}");
            assert_eq!(o.tip_sample, r.tip_mid, "step {k}");
            assert_eq!(k < 150, o.theta_sample == o.theta_mid, "step {k}");
        }
    }
}

#[cfg(test)]
mod sections {
    //! Booms of 3 to 7 sections: the run's bounds of the tip and of every rotation against
    //! the direct ellipsoid form sqrt(sᵀ P s) (bounds.md section 3), its sensitivities s
    //! taken from runs of the same boom's sample path (linear in the sample force, from
    //! rest): one run per held unit force, channel and communication step.
    use super::*;
    use crate::test_booms::sections;
    use rand::{Rng, SeedableRng};

    const STEPS: usize = 5;
    const DT: f64 = 0.1;

    /// Random held inputs for every communication step.
    fn inputs<const N: usize>() -> Vec<BendInputs<N>> {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(N as u64);
        (0..STEPS)
            .map(|_| BendInputs {
                mid: std::array::from_fn(|_| rng.gen_range(-5e3..5e3)),
                radius: std::array::from_fn(|_| rng.gen_range(500.0..3e3)),
                sample: [0.0; N],
                directions: std::array::from_fn(|_| {
                    let a: f64 = rng.gen_range(0.0..std::f64::consts::TAU);
                    [a.cos(), a.sin()]
                }),
            })
            .collect()
    }

    /// Every output of `p`'s run with `inputs`, after each step.
    fn run<const N: usize>(p: &BoomParams, inputs: &[BendInputs<N>]) -> Vec<BoomOutputs> {
        let mut sim = BoomSimulation::<N>::of_sections(p.clone()).unwrap();
        (0..STEPS)
            .map(|k| {
                sim.step(k as f64 * DT, DT, &inputs[k]).unwrap();
                sim.outputs()
            })
            .collect()
    }

    fn check<const N: usize>() {
        let p = BoomParams {
            h_internal: 0.05,
            corr_time: 0.8,
            corr_cross: 0.3,
            ..sections(N)
        };
        let given = inputs::<N>();
        let bounds = run(&p, &given);
        // s[n][b]: the outputs when the sample is F_rad of channel b at step n alone
        let quiet = BoomParams {
            bounds_enabled: false,
            ..p.clone()
        };
        let mut sens = vec![vec![]; STEPS];
        for (n, row) in sens.iter_mut().enumerate() {
            for b in 0..N {
                let mut ins: Vec<BendInputs<N>> = given
                    .iter()
                    .map(|i| BendInputs {
                        mid: [0.0; N],
                        ..i.clone()
                    })
                    .collect();
                ins[n].sample[b] = given[n].radius[b];
                row.push(run(&quiet, &ins));
            }
        }
        let rho_t =
            |n: usize, m: usize| (-((n as f64) - (m as f64)).abs() * DT / p.corr_time).exp();
        let r = |b: usize, c: usize| if b == c { 1.0 } else { p.corr_cross };
        // quantity q: rod q + 2's rotation (deg) for q < N, the tip (m) for q = N
        let sample = |o: &BoomOutputs, q: usize| {
            if q < N {
                o.theta_sample[q + 1]
            } else {
                o.tip_sample
            }
        };
        let half = |o: &BoomOutputs, q: usize| {
            if q < N {
                o.theta_upper[q + 1] - o.theta_mid[q + 1]
            } else {
                o.tip_upper - o.tip_mid
            }
        };
        for k in 0..STEPS {
            for q in 0..=N {
                let mut sum = 0.0;
                for n in 0..=k {
                    for m in 0..=k {
                        for b in 0..N {
                            for c in 0..N {
                                sum += sample(&sens[n][b][k], q)
                                    * rho_t(n, m)
                                    * r(b, c)
                                    * sample(&sens[m][c][k], q);
                            }
                        }
                    }
                }
                let (direct, run) = (sum.sqrt(), half(&bounds[k], q));
                assert!(
                    (run - direct).abs() <= 1e-8 * direct,
                    "{N} sections, step {k}, quantity {q}: the run's half-width {run:e} against the direct form's {direct:e}"
                );
            }
        }
    }

    #[test]
    fn the_bounds_of_three_to_seven_sections_are_the_direct_forms() {
        crate::test_booms::for_three_to_seven!(check);
    }
}
