//! One component of a system run alone, its inputs replayed from recorded values: at every
//! communication point the inputs are set to the recorded row (held over the step, as a
//! co-simulation master holds them), then the component steps. Used to drive an FMU with a
//! constructed input history (e.g. a worst case) exactly as it was driven in a system run.

use crate::error::{Error, Result};
use crate::fmu_cache::FmuCache;
use crate::master::{Algorithm, Component, Simulation};
use crate::port::Port;
use crate::series::Series;
use crate::settings::Setting;
use crate::ssp::SystemSpec;
use crate::values::Values;
use std::ops::Range;

/// Runs `component` of `spec` (with its parameter bindings and those `overrides` that name
/// it) alone over the
/// time grid of `inputs`, whose columns are the component's Float64 (2.0: Real) inputs or
/// input elements (`u[2]` of an FMI 3.0 array `u`) and whose row k holds the values set at
/// `inputs.times[k]`; records the `outputs` (variable names) at
/// every grid time. The grid must start at the run's start time.
pub fn replay(
    spec: &SystemSpec,
    cache: &FmuCache,
    component: &str,
    overrides: &[Setting],
    inputs: &Series,
    outputs: &[String],
) -> Result<Series> {
    let grid = Grid {
        headers: &inputs.headers,
        times: &|k| inputs.times[k],
        points: inputs.times.len(),
    };
    replay_streamed(
        spec,
        cache,
        component,
        overrides,
        &grid,
        &mut |k, row| row.extend_from_slice(&inputs.rows[k]),
        outputs,
        &|_| true,
    )
}

/// A replay's grid: the input columns and the communication points t_k = `times(k)`,
/// k = 0..points − 1 (the first the run's start, the last its end).
pub struct Grid<'a> {
    /// The input columns, as in [`replay`].
    pub headers: &'a [String],
    /// The time (s) of point k.
    pub times: &'a dyn Fn(usize) -> f64,
    /// The number of points.
    pub points: usize,
}

/// As [`replay`], the inputs made as the run goes: `fill(k, row)` appends the values of the
/// grid's columns set at point k (the last point is the end of the run: its values are not
/// used); records the `outputs` at the points where `keep(k)` holds. For long runs whose
/// inputs need not be held in memory.
#[allow(clippy::too_many_arguments)]
pub fn replay_streamed(
    spec: &SystemSpec,
    cache: &FmuCache,
    component: &str,
    overrides: &[Setting],
    grid: &Grid,
    fill: &mut dyn FnMut(usize, &mut Vec<f64>),
    outputs: &[String],
    keep: &dyn Fn(usize) -> bool,
) -> Result<Series> {
    if grid.points == 0 {
        return Err(Error::Replay("replay: no input rows".into()));
    }
    let c = spec.component(component)?;
    let alone = SystemSpec {
        components: vec![c.clone()],
        connections: vec![],
        ..spec.clone()
    };
    let own: Vec<Setting> = overrides
        .iter()
        .filter(|s| s.component == component)
        .cloned()
        .collect();
    let mut sim = Simulation::from_loaded(&alone, cache, &own)?;
    let inputs_of = resolve_inputs(&sim.components[0], component, grid.headers)?;
    let names: Vec<String> = outputs.iter().map(|o| format!("{component}.{o}")).collect();
    let plan = sim.plan_for(&names)?;
    let (start, stop) = ((grid.times)(0), (grid.times)(grid.points - 1));
    let mut out = Series::new(outputs.to_vec());
    sim.initialize(start, Some(stop))?;
    if keep(0) {
        out.record(start, &mut sim, &plan)?;
    }
    let mut row = Vec::with_capacity(grid.headers.len());
    for k in 0..grid.points - 1 {
        let (t, next) = ((grid.times)(k), (grid.times)(k + 1));
        row.clear();
        fill(k, &mut row);
        if row.len() != grid.headers.len() {
            return Err(Error::Replay(format!(
                "replay: {} input values at point {k}, {} columns",
                row.len(),
                grid.headers.len()
            )));
        }
        for (port, columns) in &inputs_of {
            let values = Values::Float64(row[columns.clone()].to_vec());
            sim.set(0, port, &values)?;
        }
        // one component and no connections: the master's step is its fmi2DoStep
        if let Some(end) = sim.step(t, next - t, Algorithm::Jacobi)? {
            return Err(end.into_error("the replay"));
        }
        if keep(k + 1) {
            out.record(next, &mut sim, &plan)?;
        }
    }
    sim.terminate()?;
    Ok(out)
}

/// The input port of every column of `headers`, with the columns it takes: the elements of
/// an array that follow one another in order, all of them, become the whole array (written
/// in one call), any other column its own port. Anything but a Float64 input is an error
/// naming it.
fn resolve_inputs(
    c: &Component,
    component: &str,
    headers: &[String],
) -> Result<Vec<(Port, Range<usize>)>> {
    let mut out: Vec<(Port, Range<usize>)> = Vec::new();
    let mut k = 0;
    while k < headers.len() {
        let port = c
            .port(&headers[k])
            .ok()
            .filter(|p| {
                p.variable.causality == "input"
                    && p.variable.var_type == fmi_description::VarType::Float64
            })
            .ok_or_else(|| {
                Error::Replay(format!(
                    "replay: {component} has no Real input {:?}",
                    headers[k]
                ))
            })?;
        let n = port.count();
        let whole = port.element == Some(0)
            && k + n <= headers.len()
            && (1..n).all(|i| {
                c.port(&headers[k + i])
                    .is_ok_and(|q| q.variable.vr == port.variable.vr && q.element == Some(i))
            });
        if whole {
            out.push((
                Port {
                    element: None,
                    ..port
                },
                k..k + n,
            ));
            k += n;
        } else {
            out.push((port, k..k + 1));
            k += 1;
        }
    }
    Ok(out)
}
