//! Opening an FMU: the archive (zip, checked entry names), its model description, and the
//! shared library with every required `fmi2*` symbol resolved at load time.
//!
//! The library is loaded through the `fmi-sys` crate's libloading binding rather than the
//! `fmi` crate: `fmi` 0.8 resolves symbols lazily and panics at the first call of a missing
//! one, while here a missing symbol must be a load error. One [`Fmu`] serves any number of
//! instances (`Arc<Fmu>` is shared across threads).

use crate::error::{file_error, Error, Result};
use crate::instance::Instance;
use crate::model_description::ModelDescription;
use fmi_sys::fmi2::Fmi2Binding;
use std::path::{Component, Path, PathBuf};
use std::sync::Arc;

/// An unpacked, loaded FMU.
pub struct Fmu {
    /// The .fmu file it came from.
    pub path: PathBuf,
    /// Its model description.
    pub md: ModelDescription,
    /// The library (all required symbols present).
    pub(crate) binding: Fmi2Binding,
    /// Live instances (enforces canBeInstantiatedOnlyOncePerProcess).
    pub(crate) instances: std::sync::atomic::AtomicUsize,
    dir: tempfile::TempDir,
}

impl std::fmt::Debug for Fmu {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Fmu")
            .field("path", &self.path)
            .field("model", &self.md.model_name)
            .finish()
    }
}

/// The functions every FMI 2.0 co-simulation FMU must export for this master.
const REQUIRED: &[&str] = &[
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2DoStep",
];

/// Required when the FMU declares canGetAndSetFMUstate.
const STATE: &[&str] = &["fmi2GetFMUstate", "fmi2SetFMUstate", "fmi2FreeFMUstate"];

/// Extracts the archive into `dir`, refusing absolute paths and `..` in entry names.
pub fn extract(path: &Path, dir: &Path) -> Result<()> {
    let file =
        std::fs::File::open(path).map_err(|e| file_error(path, format!("cannot open: {e}")))?;
    let mut zip = zip::ZipArchive::new(file)
        .map_err(|e| file_error(path, format!("not a zip archive: {e}")))?;
    for i in 0..zip.len() {
        let mut entry = zip
            .by_index(i)
            .map_err(|e| file_error(path, format!("corrupt zip entry {i}: {e}")))?;
        let name = entry.name().to_string();
        let rel = Path::new(&name);
        let safe = rel
            .components()
            .all(|c| matches!(c, Component::Normal(_) | Component::CurDir));
        if !safe || name.starts_with('/') || name.starts_with('\\') {
            return Err(file_error(
                path,
                format!("refusing unsafe entry name {name:?} (absolute or containing ..)"),
            ));
        }
        let target = dir.join(rel);
        if entry.is_dir() {
            std::fs::create_dir_all(&target).map_err(|e| file_error(&target, e.to_string()))?;
            continue;
        }
        if let Some(parent) = target.parent() {
            std::fs::create_dir_all(parent).map_err(|e| file_error(parent, e.to_string()))?;
        }
        let mut file =
            std::fs::File::create(&target).map_err(|e| file_error(&target, e.to_string()))?;
        std::io::copy(&mut entry, &mut file)
            .map_err(|e| file_error(path, format!("cannot read entry {name}: {e}")))?;
    }
    Ok(())
}

/// Checks that every required symbol resolved; the error lists the missing ones.
fn check_symbols(binding: &Fmi2Binding, md: &ModelDescription) -> std::result::Result<(), String> {
    macro_rules! present {
        ($($f:ident),*) => {
            vec![$((stringify!($f), binding.$f.is_ok())),*]
        };
    }
    let found = present!(
        fmi2GetTypesPlatform,
        fmi2GetVersion,
        fmi2SetDebugLogging,
        fmi2Instantiate,
        fmi2FreeInstance,
        fmi2SetupExperiment,
        fmi2EnterInitializationMode,
        fmi2ExitInitializationMode,
        fmi2Terminate,
        fmi2Reset,
        fmi2GetReal,
        fmi2GetInteger,
        fmi2GetBoolean,
        fmi2GetString,
        fmi2SetReal,
        fmi2SetInteger,
        fmi2SetBoolean,
        fmi2SetString,
        fmi2DoStep,
        fmi2GetFMUstate,
        fmi2SetFMUstate,
        fmi2FreeFMUstate
    );
    let missing: Vec<&str> = found
        .iter()
        .filter(|(name, ok)| {
            !ok && (REQUIRED.contains(name) || (md.can_get_and_set_state && STATE.contains(name)))
        })
        .map(|(n, _)| *n)
        .collect();
    if missing.is_empty() {
        Ok(())
    } else {
        Err(format!(
            "missing required symbol(s): {}",
            missing.join(", ")
        ))
    }
}

impl Fmu {
    /// Opens, unpacks and loads an FMU for linux64.
    pub fn open(path: &Path) -> Result<Arc<Fmu>> {
        if !path.exists() {
            return Err(file_error(path, "no such file"));
        }
        let dir = tempfile::Builder::new()
            .prefix("boomsim-fmu-")
            .tempdir()
            .map_err(|e| file_error(path, format!("cannot create a temporary directory: {e}")))?;
        extract(path, dir.path())?;
        let md_path = dir.path().join("modelDescription.xml");
        let text = std::fs::read_to_string(&md_path)
            .map_err(|_| file_error(path, "the archive has no modelDescription.xml"))?;
        let md = ModelDescription::parse(&text)
            .map_err(|e| file_error(path, format!("modelDescription.xml: {e}")))?;
        let lib = dir
            .path()
            .join("binaries")
            .join("linux64")
            .join(format!("{}.so", md.model_identifier));
        if !lib.exists() {
            return Err(file_error(
                path,
                format!(
                    "no binary for this platform (binaries/linux64/{}.so)",
                    md.model_identifier
                ),
            ));
        }
        // SAFETY: loading a shared library runs its initialisers; an FMU is trusted code.
        let binding = unsafe { Fmi2Binding::new(&lib) }.map_err(|e| {
            file_error(
                path,
                format!(
                    "cannot load binaries/linux64/{}.so: {e}",
                    md.model_identifier
                ),
            )
        })?;
        check_symbols(&binding, &md).map_err(|e| file_error(path, e))?;
        Ok(Arc::new(Fmu {
            path: path.to_path_buf(),
            md,
            binding,
            instances: std::sync::atomic::AtomicUsize::new(0),
            dir,
        }))
    }

    /// The unpack directory.
    pub fn directory(&self) -> &Path {
        self.dir.path()
    }

    /// The `fmuResourceLocation` URI of the unpacked `resources/` folder.
    pub fn resource_uri(&self) -> String {
        let p = self.dir.path().join("resources");
        let mut uri = String::from("file://");
        for b in p.to_string_lossy().bytes() {
            match b {
                b'A'..=b'Z' | b'a'..=b'z' | b'0'..=b'9' | b'/' | b'-' | b'_' | b'.' | b'~' => {
                    uri.push(b as char)
                }
                _ => uri.push_str(&format!("%{b:02X}")),
            }
        }
        uri
    }

    /// A new instance called `name` (logging every message into the instance's buffer).
    pub fn instantiate(self: &Arc<Self>, name: &str) -> Result<Instance> {
        Instance::new(self.clone(), name)
    }

    /// The variable, or an error naming the FMU and the variable.
    pub fn variable(&self, name: &str) -> Result<&crate::model_description::Variable> {
        self.md.variable(name).ok_or_else(|| {
            Error::System(format!(
                "{}: no variable named {name:?}",
                self.path.display()
            ))
        })
    }
}
