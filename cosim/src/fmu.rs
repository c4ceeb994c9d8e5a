//! Opening an FMU: the archive (zip, checked entry names; only what this host needs is
//! unpacked, into the cache of [`crate::archive`] when it can be), its model description, and
//! the shared library — checked first ([`crate::binary_check`]: headers, segments and
//! sections inside the file) — with every required `fmi2*` or `fmi3*` symbol resolved at
//! load time. The model description's fmiVersion decides which ([`Library`]: FMI 2.0's or
//! 3.0's import, `instance::version`).
//!
//! The library is loaded through the `fmi-sys` crate's libloading binding rather than the
//! `fmi` crate: `fmi` 0.8 resolves symbols lazily and panics at the first call of a missing
//! one, while here a missing symbol must be a load error. One [`Fmu`] serves any number of
//! instances (`Arc<Fmu>` is shared across threads).

use crate::archive::{Archive, Cache, Selection, Unpacked};
use crate::error::{file_error, Error, Result};
use crate::instance::fmi2::Fmi2Import;
use crate::instance::fmi3::Fmi3Import;
use crate::instance::version::FmiImport;
use fmi_description::{FmiVersion, ModelDescription};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

/// An unpacked, loaded FMU.
pub struct Fmu {
    /// The .fmu file it came from.
    pub path: PathBuf,
    /// Its model description.
    pub md: ModelDescription,
    /// The library (all required symbols present).
    pub(crate) library: Library,
    /// Live instances (enforces canBeInstantiatedOnlyOncePerProcess).
    pub(crate) instances: std::sync::atomic::AtomicUsize,
    // after `library`: the library is unloaded before the folder is released
    _claim: Option<Claim>,
    dir: Unpacked,
}

impl std::fmt::Debug for Fmu {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Fmu")
            .field("path", &self.path)
            .field("model", &self.md.model_name)
            .finish()
    }
}

/// The loaded library of an FMU, of its FMI version.
pub(crate) type Library = Box<dyn FmiImport>;

// ---- the host's FMI 2.0 platform ----

/// A platform: the folders under `binaries/` (FMI 2.0's, FMI 3.0's), the shared library's
/// file extension and the check of the library's file format before it is loaded.
#[derive(Debug, Clone, Copy)]
pub struct Platform {
    /// The FMI 2.0 platform folder (`linux64`, `win64`).
    pub folder: &'static str,
    /// The FMI 3.0 platform tuple (`x86_64-linux`, `x86_64-windows`).
    pub folder_3: &'static str,
    /// The name of what the host unpacks of an FMU, in cache folder names (both folders;
    /// only characters a `file:` URI keeps as they are, for FMUs that do not decode the
    /// resource URI: pythonfmu's).
    pub tag: &'static str,
    /// The library's file extension (`so`, `dll`).
    pub extension: &'static str,
    check: fn(&[u8]) -> std::result::Result<(), String>,
}

impl Platform {
    /// The library's path in the archive, `binaries/<folder>/<model_identifier>.<extension>`
    /// (an FMI 2.0 FMU's).
    pub fn library(&self, model_identifier: &str) -> String {
        self.library_of(FmiVersion::V2, model_identifier)
    }

    /// The binaries folder of an FMU of `version`.
    pub fn folder_of(&self, version: FmiVersion) -> &'static str {
        match version {
            FmiVersion::V2 => self.folder,
            FmiVersion::V3 => self.folder_3,
        }
    }

    /// The library's path in the archive of an FMU of `version`.
    pub fn library_of(&self, version: FmiVersion, model_identifier: &str) -> String {
        format!(
            "binaries/{}/{model_identifier}.{}",
            self.folder_of(version),
            self.extension
        )
    }
}

