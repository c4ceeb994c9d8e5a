//! The FMI adapter: parameters and section angles from the value store, the force
//! interval, its sample and the diagnostics back into it.
//!
//! At every communication point t (including the start) the outputs are those at t for the
//! pose held over the step: the bend geometry from `section_angle`, the pump pulsation at
//! t, the force interval (physics box or force table) and F_sample = F_mid + F_rad u(t).

use crate::variables::vr;
use fmu_export::{Context, Experiment, Model, Store};
use pipeline_force_model::forces::bend_forces_of;
use pipeline_force_model::params::PipelineParams;
use pipeline_force_model::sample::Sample;
use pipeline_force_model::table::{resolve, ForceTable};
use std::sync::Arc;

/// Sample horizon when neither `sample_horizon` nor a stop time is given (s).
const DEFAULT_HORIZON: f64 = 60.0;

/// A running instance after initialisation, for a boom of `N` sections (N bends; every
/// per-bend array's element b at its first element's value reference plus b, in every
/// section count's description).
#[derive(Debug, Clone)]
struct Running<const N: usize> {
    params: PipelineParams,
    table: Option<Arc<ForceTable<N>>>,
    sample: Option<Sample<N>>,
    /// The seed the sample was made with (0: the zero realisation).
    seed: u64,
    /// Stop time of the experiment, if defined (for the horizon of a branched sample).
    stop_time: Option<f64>,
}

/// The PipelineForce model behind the FMU. One binary serves booms of 3 to 7 sections: the
/// instance's model description (its guid) says which.
#[derive(Debug)]
pub struct PipelineForceModel {
    resource_location: Option<String>,
    running: Option<Box<dyn Run>>,
}

impl Clone for PipelineForceModel {
    fn clone(&self) -> PipelineForceModel {
        PipelineForceModel {
            resource_location: self.resource_location.clone(),
            running: self.running.as_ref().map(|r| r.boxed()),
        }
    }
}

/// An initialised instance of any number of sections, behind one interface.
trait Run: std::fmt::Debug + Send {
    /// Advances to `time + step` and writes the outputs there.
    fn step(&mut self, store: &mut Store, time: f64, step: f64) -> Result<(), String>;
    /// A copy (FMU states).
    fn boxed(&self) -> Box<dyn Run>;
}

impl<const N: usize> Running<N> {
    fn write_outputs(&mut self, store: &mut Store, t: f64) {
        let elevation: Vec<f64> = (0..=N as u32)
            .map(|k| store.real(vr::SECTION_ANGLE[0] + k).to_radians())
            .collect();
        let f = bend_forces_of::<N>(&self.params, self.table.as_deref(), &elevation, t);
        let (u, norm) = match &mut self.sample {
            Some(s) => (s.value(t), s.record(t)),
            None => ([0.0; N], 0.0),
        };
        for b in 0..N {
            let at = |first: u32| first + b as u32;
            let [dx, dz] = f.direction[b];
            store.set_real(at(vr::F_MID[0]), f.mid[b]);
            store.set_real(at(vr::F_RAD[0]), f.radius[b]);
            store.set_real(at(vr::DIR_X[0]), dx);
            store.set_real(at(vr::DIR_Z[0]), dz);
            store.set_real(at(vr::F_SAMPLE[0]), f.mid[b] + f.radius[b] * u[b]);
            store.set_real(at(vr::FX_MID[0]), f.mid[b] * dx);
            store.set_real(at(vr::FZ_MID[0]), f.mid[b] * dz);
            store.set_real(at(vr::BEND_ANGLE[0]), f.geometry.angle[b].to_degrees());
            store.set_real(at(vr::PRESSURE_MID[0]), f.pressure[b] / 1e6);
        }
        let s = self.params.pump.nominal().at(t);
        let ub = &self.params.uncertain;
        store.set_real(
            vr::P_OUTLET_MID,
            s.pressure * ub.outlet_pressure.mid() / 1e6,
        );
        store.set_real(vr::FLOW_MID, s.flow * ub.flow.mid() * 3600.0);
        store.set_real(vr::SAMPLE_NORM, norm);
        store.set_real(vr::ACCEL_MID, f.acceleration);
    }
}

