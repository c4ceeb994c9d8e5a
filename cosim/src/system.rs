//! Opening what a run is given: a `.ssp` archive, a bare `.ssd` beside its FMUs, or
//! a single `.fmu` (a system of one component named after its modelIdentifier); and the named
//! parameter sets a system ships (`resources/NAME.ssv`, [`parameter_set`]).

use crate::archive::{Archive, Cache, Unpacked, ALL};
use crate::error::{file_error, Error, Result};
use crate::settings::Setting;
use crate::ssp::{read_ssd, ComponentSpec, SystemSpec};
use std::path::Path;

/// A system description and the directory it was unpacked to (kept alive with it).
#[derive(Debug)]
pub struct OpenedSystem {
    /// The system.
    pub spec: SystemSpec,
    /// The directory its `resources/` are resolved against (None for a single FMU).
    pub base: Option<std::path::PathBuf>,
    _unpacked: Option<Unpacked>,
}

/// The settings that `--param-set SET` (each set in order) and then `--param
/// component.variable=value` (each, winning over the sets) give, in the order they apply.
pub fn overrides(
    system: &OpenedSystem,
    sets: &[String],
    params: &[String],
) -> Result<Vec<Setting>> {
    let mut out = Vec::new();
    for set in sets {
        out.extend(parameter_set(system, set)?);
    }
    for p in params {
        out.push(crate::settings::parse_setting(p)?);
    }
    Ok(out)
}

/// The settings of a named parameter set.
///
/// `set` is a path to a `.ssv` file, or the name of one the system ships in its
/// `resources/` folder (`paper-literal` → `resources/paper-literal.ssv`). The parameters of
/// such a set are named `component.variable` (the SSP convention for a parameter set bound
/// at system level), and every component must exist in the system. They are applied in
/// file order after the system's own bindings; `--param` settings still win.
pub fn parameter_set(system: &OpenedSystem, set: &str) -> Result<Vec<Setting>> {
    let given = Path::new(set);
    let path = if given.extension().is_some_and(|e| e == "ssv") && given.exists() {
        given.to_path_buf()
    } else {
        let shipped = system
            .base
            .as_ref()
            .map(|b| b.join("resources").join(format!("{set}.ssv")));
        match shipped {
            Some(p) if p.exists() => p,
            _ => {
                return Err(Error::Setting(format!(
                    "--param-set {set}: neither a .ssv file nor a parameter set of the system (it ships: {})",
                    shipped_sets(system).join(", ")
                )))
            }
        }
    };
    let mut out = Vec::new();
    for p in crate::ssp::read_ssv(&path, None)? {
        let Some((component, variable)) = p.name.split_once('.') else {
            return Err(file_error(
                &path,
                format!("parameter {:?}: expected component.variable", p.name),
            ));
        };
        if !system.spec.components.iter().any(|c| c.name == component) {
            return Err(file_error(
                &path,
                format!(
                    "parameter {:?}: the system has no component {component:?}",
                    p.name
                ),
            ));
        }
        out.push(Setting::new(component, variable, p.value));
    }
    Ok(out)
}

/// The names of the parameter sets in the system's `resources/` folder that are not bound
/// by its components (those are part of the system already).
pub fn shipped_sets(system: &OpenedSystem) -> Vec<String> {
    let Some(dir) = system.base.as_ref().map(|b| b.join("resources")) else {
        return vec![];
    };
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .into_iter()
        .flatten()
        .flatten()
        .filter_map(|e| {
            let p = e.path();
            (p.extension()? == "ssv").then(|| p.file_stem()?.to_str().map(str::to_string))?
        })
        .filter(|n| !system.spec.bound_sets.iter().any(|b| b == n))
        .collect();
    names.sort();
    names
}

/// Reads the system at `path` (by extension: .ssp, .ssd or .fmu).
pub fn open_system(path: &Path) -> Result<OpenedSystem> {
    if !path.exists() {
        return Err(file_error(path, "no such file"));
    }
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or("")
        .to_ascii_lowercase();
    match ext.as_str() {
        "ssp" => {
            // the whole archive (the FMUs are in it), through the cache of unpacked archives
            let dir = Archive::read(path)?.unpack(&ALL, &Cache::from_env())?;
            let ssd = dir.path().join("SystemStructure.ssd");
            if !ssd.exists() {
                return Err(file_error(path, "the archive has no SystemStructure.ssd"));
            }
            let spec = read_ssd(&ssd, dir.path())?;
            Ok(OpenedSystem {
                spec,
                base: Some(dir.path().to_path_buf()),
                _unpacked: Some(dir),
            })
        }
        "ssd" => {
            let base = path.parent().unwrap_or(Path::new("."));
            Ok(OpenedSystem {
                spec: read_ssd(path, base)?,
                base: Some(base.to_path_buf()),
                _unpacked: None,
            })
        }
        "fmu" => {
            // read the model name without loading the library twice: peek at the archive
            let md = crate::fmu::read_model_description(path)?;
            // the component is named after the modelIdentifier: a C identifier (the
            // binary's name), so `component.variable` columns and --output names stay
            // unambiguous, where a model name may hold spaces and dots
            // ("Van der Pol oscillator") and a file stem dots and version suffixes
            let spec = SystemSpec {
                name: md.model_name.clone(),
                components: vec![ComponentSpec {
                    name: md.model_identifier.clone(),
                    source: path.to_path_buf(),
                    parameters: vec![],
                }],
                connections: vec![],
                start_time: md.default_experiment.0,
                stop_time: md.default_experiment.1,
                step: md.default_experiment.2,
                bound_sets: vec![],
            };
            Ok(OpenedSystem {
                spec,
                base: None,
                _unpacked: None,
            })
        }
        _ => Err(file_error(path, "expected a .ssp, .ssd or .fmu file")),
    }
}
