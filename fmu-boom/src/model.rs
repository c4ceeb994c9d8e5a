//! The FMI adapter: parameters and inputs from the value store into a
//! [`BoomSimulation`], its outputs back into the store (angles in degrees).

use crate::variables::{vr, GUID, MODEL_IDENTIFIER, VARIABLES};
use boom_model::params::BoomParams;
use boom_model::simulation::{BendInputs, BoomOutputs, BoomSimulation};
use boom_model::BENDS;
use fmi2_export::{Context, Experiment, Kind, Model, Store, VariableInfo};

/// The Boom model behind the FMU (see the module documentation).
#[derive(Debug, Clone, Default)]
pub struct BoomModel {
    running: Option<Running>,
}

/// An initialised instance: the run and where its inputs and outputs are in the store.
#[derive(Debug, Clone)]
struct Running {
    simulation: BoomSimulation,
    slots: Slots,
}

/// The store positions of the inputs read and the outputs written at every step, resolved
/// once per instance (the value references are the generated `vr` constants).
#[derive(Debug, Clone)]
struct Slots {
    /// F_mid, F_rad, F_sample, dir_x, dir_z by bend.
    inputs: [[usize; BENDS]; 5],
    /// The nine per-rod output arrays in [`write_outputs`]' order.
    rods: [[usize; 7]; 9],
    /// tip_mid, tip_lower, tip_upper, tip_sample.
    tip: [usize; 4],
}

impl Slots {
    fn new(store: &Store) -> Result<Slots, String> {
        fn resolve<const K: usize>(store: &Store, refs: &[u32; K]) -> Result<[usize; K], String> {
            let mut out = [0; K];
            for (p, r) in out.iter_mut().zip(refs) {
                *p = store.position(Kind::Real, *r).ok_or_else(|| {
                    format!("the model description has no Real value reference {r}")
                })?;
            }
            Ok(out)
        }
        let inputs = [vr::F_MID, vr::F_RAD, vr::F_SAMPLE, vr::DIR_X, vr::DIR_Z];
        let rods = [
            vr::THETA_MID,
            vr::THETA_LOWER,
            vr::THETA_UPPER,
            vr::THETA_SAMPLE,
            vr::OFFSET_MID,
            vr::OFFSET_LOWER,
            vr::OFFSET_UPPER,
            vr::OFFSET_SAMPLE,
            vr::SECTION_ANGLE,
        ];
        let tip = [vr::TIP_MID, vr::TIP_LOWER, vr::TIP_UPPER, vr::TIP_SAMPLE];
        let mut slots = Slots {
            inputs: [[0; BENDS]; 5],
            rods: [[0; 7]; 9],
            tip: resolve(store, &tip)?,
        };
        for (p, refs) in slots.inputs.iter_mut().zip(&inputs) {
            *p = resolve(store, refs)?;
        }
        for (p, refs) in slots.rods.iter_mut().zip(&rods) {
            *p = resolve(store, refs)?;
        }
        Ok(slots)
    }

    fn read_inputs(&self, store: &Store) -> Result<BendInputs, String> {
        let real = |slots: &[usize; BENDS]| slots.map(|p| store.real_at(p));
        let [mid, radius, sample, x, z] = self.inputs.each_ref().map(real);
        BendInputs {
            mid,
            radius,
            sample,
            directions: std::array::from_fn(|b| [x[b], z[b]]),
        }
        .checked()
    }

    fn write_outputs(&self, store: &mut Store, out: &BoomOutputs) {
        let arrays: [&[f64; 7]; 9] = [
            &out.theta_mid,
            &out.theta_lower,
            &out.theta_upper,
            &out.theta_sample,
            &out.offset_mid,
            &out.offset_lower,
            &out.offset_upper,
            &out.offset_sample,
            &out.section_angle,
        ];
        for (slots, values) in self.rods.iter().zip(arrays) {
            for (p, x) in slots.iter().zip(values) {
                store.set_real_at(*p, *x);
            }
        }
        let tip = [out.tip_mid, out.tip_lower, out.tip_upper, out.tip_sample];
        for (p, x) in self.tip.iter().zip(tip) {
            store.set_real_at(*p, x);
        }
        store.set_boolean(vr::VALID, out.valid);
    }
}

/// The calculated parameters: the damped modes at the pose, the smallest eigenvalue of
/// K + K_g and the α of mass-proportional damping in use, computed once when the run is
/// built.
fn write_calculated(store: &mut Store, sim: &BoomSimulation) {
    for (i, mode) in sim.modes().iter().enumerate() {
        store.set_real(vr::MODE_FREQUENCY[i], mode.frequency);
        store.set_real(vr::MODE_DAMPING[i], mode.damping);
    }
    store.set_real(
        vr::STIFFNESS_MIN_EIGENVALUE,
        sim.structure().stiffness_min_eigenvalue(),
    );
    store.set_real(vr::DAMPING_ALPHA_USED, sim.structure().mass_damping_alpha);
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

    fn initialize(&mut self, store: &mut Store, _experiment: &Experiment) -> Result<(), String> {
        // inputs are checked when they are used, at the first step: during initialisation a
        // master may set them one at a time, so they can be inconsistent in between
        let simulation = BoomSimulation::new(BoomParams::from_parameters(store)?)?;
        let slots = Slots::new(store)?;
        write_calculated(store, &simulation);
        slots.write_outputs(store, &simulation.outputs());
        self.running = Some(Running { simulation, slots });
        Ok(())
    }

    fn do_step(&mut self, store: &mut Store, time: f64, step: f64) -> Result<(), String> {
        let Running { simulation, slots } = self
            .running
            .as_mut()
            .ok_or_else(|| "model is not initialised".to_string())?;
        let inputs = slots.read_inputs(store)?;
        simulation.step(time, step, &inputs)?;
        slots.write_outputs(store, &simulation.outputs());
        Ok(())
    }

    fn take_warnings(&mut self) -> Vec<String> {
        self.running
            .as_mut()
            .map(|r| r.simulation.take_warnings())
            .unwrap_or_default()
    }
}
