//! The FMI adapter: parameters and inputs from the value store into a
//! [`BoomSimulation`], its outputs back into the store (angles in degrees).

use crate::variables::{vr, GUID, MODEL_IDENTIFIER, VARIABLES};
use boom_model::params::BoomParams;
use boom_model::simulation::{BendInputs, BoomOutputs, BoomSimulation};
use boom_model::BENDS;
use fmi2_export::{Context, Experiment, Model, Store, VariableInfo};

/// The Boom model behind the FMU (see the module documentation).
#[derive(Debug, Clone, Default)]
pub struct BoomModel {
    simulation: Option<BoomSimulation>,
}

impl BoomModel {
    fn running(&mut self) -> Result<&mut BoomSimulation, String> {
        self.simulation
            .as_mut()
            .ok_or_else(|| "model is not initialised".to_string())
    }
}

fn read_inputs(store: &Store) -> Result<BendInputs, String> {
    let real = |refs: &[u32; BENDS]| refs.map(|r| store.real(r));
    let (x, z) = (real(&vr::DIR_X), real(&vr::DIR_Z));
    BendInputs {
        mid: real(&vr::F_MID),
        radius: real(&vr::F_RAD),
        sample: real(&vr::F_SAMPLE),
        directions: std::array::from_fn(|b| [x[b], z[b]]),
    }
    .checked()
}

fn write_outputs(store: &mut Store, out: &BoomOutputs) {
    let arrays: [(&[u32; 7], &[f64; 7]); 9] = [
        (&vr::THETA_MID, &out.theta_mid),
        (&vr::THETA_LOWER, &out.theta_lower),
        (&vr::THETA_UPPER, &out.theta_upper),
        (&vr::THETA_SAMPLE, &out.theta_sample),
        (&vr::OFFSET_MID, &out.offset_mid),
        (&vr::OFFSET_LOWER, &out.offset_lower),
        (&vr::OFFSET_UPPER, &out.offset_upper),
        (&vr::OFFSET_SAMPLE, &out.offset_sample),
        (&vr::SECTION_ANGLE, &out.section_angle),
    ];
    for (refs, values) in arrays {
        for (r, x) in refs.iter().zip(values) {
            store.set_real(*r, *x);
        }
    }
    store.set_real(vr::TIP_MID, out.tip_mid);
    store.set_real(vr::TIP_LOWER, out.tip_lower);
    store.set_real(vr::TIP_UPPER, out.tip_upper);
    store.set_real(vr::TIP_SAMPLE, out.tip_sample);
    store.set_boolean(vr::VALID, out.valid);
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
        let sim = BoomSimulation::new(BoomParams::from_parameters(store)?)?;
        write_calculated(store, &sim);
        write_outputs(store, &sim.outputs());
        self.simulation = Some(sim);
        Ok(())
    }

    fn do_step(&mut self, store: &mut Store, time: f64, step: f64) -> Result<(), String> {
        let inputs = read_inputs(store)?;
        let sim = self.running()?;
        sim.step(time, step, &inputs)?;
        write_outputs(store, &sim.outputs());
        Ok(())
    }

    fn take_warnings(&mut self) -> Vec<String> {
        self.simulation
            .as_mut()
            .map(BoomSimulation::take_warnings)
            .unwrap_or_default()
    }
}
