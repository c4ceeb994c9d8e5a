//! `boomsim run`, `info` and `check`: any system or FMU through the cosim engine.

use crate::error::{file_error, Error, Result};
use clap::ValueEnum;
use cosim::archive::entry_text;
use cosim::fmu::Fmu;
use cosim::master::{self, Algorithm, RunOptions, Simulation};
use cosim::recording::CsvRecorder;
use cosim::system::{open_system, overrides as system_overrides};
use fmi_description::{FmiVersion, ModelDescription};
use std::path::{Path, PathBuf};

/// The master's stepping scheme on the command line.
#[derive(Clone, Copy, ValueEnum)]
pub enum AlgorithmArg {
    /// All components step from the values exchanged at the same point.
    Jacobi,
    /// Components step in the order of the connection graph.
    GaussSeidel,
}

/// `boomsim run`'s arguments.
#[derive(clap::Args)]
pub struct RunArgs {
    /// The system (or --boom).
    #[arg(required_unless_present = "boom")]
    pub system: Option<PathBuf>,
    /// A boom file (docs/boom-file.md): that truck's packaged system instead of SYSTEM.
    #[arg(long)]
    pub boom: Option<PathBuf>,
    /// Stop time (s); default: the DefaultExperiment.
    #[arg(long, allow_negative_numbers = true)]
    pub stop_time: Option<f64>,
    /// Start time (s); default: the DefaultExperiment or 0.
    #[arg(long, allow_negative_numbers = true)]
    pub start_time: Option<f64>,
    /// Communication step (s); default: the SSD's OSP base step or a single FMU's stepSize.
    #[arg(long, allow_negative_numbers = true)]
    pub step: Option<f64>,
    /// Master algorithm.
    #[arg(long, value_enum, default_value = "jacobi")]
    pub algorithm: AlgorithmArg,
    /// Parameter setting component.variable=value (repeatable; wins over --param-set).
    #[arg(long = "param")]
    pub params: Vec<String>,
    /// A parameter set: the name of one the system ships (e.g. paper-literal) or a .ssv
    /// file with component.variable names (repeatable, applied in order).
    #[arg(long = "param-set")]
    pub param_sets: Vec<String>,
    /// Comma-separated component.variable list to record (default: every output); a whole
    /// FMI 3.0 array gives a column per element, an element is `name[i]` or `name[i,j]`
    /// (1-based; the comma inside brackets does not separate).
    #[arg(long)]
    pub output: Vec<String>,
    /// Result CSV (written atomically).
    #[arg(long)]
    pub out: PathBuf,
}

/// `boomsim run`: the system run on its grid, the outputs written as CSV (atomically).
pub fn run(args: RunArgs) -> Result<()> {
    let RunArgs {
        system,
        boom,
        stop_time,
        start_time,
        step,
        algorithm,
        params,
        param_sets,
        output,
        out,
    } = args;
    let output: Vec<String> = output
        .iter()
        .flat_map(|o| cosim::settings::split_names(o))
        .collect();
    let (system, _truck) = crate::package_cmd::system_of(system, boom.as_deref())?;
    let opened = open_system(&system)?;
    let spec = &opened.spec;
    let overrides = system_overrides(&opened, &param_sets, &params)?;
    let mut cache = cosim::fmu_cache::FmuCache::default();
    let mut sim = Simulation::new(spec, &mut cache, &overrides)?;
    let Some(step) = step.or(spec.step) else {
        return Err(Error::Input(
            "--step is required: the system defines no communication step".into(),
        ));
    };
    let start = start_time.or(spec.start_time).unwrap_or(0.0);
    let Some(stop) = stop_time.or(spec.stop_time) else {
        return Err(Error::Input(
            "--stop-time is required: the system defines no stop time".into(),
        ));
    };
    cosim::settings::check_times(start, stop, step)?;
    let probes = if output.is_empty() {
        sim.all_outputs()
    } else {
        sim.probes(&output)?
    };
    let opts = RunOptions {
        start,
        stop,
        step,
        algorithm: match algorithm {
            AlgorithmArg::Jacobi => Algorithm::Jacobi,
            AlgorithmArg::GaussSeidel => Algorithm::GaussSeidel,
        },
    };
    let mut csv = CsvRecorder::create(&sim, &probes, &out)?;
    let mut progress = crate::terminal::StepProgress::default();
    let result = master::run(
        &mut sim,
        &opts,
        |t, sim| csv.record(t, sim),
        |k, n| progress.update(k, n),
    );
    progress.finish();
    for w in sim.warnings() {
        eprintln!("boomsim: warning: {w}");
    }
    if let Some(end) = result? {
        eprintln!("boomsim: note: {}", end.note());
    }
    csv.finish()?;
    Ok(())
}

