//! One component of a system run alone, its inputs replayed from recorded values: at every
//! communication point the inputs are set to the recorded row (held over the step, as a
//! co-simulation master holds them), then the component steps. Used to drive an FMU with a
//! constructed input history (e.g. a worst case) exactly as it was driven in a system run.

use crate::error::{Error, Result};
use crate::master::{Algorithm, FmuCache, Simulation};
use crate::series::Series;
use crate::ssp::SystemSpec;

/// Runs `component` of `spec` (with its parameter bindings and those `overrides` that name
/// it) alone over the
/// time grid of `inputs`, whose columns are the component's Real input names and whose row
/// k holds the values set at `inputs.times[k]`; records the `outputs` (variable names) at
/// every grid time. The grid must start at the run's start time.
pub fn replay(
    spec: &SystemSpec,
    cache: &FmuCache,
    component: &str,
    overrides: &[(String, String, String)],
    inputs: &Series,
    outputs: &[String],
) -> Result<Series> {
    let c = spec.component(component)?;
    let alone = SystemSpec {
        components: vec![c.clone()],
        connections: vec![],
        ..spec.clone()
    };
    let own: Vec<(String, String, String)> = overrides
        .iter()
        .filter(|(c, _, _)| c == component)
        .cloned()
        .collect();
    let mut sim = Simulation::from_loaded(&alone, cache, &own)?;
    let md = &sim.components[0].instance.fmu().md;
    let input_vrs = inputs
        .headers
        .iter()
        .map(|name| match md.variable(name) {
            Some(v) if v.causality == "input" => Ok(v.vr),
            _ => Err(Error::System(format!(
                "replay: {component} has no Real input {name:?}"
            ))),
        })
        .collect::<Result<Vec<u32>>>()?;
    let names: Vec<String> = outputs.iter().map(|o| format!("{component}.{o}")).collect();
    let plan = sim.plan_for(&names)?;
    let (Some(&start), Some(&stop)) = (inputs.times.first(), inputs.times.last()) else {
        return Err(Error::System("replay: no input rows".into()));
    };
    let mut out = Series::new(outputs.to_vec());
    sim.initialize(start, Some(stop))?;
    out.record(start, &mut sim, &plan)?;
    for k in 0..inputs.times.len() - 1 {
        let (t, h) = (inputs.times[k], inputs.times[k + 1] - inputs.times[k]);
        sim.components[0]
            .instance
            .set_real(&input_vrs, &inputs.rows[k])?;
        // one component and no connections: the master's step is its fmi2DoStep
        if let Some(end) = sim.step(t, h, Algorithm::Jacobi)? {
            return Err(end.into_error("the replay"));
        }
        out.record(t + h, &mut sim, &plan)?;
    }
    sim.terminate()?;
    Ok(out)
}
