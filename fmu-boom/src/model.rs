//! The FMI adapter: parameters and inputs from the value store into a
//! [`BoomSimulation`], its outputs back into the store (angles in degrees).

use crate::variables::vr;
use boom_model::params::BoomParams;
use boom_model::simulation::{BendInputs, BoomOutputs, BoomSimulation};
use boom_model::uncertain;
use fmu_export::{Context, Experiment, Kind, Model, Store};

/// The Boom model behind the FMU (see the module documentation). One binary serves booms of
/// 3 to 7 sections: the instance's model description (its guid) says which.
#[derive(Debug, Default)]
pub struct BoomModel {
    running: Option<Box<dyn Run>>,
}

impl Clone for BoomModel {
    fn clone(&self) -> BoomModel {
        BoomModel {
            running: self.running.as_ref().map(|r| r.boxed()),
        }
    }
}

/// An initialised instance of any number of sections, behind one interface.
trait Run: std::fmt::Debug + Send {
    /// Advances the run by one communication step with the inputs in `store`, and writes
    /// the outputs.
    fn step(&mut self, store: &mut Store, time: f64, step: f64) -> Result<(), String>;
    /// The warnings the run raised (taken).
    fn take_warnings(&mut self) -> Vec<String>;
    /// A copy (FMU states).
    fn boxed(&self) -> Box<dyn Run>;
}

/// An initialised instance of a boom of `N` sections: the run and where its inputs and
/// outputs are in the store.
#[derive(Debug, Clone)]
struct Running<const N: usize> {
    simulation: BoomSimulation<N>,
    slots: Slots<N>,
    /// The outputs of the last step, kept to be written over at the next.
    outputs: BoomOutputs,
}

/// A per-rod output array: its first element's value reference (element k of rod k + 1 at
/// that plus k, in every section count's description) and where the run's outputs hold it.
type RodOutput = (u32, fn(&BoomOutputs) -> &[f64]);

/// A tip output: its value reference and where the run's outputs hold it.
type TipOutput = (u32, fn(&BoomOutputs) -> f64);

/// The per-rod output arrays (one table, so that a reference cannot be paired with another
/// array's values).
const ROD_OUTPUTS: [RodOutput; 9] = [
    (vr::THETA_MID[0], |o| &o.theta_mid),
    (vr::THETA_LOWER[0], |o| &o.theta_lower),
    (vr::THETA_UPPER[0], |o| &o.theta_upper),
    (vr::THETA_SAMPLE[0], |o| &o.theta_sample),
    (vr::OFFSET_MID[0], |o| &o.offset_mid),
    (vr::OFFSET_LOWER[0], |o| &o.offset_lower),
    (vr::OFFSET_UPPER[0], |o| &o.offset_upper),
    (vr::OFFSET_SAMPLE[0], |o| &o.offset_sample),
    (vr::SECTION_ANGLE[0], |o| &o.section_angle),
];

/// The tip's outputs likewise.
const TIP_OUTPUTS: [TipOutput; 4] = [
    (vr::TIP_MID, |o| o.tip_mid),
    (vr::TIP_LOWER, |o| o.tip_lower),
    (vr::TIP_UPPER, |o| o.tip_upper),
    (vr::TIP_SAMPLE, |o| o.tip_sample),
];

/// The store positions of the inputs read and the outputs written at every step of a boom
/// of `N` sections, resolved once per instance.
#[derive(Debug, Clone)]
struct Slots<const N: usize> {
    /// F_mid by bend.
    mid: [usize; N],
    /// F_rad by bend.
    radius: [usize; N],
    /// F_sample by bend.
    sample: [usize; N],
    /// dir_x by bend.
    dir_x: [usize; N],
    /// dir_z by bend.
    dir_z: [usize; N],
    /// [`ROD_OUTPUTS`]' arrays, in its order (N + 1 rods each).
    rods: [Vec<usize>; 9],
    /// [`TIP_OUTPUTS`]', in its order.
    tip: [usize; 4],
}

/// The store positions of the `count` Real value references `first`, `first + 1`, …
fn positions(store: &Store, first: u32, count: usize) -> Result<Vec<usize>, String> {
    (first..first + count as u32)
        .map(|r| {
            store
                .position(Kind::Real, r)
                .ok_or_else(|| format!("the model description has no Real value reference {r}"))
        })
        .collect()
}

