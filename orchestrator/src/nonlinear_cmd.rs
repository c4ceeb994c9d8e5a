//! `boomsim nonlinear`: the nonlinear reference chain ([`boom_model::nonlinear`]) driven by a
//! force table, beside its linearisation, for the Boom and PipelineForce parameters of a
//! system (the same settings a co-simulation would give the two FMUs).
//!
//! The table is the PipelineForce format with one run: `time,F2..F{N+1}` (N) for a boom of N
//! sections (3 to 7; the shipped six: `F2..F7`), the magnitude at joint j held from its
//! row's time to the next. The directions are those the PipelineForce
//! model applies at the Boom's pose (force_model 0: the section axes; 1: the elbows'
//! bisectors), and they turn with the sections in the nonlinear chain. The output CSV has,
//! at every row time, θ of rods 2..N+1 (deg) and the tip's vertical displacement (m) of the
//! nonlinear chain and of its linearisation (the same Runge–Kutta integrator), written
//! atomically.

use crate::error::{Error, Result};
use boom_model::kinematics::Chain;
use boom_model::nonlinear::{Dynamics, ForceHistory, NonlinearChain};
use boom_model::params::BoomParams;
use cosim::fmu_cache::FmuCache;
use cosim::system::open_system;
use pipeline_force_model::forces::bend_forces_of;
use pipeline_force_model::params::PipelineParams;
use pipeline_force_model::table::ForceTable;
use std::path::{Path, PathBuf};

/// The command's arguments.
#[derive(Debug, Clone, clap::Args)]
pub struct NonlinearArgs {
    /// The system whose `boom` and `pf` parameters apply (default: the shipped one).
    pub system: Option<PathBuf>,
    /// A boom file (docs/boom-file.md): that truck's packaged system instead of SYSTEM.
    #[arg(long)]
    pub boom: Option<PathBuf>,
    /// The force table (PipelineForce format, one run: time,F2..F{N+1} in N for N sections).
    #[arg(long)]
    pub force_table: PathBuf,
    /// Parameter setting component.variable=value (repeatable).
    #[arg(long = "param")]
    pub params: Vec<String>,
    /// A parameter set of the system or a .ssv file (repeatable).
    #[arg(long = "param-set")]
    pub param_sets: Vec<String>,
    /// Largest Runge–Kutta sub-step (s).
    #[arg(long, default_value_t = 1e-3)]
    pub max_step: f64,
    /// Result CSV.
    #[arg(long)]
    pub out: PathBuf,
}

/// Reads a one-run force table of a boom of `N` sections (the PipelineForce format, read by
/// its own parser): times (s) and magnitudes F2..F{N+1} (N).
pub fn read_table<const N: usize>(path: &Path) -> Result<(Vec<f64>, Vec<[f64; N]>)> {
    let table = ForceTable::<N>::load_of(path, 0.0, false).map_err(Error::Input)?;
    if table.runs() != 1 {
        return Err(Error::Input(format!(
            "{}: {} runs: the nonlinear chain takes one force history",
            path.display(),
            table.runs()
        )));
    }
    let (times, forces) = table.run(0);
    if times.len() < 2 {
        return Err(Error::Input(format!(
            "{}: at least two rows are needed",
            path.display()
        )));
    }
    Ok((times.to_vec(), forces.to_vec()))
}

/// The CSV's headers and rows: θ of rods 2..N+1 (deg) and the tip (m), nonlinear then
/// linearised.
type Compared = (Vec<String>, Vec<(f64, Vec<f64>)>);

/// The nonlinear chain and its linearisation of a boom of `N` sections under the table.
fn compare<const N: usize>(
    boom: &BoomParams,
    pf: &PipelineParams,
    args: &NonlinearArgs,
) -> Result<Compared> {
    let chain = NonlinearChain::<N>::of_sections(boom).map_err(Error::Model)?;
    let (times, magnitudes) = read_table::<N>(&args.force_table)?;
    let elevation = Chain::<N>::of_sections(&boom.length, &boom.pose).section_angles();
    let directions = bend_forces_of::<N>(pf, None, &elevation, times[0]).direction;
    let history = ForceHistory {
        times: times.clone(),
        magnitudes,
        directions,
    };
    let nl = chain
        .simulate(&history, Dynamics::Nonlinear, args.max_step)
        .map_err(Error::Model)?;
    let lin = chain
        .simulate(&history, Dynamics::Linearised, args.max_step)
        .map_err(Error::Model)?;
    let rods = 2..=N + 1;
    let mut headers: Vec<String> = rods
        .clone()
        .map(|i| format!("theta_nonlinear[{i}]"))
        .collect();
    headers.extend(rods.map(|i| format!("theta_linear[{i}]")));
    headers.push("tip_nonlinear".into());
    headers.push("tip_linear".into());
    let rows = times
        .iter()
        .zip(nl.iter().zip(&lin))
        .map(|(t, (a, b))| {
            let mut r: Vec<f64> = a.iter().map(|x| x.to_degrees()).collect();
            r.extend(b.iter().map(|x| x.to_degrees()));
            r.push(chain.tip_vertical(a));
            r.push(chain.tip_vertical(b));
            (*t, r)
        })
        .collect();
    Ok((headers, rows))
}

/// Runs the command.
pub fn execute(args: &NonlinearArgs) -> Result<()> {
    let (system, _truck) =
        crate::package_cmd::system_of(args.system.clone(), args.boom.as_deref())?;
    let opened = open_system(&system)?;
    let spec = &opened.spec;
    let overrides = cosim::system::overrides(&opened, &args.param_sets, &args.params)?;
    let mut cache = FmuCache::default();
    cache.preload(spec)?;
    let boom = crate::worst_case::boom_params(spec, &cache, &overrides)?;
    let pf = crate::worst_case::pf_params(spec, &cache, &overrides)?;
    if pf.pipe.length.len() != boom.sections() {
        return Err(Error::Input(format!(
            "{}: the boom has {} sections (m[1..{}]) and the pipeline {} (l[2..{}]): the chain takes the forces of the boom's own bends",
            system.display(),
            boom.sections(),
            boom.sections() + 1,
            pf.pipe.length.len(),
            pf.pipe.length.len() + 1
        )));
    }
    let (headers, rows) = model_params::for_sections!(boom.sections(),
        N => compare::<N>(&boom, &pf, args)?,
        n => return Err(crate::at_pose::no_such_boom(n)));
    Ok(cosim::output::write_atomically(
        &args.out,
        cosim::output::csv(&headers, &rows).as_bytes(),
    )?)
}
