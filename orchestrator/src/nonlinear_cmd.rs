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
use crate::master::{component_settings, FmuCache};
use crate::system::{open_system, parameter_set};
use boom_model::nonlinear::{Dynamics, ForceHistory, NonlinearChain};
use boom_model::BENDS;
use model_params::Named;
use pipeline_force_model::params::PipelineParams;
use std::path::{Path, PathBuf};

/// The command's arguments.
#[derive(Debug, Clone, clap::Args)]
pub struct NonlinearArgs {
    /// The system whose `boom` and `pf` parameters apply (default: the shipped one).
    pub system: Option<PathBuf>,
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

/// Reads a one-run force table: times and magnitudes F2..F7 (N).
pub fn read_table(path: &Path) -> Result<(Vec<f64>, Vec<[f64; BENDS]>)> {
    let csv = crate::csvtext::CsvText::read(path)?;
    let hint = "the PipelineForce table format: time,F2..F7";
    let time = csv.column("time", hint)?;
    let forces: Vec<usize> = (2..=7)
        .map(|j| csv.column(&format!("F{j}"), hint))
        .collect::<Result<_>>()?;
    let run = csv.optional_column("run");
    let (mut times, mut rows) = (Vec::new(), Vec::new());
    let mut first_run: Option<&str> = None;
    for (line, cells) in csv.rows() {
        if let Some(r) = run {
            let id = cells.get(r).map(String::as_str).unwrap_or("");
            match first_run {
                None => first_run = Some(id),
                Some(f) if f != id => {
                    return Err(csv.error(
                        *line,
                        &format!(
                            "a second run ({id}): the nonlinear chain takes one force history"
                        ),
                    ))
                }
                _ => {}
            }
        }
        let t = csv.number(*line, cells, time)?;
        if times.last().is_some_and(|&p| !(t > p)) {
            return Err(csv.error(*line, &format!("time {t} does not increase")));
        }
        times.push(t);
        let mut f = [0.0; BENDS];
        for (b, &c) in forces.iter().enumerate() {
            f[b] = csv.number(*line, cells, c)?;
        }
        rows.push(f);
    }
    if times.len() < 2 {
        return Err(csv.file_error("at least two rows are needed"));
    }
    Ok((times, rows))
}

/// Runs the command.
pub fn execute(args: &NonlinearArgs) -> Result<()> {
    let system = args
        .system
        .clone()
        .unwrap_or_else(crate::study_cmd::default_system);
    let opened = open_system(&system)?;
    let spec = &opened.spec;
    let mut overrides = Vec::new();
    for set in &args.param_sets {
        overrides.extend(parameter_set(&opened, set)?);
    }
    for p in &args.params {
        overrides.push(crate::master::parse_setting(p)?);
    }
    let mut cache = FmuCache::default();
    cache.preload(spec)?;
    let boom = crate::worst_case::boom_params(spec, &cache, &overrides)?;
    let pf = PipelineParams::from_parameters(&Named(component_settings(
        spec, &cache, "pf", &overrides,
    )?))
    .map_err(|e| Error::System(format!("pf: {e}")))?;
    let chain = NonlinearChain::new(&boom).map_err(Error::System)?;
    let (times, magnitudes) = read_table(&args.force_table)?;
    // section elevations: ψ_1 = 90° (the turret), then those of sections 2..7
    let sections = boom_model::kinematics::Chain::new(&boom.length, &boom.pose).elevation;
    let elevation: [f64; 7] = std::array::from_fn(|i| {
        if i == 0 {
            std::f64::consts::FRAC_PI_2
        } else {
            sections[i - 1]
        }
    });
    let directions =
        pipeline_force_model::forces::bend_forces(&pf, None, &elevation, times[0]).direction;
    let history = ForceHistory {
        times: times.clone(),
        magnitudes,
        directions,
    };
    let nl = chain
        .simulate(&history, Dynamics::Nonlinear, args.max_step)
        .map_err(Error::System)?;
    let lin = chain
        .simulate(&history, Dynamics::Linearised, args.max_step)
        .map_err(Error::System)?;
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
    crate::output::write_atomically(&args.out, crate::output::csv(&headers, &rows).as_bytes())
}
