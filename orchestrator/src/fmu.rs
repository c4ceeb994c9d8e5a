//! Opening an FMU: the archive (zip, checked entry names), its model description, and the
//! shared library — checked first ([`crate::binary_check`]: headers, segments and sections
//! inside the file) — with every required `fmi2*` symbol resolved at load time.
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

// ---- the host's FMI 2.0 platform (issue 13) ----

/// An FMI 2.0 platform: the folder under `binaries/`, the shared library's file extension
/// and the check of the library's file format before it is loaded.
#[derive(Debug, Clone, Copy)]
pub struct Platform {
    /// The platform folder (`linux64`, `win64`).
    pub folder: &'static str,
    /// The library's file extension (`so`, `dll`).
    pub extension: &'static str,
    check: fn(&[u8]) -> std::result::Result<(), String>,
}

impl Platform {
    /// The library's path in the archive, `binaries/<folder>/<model_identifier>.<extension>`.
    pub fn library(&self, model_identifier: &str) -> String {
        format!(
            "binaries/{}/{model_identifier}.{}",
            self.folder, self.extension
        )
    }
}

/// The platform this program loads: `win64` (PE DLLs) when built for Windows, else
/// `linux64` (ELF shared objects).
#[cfg(windows)]
pub const HOST: Platform = Platform {
    folder: "win64",
    extension: "dll",
    check: crate::binary_check::check_pe,
};
/// The platform this program loads: `win64` (PE DLLs) when built for Windows, else
/// `linux64` (ELF shared objects).
#[cfg(not(windows))]
pub const HOST: Platform = Platform {
    folder: "linux64",
    extension: "so",
    check: crate::binary_check::check_elf,
};

/// The `file:` URI of the absolute path `text`, percent-encoded; a Windows path
/// (`C:\a b\c`, `windows` true) becomes `file:///C:/a%20b/c`.
fn file_uri(text: &str, windows: bool) -> String {
    let mut path = text.to_string();
    if windows {
        path = path.replace('\\', "/");
        let b = path.as_bytes();
        if b.len() >= 2 && b[0].is_ascii_alphabetic() && b[1] == b':' {
            path.insert(0, '/');
        }
    }
    let mut uri = String::from("file://");
    for b in path.bytes() {
        match b {
            b'A'..=b'Z' | b'a'..=b'z' | b'0'..=b'9' | b'/' | b':' | b'-' | b'_' | b'.' | b'~' => {
                uri.push(b as char)
            }
            _ => uri.push_str(&format!("%{b:02X}")),
        }
    }
    uri
}

#[cfg(test)]
mod platform_tests {
    use super::*;

    #[test]
    fn resource_uris_of_windows_paths_have_a_drive_and_forward_slashes() {
        let uri = file_uri("C:\\Users\\a b\\Temp\\resources", true);
        assert_eq!(uri, "file:///C:/Users/a%20b/Temp/resources");
        // the FMU side reads it back as the same folder
        assert_eq!(
            pipeline_force_model::table::uri_to_path(&uri, true),
            Some(PathBuf::from("C:/Users/a b/Temp/resources"))
        );
        assert_eq!(
            file_uri("/tmp/a b/resources", false),
            "file:///tmp/a%20b/resources"
        );
    }

    #[test]
    fn the_host_library_is_named_by_platform_folder_and_extension() {
        let expected = if cfg!(windows) {
            "binaries/win64/Boom.dll"
        } else {
            "binaries/linux64/Boom.so"
        };
        assert_eq!(HOST.library("Boom"), expected);
    }
}

// ---- end of the host's platform ----

/// Extracts the archive into `dir`, refusing absolute paths and `..` in entry names.
pub fn extract(path: &Path, dir: &Path) -> Result<()> {
    let file =
        std::fs::File::open(path).map_err(|e| file_error(path, format!("cannot open: {e}")))?;
    extract_from(file, path, dir)
}

/// As [`extract`], reading the archive from `reader`; errors name `path`.
pub fn extract_from<R: std::io::Read + std::io::Seek>(
    reader: R,
    path: &Path,
    dir: &Path,
) -> Result<()> {
    let mut zip = zip::ZipArchive::new(reader)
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
        if name.chars().any(char::is_control) {
            return Err(file_error(
                path,
                format!("refusing entry name {name:?} (it contains control characters)"),
            ));
        }
        // errors name the archive and the entry, not the temporary directory
        let cannot =
            |e: std::io::Error| file_error(path, format!("cannot extract entry {name:?}: {e}"));
        let target = dir.join(rel);
        if entry.is_dir() {
            std::fs::create_dir_all(&target).map_err(cannot)?;
            continue;
        }
        if let Some(parent) = target.parent() {
            std::fs::create_dir_all(parent).map_err(cannot)?;
        }
        let mut file = std::fs::File::create(&target).map_err(cannot)?;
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
    /// Opens, unpacks and loads an FMU for this host's platform ([`HOST`]).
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
        let rel = HOST.library(&md.model_identifier);
        let lib = dir
            .path()
            .join("binaries")
            .join(HOST.folder)
            .join(format!("{}.{}", md.model_identifier, HOST.extension));
        if !lib.exists() {
            return Err(file_error(
                path,
                format!("no binary for this platform ({rel})"),
            ));
        }
        let bytes = std::fs::read(&lib).map_err(|e| file_error(path, e.to_string()))?;
        (HOST.check)(&bytes).map_err(|e| {
            file_error(
                path,
                format!("{rel} is truncated or corrupt, not loaded: {e}"),
            )
        })?;
        drop(bytes);
        // SAFETY: loading a shared library runs its initialisers; an FMU is trusted code.
        let binding = unsafe { Fmi2Binding::new(&lib) }
            .map_err(|e| file_error(path, format!("cannot load {rel}: {e}")))?;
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
        file_uri(&p.to_string_lossy(), cfg!(windows))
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

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Write;

    fn archive(entries: &[(&str, &[u8])]) -> Vec<u8> {
        let mut z = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
        for (name, data) in entries {
            z.start_file(*name, zip::write::SimpleFileOptions::default())
                .unwrap();
            z.write_all(data).unwrap();
        }
        z.finish().unwrap().into_inner()
    }

    /// Fuzz finding (fmu_archive): an entry name with NUL bytes failed with an error that
    /// named a temporary path and printed the NULs raw.
    #[test]
    fn entry_names_with_control_characters_are_refused_naming_the_archive() {
        let dir = tempfile::tempdir().unwrap();
        for name in ["modelDe\0\0n.xml", "a\nb.txt", "dir/\x07bell"] {
            let bytes = archive(&[(name, b"x")]);
            let e = extract_from(std::io::Cursor::new(bytes), Path::new("x.fmu"), dir.path())
                .unwrap_err()
                .to_string();
            assert!(
                e.starts_with("x.fmu: refusing entry name") && e.contains("control characters"),
                "{e}"
            );
            assert!(!e.contains('\0'), "{e:?}");
        }
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
    }

    #[test]
    fn an_entry_that_cannot_be_written_names_the_archive_and_the_entry() {
        let dir = tempfile::tempdir().unwrap();
        // a file "a" and then "a/b": the second cannot be created under a file
        let bytes = archive(&[("a", b"x"), ("a/b", b"y")]);
        let e = extract_from(std::io::Cursor::new(bytes), Path::new("x.fmu"), dir.path())
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("x.fmu: cannot extract entry \"a/b\": "),
            "{e}"
        );
    }
}