impl<const N: usize> Running<N> {
    /// The run of the checked parameters `params` (the resource folder `resource_location`
    /// for a force table's relative path) from the experiment's start, its first outputs
    /// written.
    fn start(
        params: PipelineParams,
        store: &mut Store,
        experiment: &Experiment,
        resource_location: Option<&str>,
    ) -> Result<Running<N>, String> {
        let table = if params.force_table.is_empty() {
            None
        } else {
            let path = resolve(&params.force_table, resource_location);
            Some(Arc::new(ForceTable::load_of(
                &path,
                params.table_rel_radius,
                params.table_periodic,
            )?))
        };
        let start = experiment.start_time;
        let horizon = if params.sample_horizon > 0.0 {
            params.sample_horizon
        } else {
            match experiment.stop_time {
                Some(stop) if stop > start => stop - start,
                _ => DEFAULT_HORIZON,
            }
        };
        let sample = params.sample_enabled.then(|| {
            if params.sample_seed == 0 {
                Sample::zeroed(params.corr_time, params.corr_cross, start)
            } else {
                Sample::seeded(
                    params.sample_seed,
                    params.corr_time,
                    params.corr_cross,
                    start,
                    horizon,
                    params.sample_modes,
                )
            }
        });
        let seed = params.sample_seed;
        let mut running = Running {
            params,
            table,
            sample,
            seed,
            stop_time: experiment.stop_time,
        };
        running.write_outputs(store, start);
        Ok(running)
    }
}

impl<const N: usize> Run for Running<N> {
    fn step(&mut self, store: &mut Store, time: f64, step: f64) -> Result<(), String> {
        let seed = store.integer(vr::SAMPLE_SEED) as u32 as u64;
        if seed != self.seed {
            if let Some(sample) = &mut self.sample {
                let p = &self.params;
                // the same order as at initialisation: sample_horizon, else the time left
                let horizon = if p.sample_horizon > 0.0 {
                    p.sample_horizon
                } else {
                    match self.stop_time {
                        Some(stop) if stop > time => stop - time,
                        _ => DEFAULT_HORIZON,
                    }
                };
                sample
                    .branch(seed, time, horizon, p.sample_modes)
                    .map_err(|e| format!("sample_seed = {seed}: {e}"))?;
            }
            self.seed = seed;
        }
        self.write_outputs(store, time + step);
        Ok(())
    }
    fn boxed(&self) -> Box<dyn Run> {
        Box::new(self.clone())
    }
}

/// The run of the parameters in `store`, for as many sections as they have.
fn start(
    store: &mut Store,
    experiment: &Experiment,
    resource_location: Option<&str>,
) -> Result<Box<dyn Run>, String> {
    let params = PipelineParams::from_parameters(store)?;
    model_params::for_sections!(params.pipe.length.len(),
        N => Ok(Box::new(Running::<N>::start(params, store, experiment, resource_location)?)),
        n => Err(format!("a pipe of {n} sections: the PipelineForce FMU runs 3 to 7")))
}

impl Model for PipelineForceModel {
    fmu_export::generated_descriptions!();

    fn new(context: &Context) -> Result<Self, String> {
        Ok(PipelineForceModel {
            resource_location: context.resource_location.clone(),
            running: None,
        })
    }

    fn initialize(&mut self, store: &mut Store, experiment: &Experiment) -> Result<(), String> {
        self.running = Some(start(store, experiment, self.resource_location.as_deref())?);
        Ok(())
    }

    fn do_step(&mut self, store: &mut Store, time: f64, step: f64) -> Result<(), String> {
        self.running
            .as_mut()
            .ok_or("model is not initialised")?
            .step(store, time, step)
    }
}