/// The platform this program loads: `win64` and `x86_64-windows` (PE DLLs) when built for
/// Windows, else `linux64` and `x86_64-linux` (ELF shared objects).
#[cfg(windows)]
pub const HOST: Platform = Platform {
    folder: "win64",
    folder_3: "x86_64-windows",
    tag: "win64_x86_64-windows",
    extension: "dll",
    check: crate::binary_check::check_pe,
};
/// The platform this program loads: `win64` and `x86_64-windows` (PE DLLs) when built for
/// Windows, else `linux64` and `x86_64-linux` (ELF shared objects).
#[cfg(not(windows))]
pub const HOST: Platform = Platform {
    folder: "linux64",
    folder_3: "x86_64-linux",
    tag: "linux64_x86_64-linux",
    extension: "so",
    check: crate::binary_check::check_elf,
};

/// The `file:` URI of the absolute path `text`, percent-encoded; a Windows path
/// (`C:\a b\c`, `windows` true) becomes `file:///C:/a%20b/c`.
pub fn file_uri(text: &str, windows: bool) -> String {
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

// ---- end of the host's platform ----

/// What an FMU's host needs of its archive: the model description, this platform's
/// binaries folders (FMI 2.0's and 3.0's: the library and any library it depends on) and
/// the resources; neither the other platforms' binaries nor the documentation or sources.
pub const HOST_ENTRIES: Selection = Selection {
    tag: HOST.tag,
    wanted: |name| {
        let in_folder = |folder: &str| {
            name.strip_prefix("binaries/")
                .and_then(|r| r.strip_prefix(folder))
                .is_some_and(|r| r.is_empty() || r.starts_with('/'))
        };
        name == "modelDescription.xml"
            || name == "resources"
            || name.starts_with("resources/")
            || in_folder(HOST.folder)
            || in_folder(HOST.folder_3)
    },
};

/// The cache folders that a live [`Fmu`] of this process has loaded its library from. A
/// second [`Fmu`] of the same content (another path, or one path opened twice) unpacks
/// privately instead: the same library path would give it the first one's library, globals
/// included, where two FMU files always had a library each (canBeInstantiatedOnlyOncePerProcess
/// counts per [`Fmu`]).
static LOADED: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

/// A folder of [`LOADED`], released on drop.
struct Claim(PathBuf);

impl Claim {
    fn loaded() -> std::sync::MutexGuard<'static, Vec<PathBuf>> {
        // the list stays valid if a holder panicked
        LOADED.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// The claim of `dir`, or None if a live [`Fmu`] holds it.
    fn take(dir: &Path) -> Option<Claim> {
        let mut loaded = Claim::loaded();
        if loaded.iter().any(|d| d == dir) {
            return None;
        }
        loaded.push(dir.to_path_buf());
        Some(Claim(dir.to_path_buf()))
    }
}

impl Drop for Claim {
    fn drop(&mut self) {
        Claim::loaded().retain(|d| d != &self.0);
    }
}

/// The host's check of the library at `lib` ([`crate::binary_check`]), on a mapping of the
/// file: the check reads its headers and tables, a few pages, where a copy of the file would
/// cost more than the check.
fn check_library(lib: &Path) -> std::result::Result<(), String> {
    let file = std::fs::File::open(lib).map_err(|e| e.to_string())?;
    if file.metadata().map_err(|e| e.to_string())?.len() == 0 {
        return (HOST.check)(&[]);
    }
    // SAFETY: the library is in its unpack folder, which nothing writes while it is mapped
    // (a cache folder is never written once published, a private one is this process's);
    // the mapping is dropped before the library is loaded.
    let map = unsafe { memmap2::Mmap::map(&file) }.map_err(|e| e.to_string())?;
    (HOST.check)(&map)
}

/// The model description of the FMU at `path`, read from the archive without unpacking it.
pub fn read_model_description(path: &Path) -> Result<ModelDescription> {
    parse_model_description(
        path,
        &crate::archive::entry_text(path, "modelDescription.xml")?,
    )
}

fn parse_model_description(path: &Path, text: &str) -> Result<ModelDescription> {
    ModelDescription::parse(text)
        .map_err(|e| file_error(path, format!("modelDescription.xml: {e}")))
}

/// Loads the library at `lib` for an FMU of `md`'s version, unpacked in `dir`, and checks
/// that every required symbol resolved; the error lists the missing ones.
fn load(lib: &Path, md: &ModelDescription, dir: &Path) -> std::result::Result<Library, String> {
    let state = md.can_get_and_set_state;
    Ok(match md.fmi_version {
        FmiVersion::V2 => Box::new(Fmi2Import::load(lib, state, resource_uri(dir))?),
        FmiVersion::V3 => Box::new(Fmi3Import::load(lib, state, resource_path(dir))?),
    })
}

/// The `fmuResourceLocation` URI of the `resources/` folder in `dir` (FMI 2.0).
fn resource_uri(dir: &Path) -> String {
    file_uri(&dir.join("resources").to_string_lossy(), cfg!(windows))
}

/// The `resourcePath` of FMI 3.0: the absolute path of the `resources/` folder in `dir`
/// with a trailing separator.
fn resource_path(dir: &Path) -> String {
    let mut p = dir.join("resources").to_string_lossy().into_owned();
    p.push(std::path::MAIN_SEPARATOR);
    p
}

impl Fmu {
    /// Opens, unpacks and loads an FMU for this host's platform ([`HOST`]), through the cache
    /// of unpacked archives that the environment names ([`Cache::from_env`]).
    pub fn open(path: &Path) -> Result<Arc<Fmu>> {
        Fmu::open_in(path, &Cache::from_env())
    }

    /// As [`Fmu::open`], unpacking into `cache`.
    pub fn open_in(path: &Path, cache: &Cache) -> Result<Arc<Fmu>> {
        let archive = Archive::read(path)?;
        let mut dir = archive.unpack(&HOST_ENTRIES, cache)?;
        let mut claim = None;
        if dir.is_cached() {
            claim = Claim::take(dir.path());
            if claim.is_none() {
                dir = archive.unpack(&HOST_ENTRIES, &Cache::Off)?;
            }
        }
        let text = std::fs::read_to_string(dir.path().join("modelDescription.xml"))
            .map_err(|_| file_error(path, "the archive has no modelDescription.xml"))?;
        let md = parse_model_description(path, &text)?;
        let rel = HOST.library_of(md.fmi_version, &md.model_identifier);
        let lib = dir.path().join(&rel);
        if !lib.exists() {
            return Err(file_error(
                path,
                format!("no binary for this platform ({rel})"),
            ));
        }
        check_library(&lib).map_err(|e| {
            file_error(
                path,
                format!("{rel} is truncated or corrupt, not loaded: {e}"),
            )
        })?;
        let library =
            load(&lib, &md, dir.path()).map_err(|e| file_error(path, format!("{rel}: {e}")))?;
        Ok(Arc::new(Fmu {
            path: path.to_path_buf(),
            md,
            library,
            instances: std::sync::atomic::AtomicUsize::new(0),
            _claim: claim,
            dir,
        }))
    }

    /// The unpack directory (a folder of the cache, shared with other runs, or a private
    /// temporary one).
    pub fn directory(&self) -> &Path {
        self.dir.path()
    }

    /// The variable, or an error naming the FMU and the variable.
    pub fn variable(&self, name: &str) -> Result<&fmi_description::Variable> {
        self.md.variable(name).ok_or_else(|| Error::NoVariable {
            fmu: self.path.display().to_string(),
            variable: name.to_string(),
        })
    }
}

#[cfg(test)]
mod platform_tests {
    use super::*;

    #[test]
    fn resource_uris_of_windows_paths_have_a_drive_and_forward_slashes() {
        let uri = file_uri("C:\\Users\\a b\\Temp\\resources", true);
        assert_eq!(uri, "file:///C:/Users/a%20b/Temp/resources");
        // (the PipelineForce reads it back as the same folder: orchestrator/tests/resource_uri.rs)
        assert_eq!(
            file_uri("/tmp/a b/resources", false),
            "file:///tmp/a%20b/resources"
        );
    }

    #[test]
    fn cache_folder_names_need_no_percent_encoding_in_a_resource_uri() {
        // pythonfmu's FMUs take the resource URI's path as it is (a `+` would be `%2B`)
        assert_eq!(file_uri(HOST.tag, false), format!("file://{}", HOST.tag));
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
