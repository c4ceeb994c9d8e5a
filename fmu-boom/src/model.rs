//! The FMI adapter: reads parameters and inputs from the value store, runs the midpoint,
//! sample and bound computations over each communication step, writes the outputs.
//!
//! Time stepping: a communication step Δ is split into m = ⌈Δ / h_internal⌉ equal
//! sub-steps of Δ/m (so any Δ > 0 is accepted and the internal step never exceeds
//! `h_internal`); the Newmark matrices are rebuilt only when Δ/m changes. Inputs are held
//! over the step (FMI 2.0 without input derivatives). The boom starts at rest, undeformed,
//! at the working pose (gravity is balanced by the hydraulics at the pose; θ are
//! deviations), with the initial acceleration M⁻¹ τ(t₀) from the inputs of the first step.
//!
//! Bounds: θ_i ± sqrt(Σ_ii) (deg); offsets l_i sin θ (monotone for |θ| < 90°, so the bounds
//! of the offset are the offsets of the angle bounds); the tip's vertical displacement is
//! bounded as its own linear output gᵀ θ, not as a sum of offsets.

use crate::bounds::{uniform_correlation, Covariance};
use crate::kinematics::Chain;
use crate::newmark::{Motion, Newmark};
use crate::params::{BoomParams, Coupling};
use crate::structure::Structure;
use crate::variables::{vr, GUID, MODEL_IDENTIFIER, VARIABLES};
use crate::{Mat, Vector, BENDS, DOF};
use fmi2_export::{Context, Model, Store, VariableInfo};

/// Tolerance on |dir| − 1 for the force direction inputs.
const DIRECTION_TOLERANCE: f64 = 1e-6;

/// The bound recursion(s) of the chosen coupling.
#[derive(Debug, Clone)]
enum Bounds {
    Joint(Box<Covariance<DOF, BENDS>>),
    Independent(Box<[Covariance<DOF, 1>; BENDS]>),
}

/// Inputs held over one communication step, in SI units.
#[derive(Debug, Clone)]
struct HeldInputs {
    mid: Vector<BENDS>,
    radius: Vector<BENDS>,
    sample: Vector<BENDS>,
    directions: [[f64; 2]; BENDS],
}

impl HeldInputs {
    fn read(store: &Store) -> Result<HeldInputs, String> {
        let mut directions = [[0.0; 2]; BENDS];
        for (b, dir) in directions.iter_mut().enumerate() {
            let (x, z) = (store.real(vr::DIR_X[b]), store.real(vr::DIR_Z[b]));
            let norm = x.hypot(z);
            if !((norm - 1.0).abs() <= DIRECTION_TOLERANCE) {
                return Err(format!(
                    "dir_x[{j}] = {x}, dir_z[{j}] = {z} is not a unit direction (norm {norm})",
                    j = b + 2
                ));
            }
            *dir = [x / norm, z / norm];
        }
        let radius = Vector::<BENDS>::from_fn(|b, _| store.real(vr::F_RAD[b]));
        if let Some(b) = radius.iter().position(|r| *r < 0.0) {
            return Err(format!(
                "F_rad[{}] = {} N must not be negative",
                b + 2,
                radius[b]
            ));
        }
        Ok(HeldInputs {
            mid: Vector::from_fn(|b, _| store.real(vr::F_MID[b])),
            radius,
            sample: Vector::from_fn(|b, _| store.real(vr::F_SAMPLE[b])),
            directions,
        })
    }
}

/// The running simulation of one instance after initialisation.
#[derive(Debug, Clone)]
struct Simulation {
    params: BoomParams,
    chain: Chain,
    structure: Structure,
    mass_inverse: Mat<DOF, DOF>,
    tip_gradient: Vector<DOF>,
    newmark: Option<Newmark<DOF>>,
    mid: Motion<DOF>,
    sample: Motion<DOF>,
    bounds: Option<Bounds>,
    /// Time of the previous communication point (the process advances from it).
    previous_point: Option<f64>,
}

