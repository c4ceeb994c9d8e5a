//! The FMI adapter: parameters and section angles from the value store, the force
//! interval, its sample and the diagnostics back into it.
//!
//! At every communication point t (including the start) the outputs are those at t for the
//! pose held over the step: the bend geometry from `section_angle`, the pump pulsation at
//! t, the force interval (physics box or force table) and F_sample = F_mid + F_rad u(t).

use crate::variables::{vr, GUID, MODEL_IDENTIFIER, VARIABLES};
use fmu_export::{Context, Experiment, Model, Store, VariableInfo};
use pipeline_force_model::bends::BENDS;
use pipeline_force_model::forces::bend_forces;
use pipeline_force_model::params::PipelineParams;
use pipeline_force_model::sample::Sample;
use pipeline_force_model::table::{resolve, ForceTable};
use std::sync::Arc;

/// Sample horizon when neither `sample_horizon` nor a stop time is given (s).
const DEFAULT_HORIZON: f64 = 60.0;

/// A running instance after initialisation.
#[derive(Debug, Clone)]
struct Running {
    params: PipelineParams,
    table: Option<Arc<ForceTable>>,
    sample: Option<Sample>,
    /// The seed the sample was made with (0: the zero realisation).
    seed: u64,
    /// Stop time of the experiment, if defined (for the horizon of a branched sample).
    stop_time: Option<f64>,
}

/// The PipelineForce model behind the FMU.
#[derive(Debug, Clone)]
pub struct PipelineForceModel {
    resource_location: Option<String>,
    running: Option<Running>,
}

impl Running {
    fn write_outputs(&mut self, store: &mut Store, t: f64) {
        let elevation: [f64; 7] = vr::SECTION_ANGLE.map(|r| store.real(r).to_radians());
        let f = bend_forces(&self.params, self.table.as_deref(), &elevation, t);
        let (u, norm) = match &mut self.sample {
            Some(s) => (s.value(t), s.record(t)),
            None => ([0.0; BENDS], 0.0),
        };
        for b in 0..BENDS {
            let [dx, dz] = f.direction[b];
            store.set_real(vr::F_MID[b], f.mid[b]);
            store.set_real(vr::F_RAD[b], f.radius[b]);
            store.set_real(vr::DIR_X[b], dx);
            store.set_real(vr::DIR_Z[b], dz);
            store.set_real(vr::F_SAMPLE[b], f.mid[b] + f.radius[b] * u[b]);
            store.set_real(vr::FX_MID[b], f.mid[b] * dx);
            store.set_real(vr::FZ_MID[b], f.mid[b] * dz);
            store.set_real(vr::BEND_ANGLE[b], f.geometry.angle[b].to_degrees());
            store.set_real(vr::PRESSURE_MID[b], f.pressure[b] / 1e6);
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

impl Model for PipelineForceModel {
    const MODEL_IDENTIFIER: &'static str = MODEL_IDENTIFIER;
    const GUID: &'static str = GUID;

    fn variables() -> &'static [VariableInfo] {
        VARIABLES
    }

    fn new(context: &Context) -> Result<Self, String> {
        Ok(PipelineForceModel {
            resource_location: context.resource_location.clone(),
            running: None,
        })
    }

    fn initialize(&mut self, store: &mut Store, experiment: &Experiment) -> Result<(), String> {
        let params = PipelineParams::from_parameters(store)?;
        let table = if params.force_table.is_empty() {
            None
        } else {
            let path = resolve(&params.force_table, self.resource_location.as_deref());
            Some(Arc::new(ForceTable::load(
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
                Sample::zero(params.corr_time, params.corr_cross, start)
            } else {
                Sample::new(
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
        self.running = Some(running);
        Ok(())
    }

    fn do_step(&mut self, store: &mut Store, time: f64, step: f64) -> Result<(), String> {
        let running = self.running.as_mut().ok_or("model is not initialised")?;
        let seed = store.integer(vr::SAMPLE_SEED) as u32 as u64;
        if seed != running.seed {
            if let Some(sample) = &mut running.sample {
                let p = &running.params;
                // the same order as at initialisation: sample_horizon, else the time left
                let horizon = if p.sample_horizon > 0.0 {
                    p.sample_horizon
                } else {
                    match running.stop_time {
                        Some(stop) if stop > time => stop - time,
                        _ => DEFAULT_HORIZON,
                    }
                };
                sample
                    .branch(seed, time, horizon, p.sample_modes)
                    .map_err(|e| format!("sample_seed = {seed}: {e}"))?;
            }
            running.seed = seed;
        }
        running.write_outputs(store, time + step);
        Ok(())
    }
}
