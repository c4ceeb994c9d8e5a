//! Opening what `boomsim run` is given: a `.ssp` archive, a bare `.ssd` beside its FMUs, or
//! a single `.fmu` (a system of one component named after its model).

use crate::error::{file_error, Result};
use crate::fmu::extract;
use crate::model_description::ModelDescription;
use crate::ssp::{read_ssd, ComponentSpec, SystemSpec};
use std::path::Path;

/// A system description and the directory it was unpacked to (kept alive with it).
#[derive(Debug)]
pub struct OpenedSystem {
    /// The system.
    pub spec: SystemSpec,
    _unpacked: Option<tempfile::TempDir>,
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
            let dir = tempfile::Builder::new()
                .prefix("boomsim-ssp-")
                .tempdir()
                .map_err(|e| {
                    file_error(path, format!("cannot create a temporary directory: {e}"))
                })?;
            extract(path, dir.path())?;
            let ssd = dir.path().join("SystemStructure.ssd");
            if !ssd.exists() {
                return Err(file_error(path, "the archive has no SystemStructure.ssd"));
            }
            let spec = read_ssd(&ssd, dir.path())?;
            Ok(OpenedSystem {
                spec,
                _unpacked: Some(dir),
            })
        }
        "ssd" => {
            let base = path.parent().unwrap_or(Path::new("."));
            Ok(OpenedSystem {
                spec: read_ssd(path, base)?,
                _unpacked: None,
            })
        }
        "fmu" => {
            // read the model name without loading the library twice: peek at the archive
            let dir = tempfile::tempdir().map_err(|e| file_error(path, e.to_string()))?;
            extract(path, dir.path())?;
            let text = std::fs::read_to_string(dir.path().join("modelDescription.xml"))
                .map_err(|_| file_error(path, "the archive has no modelDescription.xml"))?;
            let md = ModelDescription::parse(&text)
                .map_err(|e| file_error(path, format!("modelDescription.xml: {e}")))?;
            let spec = SystemSpec {
                name: md.model_name.clone(),
                components: vec![ComponentSpec {
                    name: md.model_name.clone(),
                    source: path.to_path_buf(),
                    parameters: vec![],
                }],
                connections: vec![],
                start_time: md.default_experiment.0,
                stop_time: md.default_experiment.1,
                step: md.default_experiment.2,
            };
            Ok(OpenedSystem {
                spec,
                _unpacked: None,
            })
        }
        _ => Err(file_error(path, "expected a .ssp, .ssd or .fmu file")),
    }
}
