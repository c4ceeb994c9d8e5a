//! `boomsim nonlinear`: the nonlinear reference chain ([`boom_model::nonlinear`]) driven by a
//! force table, beside its linearisation, for the Boom and PipelineForce parameters of a
//! system (the same settings a co-simulation would give the two FMUs).
//!
//! The table is the PipelineForce format with one run: `time,F2..F7` (N), the magnitude at
//! joint j held from its row's time to the next. The directions are those the PipelineForce
//! model applies at the Boom's pose (force_model 0: the section axes; 1: the elbows'
//! bisectors), and they turn with the sections in the nonlinear chain. The output CSV has,
//! at every row time, θ of rods 2..7 (deg) and the tip's vertical displacement (m) of the
//! nonlinear chain and of its linearisation (the same Runge–Kutta integrator), written
//! atomically.

use crate::error::{Error, Result};
use boom_model::nonlinear::{Dynamics, ForceHistory, NonlinearChain};
use boom_model::BENDS;
use cosim::fmu_cache::FmuCache;
use cosim::system::open_system;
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
    /// The force table (PipelineForce format, one run: time,F2..F7 in N).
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

/// Reads a one-run force table (the PipelineForce format, read by its own parser): times
/// (s) and magnitudes F2..F7 (N).
pub fn read_table(path: &Path) -> Result<(Vec<f64>, Vec<[f64; BENDS]>)> {
    let table = ForceTable::load(path, 0.0, false).map_err(Error::Input)?;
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

/// Runs the command.
pub fn execute(args: &NonlinearArgs) -> Result<()> {
    let (system, _truck) = crate::package_cmd::six_section_system_of(
        args.system.clone(),
        args.boom.as_deref(),
        "nonlinear",
    )?;
    let opened = open_system(&system)?;
    let spec = &opened.spec;
    let overrides = cosim::system::overrides(&opened, &args.param_sets, &args.params)?;
    let mut cache = FmuCache::default();
    cache.preload(spec)?;
    let boom = crate::worst_case::boom_params(spec, &cache, &overrides)?;
    let pf = crate::worst_case::pf_params(spec, &cache, &overrides)?;
    let chain = NonlinearChain::new(&boom).map_err(Error::Model)?;
    let (times, magnitudes) = read_table(&args.force_table)?;
    let elevation =
        boom_model::kinematics::Chain::new(&boom.length, &boom.pose).section_angles_of_six();
    let directions =
        pipeline_force_model::forces::bend_forces(&pf, None, &elevation, times[0]).direction;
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
    let mut headers: Vec<String> = (2..=7).map(|i| format!("theta_nonlinear[{i}]")).collect();
    headers.extend((2..=7).map(|i| format!("theta_linear[{i}]")));
    headers.push("tip_nonlinear".into());
    headers.push("tip_linear".into());
    let rows: Vec<(f64, Vec<f64>)> = times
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
    Ok(cosim::output::write_atomically(
        &args.out,
        cosim::output::csv(&headers, &rows).as_bytes(),
    )?)
}