impl Simulation {
    fn new(params: BoomParams) -> Result<Simulation, String> {
        let chain = Chain::new(&params.length, &params.pose);
        let structure = Structure::new(&params, &chain)?;
        let mass_inverse = structure
            .mass
            .try_inverse()
            .ok_or("mass matrix is singular")?;
        Ok(Simulation {
            tip_gradient: chain.tip_vertical_gradient(),
            params,
            chain,
            structure,
            mass_inverse,
            newmark: None,
            mid: Motion::rest(),
            sample: Motion::rest(),
            bounds: None,
            previous_point: None,
        })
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
    fn begin_step(&mut self, time: f64, g: &Mat<DOF, BENDS>, inputs: &HeldInputs) {
        match self.previous_point {
            None => {
                self.mid.a = self.mass_inverse * (g * inputs.mid);
                self.sample.a = self.mass_inverse * (g * inputs.sample);
                if self.params.bounds_enabled {
                    let per_u = self.mass_inverse * g * Mat::from_diagonal(&inputs.radius);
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
                let a = (-(time - t_prev) / self.params.corr_time).exp();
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

    fn step(&mut self, time: f64, step: f64, inputs: &HeldInputs) -> Result<(), String> {
        let substeps = (step / self.params.h_internal * (1.0 - 1e-12))
            .ceil()
            .max(1.0);
        if substeps > 1e9 {
            return Err(format!(
                "communication step {step} s needs {substeps} internal steps of h_internal = {} s",
                self.params.h_internal
            ));
        }
        self.newmark_for(step / substeps)?;
        let g = self.chain.force_map(&inputs.directions);
        self.begin_step(time, &g, inputs);
        let nm = self.newmark.as_ref().expect("built above");
        let kg = nm.khat_inv * g;
        let (load_mid, load_sample) = (kg * inputs.mid, kg * inputs.sample);
        let w = kg * Mat::from_diagonal(&inputs.radius);
        let joint_w_r = match &self.bounds {
            Some(Bounds::Joint(c)) => Some(w * c.correlation()),
            _ => None,
        };
        for _ in 0..substeps as u64 {
            self.mid = nm.step_preloaded(&self.mid, &load_mid);
            self.sample = nm.step_preloaded(&self.sample, &load_sample);
            match &mut self.bounds {
                Some(Bounds::Joint(c)) => c.substep(nm, &w, joint_w_r.as_ref().expect("joint")),
                Some(Bounds::Independent(cs)) => {
                    for (b, c) in cs.iter_mut().enumerate() {
                        let wb = column(&w, b);
                        c.substep(nm, &wb, &wb);
                    }
                }
                None => {}
            }
        }
        Ok(())
    }

    /// Half-width (rad or m) of gᵀ θ, or of θ_i when `component` is given: NaN with
    /// bounds disabled, 0 before the first step (the start state is exact).
    fn half_width(&self, g: &Vector<DOF>, component: Option<usize>) -> f64 {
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

    /// Writes every output for the current state.
    fn write_outputs(&self, store: &mut Store) {
        let deg = f64::to_degrees;
        let l = &self.params.length;
        for r in [
            &vr::THETA_MID,
            &vr::THETA_LOWER,
            &vr::THETA_UPPER,
            &vr::THETA_SAMPLE,
        ] {
            store.set_real(r[0], 0.0);
        }
        for r in [
            &vr::OFFSET_MID,
            &vr::OFFSET_LOWER,
            &vr::OFFSET_UPPER,
            &vr::OFFSET_SAMPLE,
        ] {
            store.set_real(r[0], 0.0);
        }
        store.set_real(vr::SECTION_ANGLE[0], 90.0);
        // l sin θ is monotone on [−90°, 90°]; a bound beyond that is clamped to ±l
        let quarter = std::f64::consts::FRAC_PI_2;
        let offset = |i: usize, theta: f64| l[i + 1] * theta.clamp(-quarter, quarter).sin();
        for i in 0..DOF {
            let (mid, sample) = (self.mid.d[i], self.sample.d[i]);
            let hw = self.half_width(&self.tip_gradient, Some(i));
            let (lo, hi) = (mid - hw, mid + hw);
            let k = i + 1;
            store.set_real(vr::THETA_MID[k], deg(mid));
            store.set_real(vr::THETA_LOWER[k], deg(lo));
            store.set_real(vr::THETA_UPPER[k], deg(hi));
            store.set_real(vr::THETA_SAMPLE[k], deg(sample));
            store.set_real(vr::OFFSET_MID[k], offset(i, mid));
            store.set_real(vr::OFFSET_LOWER[k], offset(i, lo));
            store.set_real(vr::OFFSET_UPPER[k], offset(i, hi));
            store.set_real(vr::OFFSET_SAMPLE[k], offset(i, sample));
            store.set_real(vr::SECTION_ANGLE[k], deg(self.chain.elevation[i] + mid));
        }
        let g = &self.tip_gradient;
        let tip_mid = g.dot(&self.mid.d);
        let hw = self.half_width(g, None);
        store.set_real(vr::TIP_MID, tip_mid);
        store.set_real(vr::TIP_LOWER, tip_mid - hw);
        store.set_real(vr::TIP_UPPER, tip_mid + hw);
        store.set_real(vr::TIP_SAMPLE, g.dot(&self.sample.d));
    }
}

/// Column b of a DOF × BENDS matrix as a DOF × 1 matrix.
fn column(m: &Mat<DOF, BENDS>, b: usize) -> Mat<DOF, 1> {
    Mat::<DOF, 1>::from_column_slice(m.column(b).as_slice())
}

/// The Boom model behind the FMU (see the module documentation).
#[derive(Debug, Clone, Default)]
pub struct BoomModel {
    simulation: Option<Simulation>,
}

impl BoomModel {
    fn running(&mut self) -> Result<&mut Simulation, String> {
        self.simulation
            .as_mut()
            .ok_or_else(|| "model is not initialised".to_string())
    }
}

impl Model for BoomModel {
    const MODEL_IDENTIFIER: &'static str = MODEL_IDENTIFIER;
    const GUID: &'static str = GUID;

    fn variables() -> &'static [VariableInfo] {
        VARIABLES
    }

    fn new(_context: &Context) -> Result<Self, String> {
        Ok(BoomModel::default())
    }

    fn initialize(&mut self, store: &mut Store, _start_time: f64) -> Result<(), String> {
        let params = BoomParams::from_store(store)?;
        HeldInputs::read(store)?;
        let sim = Simulation::new(params)?;
        // build the first step's matrices now so that a bad combination fails here
        Newmark::<DOF>::new(
            &sim.structure.mass,
            &sim.structure.damping,
            &sim.structure.stiffness,
            sim.params.h_internal,
            sim.params.beta,
            sim.params.gamma,
        )?;
        sim.write_outputs(store);
        self.simulation = Some(sim);
        Ok(())
    }

    fn do_step(&mut self, store: &mut Store, time: f64, step: f64) -> Result<(), String> {
        let inputs = HeldInputs::read(store)?;
        let sim = self.running()?;
        sim.step(time, step, &inputs)?;
        sim.write_outputs(store);
        Ok(())
    }
}
