//! The FMI adapter: parameters and inputs from the value store into a
//! [`BoomSimulation`], its outputs back into the store (angles in degrees).

use crate::variables::{vr, GUID, MODEL_IDENTIFIER, VARIABLES};
use boom_model::params::BoomParams;
use boom_model::simulation::{BendInputs, BoomOutputs, BoomSimulation};
use boom_model::uncertain::{self, StructureBox};
use boom_model::BENDS;
use fmu_export::{Context, Experiment, Kind, Model, Store, VariableInfo};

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
    /// The outputs of the last step, kept to be written over at the next.
    outputs: BoomOutputs,
}

/// A per-rod output array: its value references and where the run's outputs hold it.
type RodOutput = ([u32; 7], fn(&BoomOutputs) -> &[f64]);

/// A tip output: its value reference and where the run's outputs hold it.
type TipOutput = (u32, fn(&BoomOutputs) -> f64);

/// The per-rod output arrays (one table, so that a reference cannot be paired with another
/// array's values).
const ROD_OUTPUTS: [RodOutput; 9] = [
    (vr::THETA_MID, |o| &o.theta_mid),
    (vr::THETA_LOWER, |o| &o.theta_lower),
    (vr::THETA_UPPER, |o| &o.theta_upper),
    (vr::THETA_SAMPLE, |o| &o.theta_sample),
    (vr::OFFSET_MID, |o| &o.offset_mid),
    (vr::OFFSET_LOWER, |o| &o.offset_lower),
    (vr::OFFSET_UPPER, |o| &o.offset_upper),
    (vr::OFFSET_SAMPLE, |o| &o.offset_sample),
    (vr::SECTION_ANGLE, |o| &o.section_angle),
];

/// The tip's outputs likewise.
const TIP_OUTPUTS: [TipOutput; 4] = [
    (vr::TIP_MID, |o| o.tip_mid),
    (vr::TIP_LOWER, |o| o.tip_lower),
    (vr::TIP_UPPER, |o| o.tip_upper),
    (vr::TIP_SAMPLE, |o| o.tip_sample),
];

/// The store positions of the inputs read and the outputs written at every step, resolved
/// once per instance (the value references are the generated `vr` constants).
#[derive(Debug, Clone)]
struct Slots {
    /// F_mid by bend.
    mid: [usize; BENDS],
    /// F_rad by bend.
    radius: [usize; BENDS],
    /// F_sample by bend.
    sample: [usize; BENDS],
    /// dir_x by bend.
    dir_x: [usize; BENDS],
    /// dir_z by bend.
    dir_z: [usize; BENDS],
    /// [`ROD_OUTPUTS`]' arrays, in its order.
    rods: [[usize; 7]; 9],
    /// [`TIP_OUTPUTS`]', in its order.
    tip: [usize; 4],
}

/// The store positions of the Real value references `refs`.
fn positions<const K: usize>(store: &Store, refs: &[u32; K]) -> Result<[usize; K], String> {
    let mut out = [0; K];
    for (p, r) in out.iter_mut().zip(refs) {
        *p = store
            .position(Kind::Real, *r)
            .ok_or_else(|| format!("the model description has no Real value reference {r}"))?;
    }
    Ok(out)
}

impl Slots {
    /// The positions in `store` (an error names a reference the store does not hold).
    fn new(store: &Store) -> Result<Slots, String> {
        let mut rods = [[0; 7]; 9];
        for (p, (refs, _)) in rods.iter_mut().zip(&ROD_OUTPUTS) {
            *p = positions(store, refs)?;
        }
        Ok(Slots {
            mid: positions(store, &vr::F_MID)?,
            radius: positions(store, &vr::F_RAD)?,
            sample: positions(store, &vr::F_SAMPLE)?,
            dir_x: positions(store, &vr::DIR_X)?,
            dir_z: positions(store, &vr::DIR_Z)?,
            rods,
            tip: positions(store, &TIP_OUTPUTS.map(|(r, _)| r))?,
        })
    }

    /// The bend inputs from the store, checked.
    fn read_inputs(&self, store: &Store) -> Result<BendInputs, String> {
        let real = |slots: &[usize; BENDS]| slots.map(|p| store.real_at(p));
        let (x, z) = (real(&self.dir_x), real(&self.dir_z));
        BendInputs {
            mid: real(&self.mid),
            radius: real(&self.radius),
            sample: real(&self.sample),
            directions: std::array::from_fn(|b| [x[b], z[b]]),
        }
        .checked()
    }

    /// Every output into the store.
    fn write_outputs(&self, store: &mut Store, out: &BoomOutputs) {
        for (slots, (_, values)) in self.rods.iter().zip(&ROD_OUTPUTS) {
            for (p, x) in slots.iter().zip(values(out)) {
                store.set_real_at(*p, *x);
            }
        }
        for (p, (_, value)) in self.tip.iter().zip(&TIP_OUTPUTS) {
            store.set_real_at(*p, value(out));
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
        let params = BoomParams::from_parameters(store)?;
        // the structure box is boomsim study's; the FMU refuses one its boom cannot be in
        let structures = StructureBox::from_parameters(store)?;
        let (lower, upper) = structures.line_density;
        uncertain::check(&params, 0.5 * (lower + upper), &structures)?;
        let simulation = BoomSimulation::new(params)?;
        let slots = Slots::new(store)?;
        write_calculated(store, &simulation);
        let outputs = simulation.outputs();
        slots.write_outputs(store, &outputs);
        self.running = Some(Running {
            simulation,
            slots,
            outputs,
        });
        Ok(())
    }

    fn do_step(&mut self, store: &mut Store, time: f64, step: f64) -> Result<(), String> {
        let Running {
            simulation,
            slots,
            outputs,
        } = self
            .running
            .as_mut()
            .ok_or_else(|| "model is not initialised".to_string())?;
        let inputs = slots.read_inputs(store)?;
        simulation.step(time, step, &inputs)?;
        simulation.write_outputs(outputs);
        slots.write_outputs(store, outputs);
        Ok(())
    }

    fn take_warnings(&mut self) -> Vec<String> {
        self.running
            .as_mut()
            .map(|r| r.simulation.take_warnings())
            .unwrap_or_default()
    }
}