impl<const N: usize> Slots<N> {
    /// The positions in `store` (an error names a reference the store does not hold).
    fn new(store: &Store) -> Result<Slots<N>, String> {
        let bend = |first: u32| -> Result<[usize; N], String> {
            let p = positions(store, first, N)?;
            Ok(std::array::from_fn(|b| p[b]))
        };
        let mut rods: [Vec<usize>; 9] = Default::default();
        for (p, (first, _)) in rods.iter_mut().zip(&ROD_OUTPUTS) {
            *p = positions(store, *first, N + 1)?;
        }
        let mut tip = [0; 4];
        for (p, (r, _)) in tip.iter_mut().zip(&TIP_OUTPUTS) {
            *p = positions(store, *r, 1)?[0];
        }
        Ok(Slots {
            mid: bend(vr::F_MID[0])?,
            radius: bend(vr::F_RAD[0])?,
            sample: bend(vr::F_SAMPLE[0])?,
            dir_x: bend(vr::DIR_X[0])?,
            dir_z: bend(vr::DIR_Z[0])?,
            rods,
            tip,
        })
    }

    /// The bend inputs from the store, checked.
    fn read_inputs(&self, store: &Store) -> Result<BendInputs<N>, String> {
        let real = |slots: &[usize; N]| slots.map(|p| store.real_at(p));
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

/// The calculated parameters: the damped modes at the pose (mode i's at
/// `mode_frequency[1]`'s reference plus i), the smallest eigenvalue of K + K_g and the α of
/// mass-proportional damping in use, computed once when the run is built.
fn write_calculated<const N: usize>(store: &mut Store, sim: &BoomSimulation<N>) {
    for (i, mode) in sim.modes().iter().enumerate() {
        store.set_real(vr::MODE_FREQUENCY[0] + i as u32, mode.frequency);
        store.set_real(vr::MODE_DAMPING[0] + i as u32, mode.damping);
    }
    store.set_real(
        vr::STIFFNESS_MIN_EIGENVALUE,
        sim.structure().stiffness_min_eigenvalue(),
    );
    store.set_real(vr::DAMPING_ALPHA_USED, sim.structure().mass_damping_alpha);
}

impl<const N: usize> Running<N> {
    /// The run of the checked parameters in `store`, its calculated parameters and first
    /// outputs written.
    fn start(params: BoomParams, store: &mut Store) -> Result<Running<N>, String> {
        let simulation = BoomSimulation::<N>::of_sections(params)?;
        let slots = Slots::new(store)?;
        write_calculated(store, &simulation);
        let outputs = simulation.outputs();
        slots.write_outputs(store, &outputs);
        Ok(Running {
            simulation,
            slots,
            outputs,
        })
    }
}

impl<const N: usize> Run for Running<N> {
    fn step(&mut self, store: &mut Store, time: f64, step: f64) -> Result<(), String> {
        let inputs = self.slots.read_inputs(store)?;
        self.simulation.step(time, step, &inputs)?;
        self.simulation.write_outputs(&mut self.outputs);
        self.slots.write_outputs(store, &self.outputs);
        Ok(())
    }

    fn take_warnings(&mut self) -> Vec<String> {
        self.simulation.take_warnings()
    }

    fn boxed(&self) -> Box<dyn Run> {
        Box::new(self.clone())
    }
}

/// The run of the parameters in `store`, for as many sections as they have.
fn start(store: &mut Store) -> Result<Box<dyn Run>, String> {
    let params = BoomParams::from_parameters(store)?;
    // the structure box is boomsim study's; the FMU refuses one its boom cannot be in
    uncertain::check_parameters(&params, store)?;
    model_params::for_sections!(params.sections(),
        N => Ok(Box::new(Running::<N>::start(params, store)?)),
        n => Err(format!("a boom of {n} sections: the Boom FMU runs 3 to 7")))
}

impl Model for BoomModel {
    fmu_export::generated_descriptions!();

    fn new(_context: &Context) -> Result<Self, String> {
        Ok(BoomModel::default())
    }

    fn initialize(&mut self, store: &mut Store, _experiment: &Experiment) -> Result<(), String> {
        // inputs are checked when they are used, at the first step: during initialisation a
        // master may set them one at a time, so they can be inconsistent in between
        self.running = Some(start(store)?);
        Ok(())
    }

    fn do_step(&mut self, store: &mut Store, time: f64, step: f64) -> Result<(), String> {
        self.running
            .as_mut()
            .ok_or_else(|| "model is not initialised".to_string())?
            .step(store, time, step)
    }

    fn take_warnings(&mut self) -> Vec<String> {
        self.running
            .as_mut()
            .map(|r| r.take_warnings())
            .unwrap_or_default()
    }
}