/// `boomsim info --xml-tree`: the element tree of the model description of `path` (an FMU,
/// or a `.xml` file itself) as JSON ([`fmi_description::xml::tree_json`]) on stdout.
pub fn xml_tree(path: &Path) -> Result<()> {
    let text = if path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("xml"))
    {
        std::fs::read_to_string(path).map_err(|e| file_error(path, e.to_string()))?
    } else {
        entry_text(path, "modelDescription.xml")?
    };
    let tree = fmi_description::xml::tree_json(&text).map_err(|e| file_error(path, e))?;
    print!("{tree}");
    Ok(())
}

/// `boomsim info`: an FMU's model, capabilities and variables.
pub fn info(path: PathBuf) -> Result<()> {
    let fmu = Fmu::open(&path)?;
    let md = &fmu.md;
    println!("model:       {}", md.model_name);
    println!("description: {}", md.description);
    println!(
        "identifier:  {} (FMI {} co-simulation)",
        md.model_identifier,
        md.fmi_version.name()
    );
    match md.fmi_version {
        FmiVersion::V2 => println!("guid:        {}", md.guid),
        FmiVersion::V3 => println!("instantiationToken: {}", md.guid),
    }
    println!(
        "capabilities: canGetAndSetFMUstate={} canHandleVariableCommunicationStepSize={} canBeInstantiatedOnlyOncePerProcess={}",
        md.can_get_and_set_state, md.variable_step, md.only_once_per_process
    );
    let (s, e, h) = md.default_experiment;
    let show = |x: Option<f64>| x.map(|v| v.to_string()).unwrap_or_else(|| "-".into());
    println!(
        "default experiment: start {} stop {} step {}",
        show(s),
        show(e),
        show(h)
    );
    println!(
        "{:<28} {:>6} {:<11} {:<11} {:<8} {:<10} {:<12} description",
        "name", "vr", "causality", "variability", "type", "unit", "start"
    );
    for v in &md.variables {
        // an array's type with its shape, `Float64[2,3]` (a structural size by its start)
        let shape = md
            .shape(v, |_| None)
            .map(|s| s.iter().map(usize::to_string).collect::<Vec<_>>().join(","))
            .unwrap_or_else(|_| "?".into());
        let ty = if v.is_array() {
            format!("{}[{shape}]", v.type_name)
        } else {
            v.type_name.to_string()
        };
        // one line: a name of v, its value reference, causality, variability and type
        let row = |name: &str, unit: &str, start: &str, description: &str| {
            println!(
                "{:<28} {:>6} {:<11} {:<11} {:<8} {:<10} {:<12} {}",
                name, v.vr, v.causality, v.variability, ty, unit, start, description
            )
        };
        let alias_of = |of: &str, description: &str| match description {
            "" => format!("alias of {of}"),
            d => format!("alias of {of}: {d}"),
        };
        // an FMI 2.0 variable that shares another's value reference says whose alias it is
        let description = match md.alias_of(v) {
            Some(of) => alias_of(&of.name, &v.description),
            None => v.description.clone(),
        };
        let unit = v.unit.as_deref().unwrap_or("");
        row(
            &v.name,
            unit,
            v.start.as_deref().unwrap_or(""),
            &description,
        );
        // its FMI 3.0 aliases, under it: the same value, another name (and display unit)
        for a in &v.aliases {
            let shown = match &a.display_unit {
                Some(d) => format!("{unit} ({d})"),
                None => unit.to_string(),
            };
            let name = format!("  {}", a.name);
            row(&name, &shown, "", &alias_of(&v.name, &a.description));
        }
    }
    Ok(())
}

/// `boomsim check`: the model description's problems, one line each, and a test
/// instantiation; an error if there is any problem.
pub fn check(path: PathBuf) -> Result<()> {
    if !path.exists() {
        return Err(file_error(&path, "no such file"));
    }
    let text = entry_text(&path, "modelDescription.xml")?;
    let problems = ModelDescription::problems_in(&text);
    if !problems.is_empty() {
        for p in &problems {
            eprintln!("{}: {p}", path.display());
        }
        return Err(Error::Check(format!(
            "{}: {} problem(s)",
            path.display(),
            problems.len()
        )));
    }
    let fmu = Fmu::open(&path)?;
    drop(cosim::instance::Instance::new(&fmu, "check")?);
    println!(
        "{}: ok ({} variables)",
        path.display(),
        fmu.md.variables.len()
    );
    Ok(())
}
