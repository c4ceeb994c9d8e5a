//! FMU and SSP archives: extraction with checked entry names, unpacking only the entries a
//! caller needs, and a cache of unpacked archives shared by runs and processes.
//!
//! # The cache of unpacked archives
//!
//! An archive is unpacked once per content, into `<cache>/<hash>-<selection>/`: `<hash>` is
//! the BLAKE3 hash (256 bits) of the whole archive file, `<selection>` names the entries
//! unpacked (`linux64_x86_64-linux` for an FMU on Linux: its model description,
//! `binaries/linux64/` and `binaries/x86_64-linux/` and `resources/`; `all` for an SSP). A changed archive has another hash and so another
//! folder: a stale binary is never loaded, whatever the file's path or time stamps.
//!
//! - Where: the folder `COSIM_FMU_CACHE` names (`off`: no cache), else
//!   `$XDG_CACHE_HOME/cosim/fmu`, else `~/.cache/cosim/fmu` (`%LOCALAPPDATA%\cosim\fmu`
//!   on Windows). Without a cache, or when the folder cannot be written, an archive is
//!   unpacked into a private temporary folder removed after use (the behaviour before).
//! - Filling: a process unpacks into a temporary sibling (`.partial-*`), writes the listing
//!   (`.cosim-unpacked`: the archive's hash, every folder, every file with its size and
//!   hash) last, and renames the folder into place, which is atomic. A process that loses
//!   that race to a concurrent one uses the winner's folder (the same content) and removes
//!   only its own temporary folder. cosim never changes or deletes a cache folder, so one
//!   in use by another run stays as it is. A run killed while it fills one leaves its
//!   `.partial-*` folder behind, never used.
//! - Checking: a folder is used only if its listing names the archive's hash and everything
//!   listed is there, each file with its size (a few `stat` calls: the files are not read
//!   again). A folder that fails (a file deleted or truncated, an unpack that never
//!   finished) is left alone and the archive unpacked into the next generation
//!   (`<hash>-<selection>.1`, up to `.3`), after which it is unpacked privately. A file
//!   changed in place with its size kept is not seen here (cosim never writes a published
//!   folder, and its files are read-only); a library's headers and segments are still
//!   checked before it is loaded ([`crate::binary_check`]). An archive inside a checked
//!   folder (the FMUs of an SSP) has the hash the listing gives it and is not read again.
//! - Resources: the instances of every run share the cached `resources/` folder. FMI gives an
//!   FMU its resources to read, and the FMUs of this project only read them; the cached files
//!   are read-only (on Unix), and an FMU that writes into its resources needs
//!   `COSIM_FMU_CACHE=off`.
//! - Size: a folder per archive content (for the shipped system about 4 MB per build: the SSP
//!   and the host's binaries), never evicted. Removing the cache folder while no run uses it
//!   is always safe.

use crate::error::{file_error, Result};
use std::collections::{BTreeMap, HashMap};
use std::ffi::OsString;
use std::io::{Read, Seek, Write};
use std::path::{Component, Path, PathBuf};
use std::sync::Mutex;

/// The environment variable that names the cache folder (`off`: no cache).
pub const CACHE_ENV: &str = "COSIM_FMU_CACHE";

/// The listing of a complete unpack, written last (an archive entry of that name at the top
/// level is not unpacked).
const LISTING: &str = ".cosim-unpacked";
/// The listing's first line (its format).
const LISTING_FORMAT: &str = "cosim unpacked archive, format 1";
/// Cache folders tried for one content (the first and three after failed checks).
const GENERATIONS: u32 = 4;

/// Where unpacked archives are kept.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Cache {
    /// No cache: each unpack goes to a private temporary folder, removed after use.
    Off,
    /// The cache folder (created when first needed).
    Dir(PathBuf),
}

impl Cache {
    /// The cache of this process: from `COSIM_FMU_CACHE`, else `XDG_CACHE_HOME`, else
    /// `HOME` (`LOCALAPPDATA` on Windows); see the module's documentation.
    pub fn from_env() -> Cache {
        let var = |name: &str| std::env::var_os(name).filter(|v| !v.is_empty());
        let user = if cfg!(windows) {
            var("LOCALAPPDATA").map(PathBuf::from)
        } else {
            var("HOME").map(|h| PathBuf::from(h).join(".cache"))
        };
        Cache::choose(
            var(CACHE_ENV),
            var("XDG_CACHE_HOME").map(PathBuf::from),
            user,
        )
    }

    /// The cache that `setting` (the value of `COSIM_FMU_CACHE`) names, else
    /// `<xdg>/cosim/fmu` with an absolute `xdg`, else `<user>/cosim/fmu`.
    fn choose(setting: Option<OsString>, xdg: Option<PathBuf>, user: Option<PathBuf>) -> Cache {
        if let Some(s) = setting {
            if s == "off" {
                return Cache::Off;
            }
            // absolute: the resources' URI of a cached FMU is a file: URI of the folder
            return std::path::absolute(&s).map_or(Cache::Off, Cache::Dir);
        }
        match xdg.filter(|p| p.is_absolute()).or(user) {
            Some(base) if base.is_absolute() => Cache::Dir(base.join("cosim").join("fmu")),
            _ => Cache::Off,
        }
    }
}

/// Which entries of an archive to unpack, and that choice's name in the cache.
#[derive(Debug, Clone, Copy)]
pub struct Selection {
    /// The name of the selection in cache folder names (`all`, `linux64_x86_64-linux`).
    pub tag: &'static str,
    /// Whether an entry is unpacked, given its name with `/` separators and no `.` parts.
    pub wanted: fn(&str) -> bool,
}

/// Every entry of the archive.
pub const ALL: Selection = Selection {
    tag: "all",
    wanted: |_| true,
};

/// A file or folder unpacked, as the listing records it.
#[derive(Debug, Clone, PartialEq, Eq)]
enum Item {
    Dir(String),
    File {
        path: String,
        size: u64,
        hash: String,
    },
}

/// An unpacked archive's folder, there for as long as this value lives.
#[derive(Debug)]
pub struct Unpacked {
    dir: PathBuf,
    /// The private temporary folder (removed on drop); None for a folder of the cache.
    private: Option<tempfile::TempDir>,
}

impl Unpacked {
    /// The folder.
    pub fn path(&self) -> &Path {
        &self.dir
    }

    /// Whether the folder is in the cache (shared with other users of the same content)
    /// rather than private to this value.
    pub fn is_cached(&self) -> bool {
        self.private.is_none()
    }

    fn private(dir: tempfile::TempDir) -> Unpacked {
        Unpacked {
            dir: dir.path().to_path_buf(),
            private: Some(dir),
        }
    }
}

/// The files of the cache folders that this process found complete, with their size and
/// hash as the listing records them.
static KNOWN: Mutex<BTreeMap<PathBuf, (u64, String)>> = Mutex::new(BTreeMap::new());

fn known() -> std::sync::MutexGuard<'static, BTreeMap<PathBuf, (u64, String)>> {
    // the map stays valid if a holder panicked
    KNOWN.lock().unwrap_or_else(|e| e.into_inner())
}

/// A writer into `inner` that hashes what it writes.
struct Hashing<W> {
    inner: W,
    hasher: blake3::Hasher,
}

impl<W: Write> Write for Hashing<W> {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        let n = self.inner.write(buf)?;
        self.hasher.update(&buf[..n]);
        Ok(n)
    }

    fn flush(&mut self) -> std::io::Result<()> {
        self.inner.flush()
    }
}

/// An archive file and the BLAKE3 hash of its bytes.
#[derive(Debug)]
pub struct Archive {
    path: PathBuf,
    hash: String,
}

/// The error of opening or reading the archive at `path`.
fn cannot_open(path: &Path, e: std::io::Error) -> crate::error::Error {
    match e.kind() {
        std::io::ErrorKind::NotFound => file_error(path, "no such file"),
        _ => file_error(path, format!("cannot open: {e}")),
    }
}

impl Archive {
    /// Reads the archive at `path` through for its hash (errors name it). Nothing is kept
    /// in memory: a run whose archives are all in the cache reads each file once, in
    /// small pieces, and a file of a cache folder found complete not at all.
    pub fn read(path: &Path) -> Result<Archive> {
        let recorded = known().get(path).cloned();
        if let Some((size, hash)) = recorded {
            if std::fs::metadata(path).is_ok_and(|m| m.len() == size) {
                return Ok(Archive {
                    path: path.to_path_buf(),
                    hash,
                });
            }
        }
        let mut file = std::fs::File::open(path).map_err(|e| cannot_open(path, e))?;
        let mut hasher = blake3::Hasher::new();
        let mut buffer = vec![0; 1 << 16];
        loop {
            match file.read(&mut buffer) {
                Ok(0) => break,
                Ok(n) => {
                    hasher.update(&buffer[..n]);
                }
                Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
                Err(e) => return Err(cannot_open(path, e)),
            }
        }
        Ok(Archive {
            path: path.to_path_buf(),
            hash: hasher.finalize().to_hex().to_string(),
        })
    }

    /// The archive's bytes, which must still have the hash [`Archive::read`] found: an
    /// unpack is always of the content its folder is named after.
    fn bytes(&self) -> Result<Vec<u8>> {
        let bytes = std::fs::read(&self.path).map_err(|e| cannot_open(&self.path, e))?;
        if blake3::hash(&bytes).to_hex().as_str() != self.hash {
            return Err(file_error(
                &self.path,
                "the file changed while it was being opened",
            ));
        }
        Ok(bytes)
    }

    /// The BLAKE3 hash of the archive file (256 bits), in hexadecimal.
    pub fn hash(&self) -> &str {
        &self.hash
    }

    /// The entries `selection` wants, unpacked into a folder of `cache` (or a private one:
    /// see the module's documentation). Errors name the archive.
    pub fn unpack(&self, selection: &Selection, cache: &Cache) -> Result<Unpacked> {
        if let Cache::Dir(root) = cache {
            if let Some(unpacked) = self.unpack_cached(selection, root) {
                return Ok(unpacked);
            }
        }
        let dir = tempfile::Builder::new()
            .prefix("cosim-unpacked-")
            .tempdir()
            .map_err(|e| {
                file_error(
                    &self.path,
                    format!("cannot create a temporary directory: {e}"),
                )
            })?;
        self.extract(dir.path(), selection)?;
        Ok(Unpacked::private(dir))
    }

    /// The cache folder of this content, filled if need be; None when the cache cannot be
    /// used (the caller unpacks privately, which reports the archive's own errors).
    fn unpack_cached(&self, selection: &Selection, root: &Path) -> Option<Unpacked> {
        let cached = |dir: PathBuf, items: Vec<Item>| {
            let mut known = known();
            for item in items {
                if let Item::File { path, size, hash } = item {
                    known.insert(dir.join(path), (size, hash));
                }
            }
            Unpacked { dir, private: None }
        };
        let mut staged: Option<(tempfile::TempDir, Vec<Item>)> = None;
        for generation in 0..GENERATIONS {
            let mut name = format!("{}-{}", self.hash, selection.tag);
            if generation > 0 {
                name.push_str(&format!(".{generation}"));
            }
            let target = root.join(name);
            if target.symlink_metadata().is_ok() {
                match self.complete(&target) {
                    Some(items) => return Some(cached(target, items)),
                    None => continue, // damaged: left alone, the next generation is tried
                }
            }
            let (tmp, items) = match staged.take() {
                Some(s) => s,
                None => self.stage(selection, root)?,
            };
            match std::fs::rename(tmp.path(), &target) {
                Ok(()) => {
                    // the folder is the cache's now: not removed when `tmp` goes
                    let _ = tmp.keep();
                    return Some(cached(target, items));
                }
                Err(_) => match self.complete(&target) {
                    // a concurrent process won the race: its folder has the same content
                    Some(theirs) => return Some(cached(target, theirs)),
                    None if target.symlink_metadata().is_ok() => staged = Some((tmp, items)),
                    // cannot rename in this folder: the staged unpack serves privately
                    None => return Some(Unpacked::private(tmp)),
                },
            }
        }
        staged.map(|(tmp, _)| Unpacked::private(tmp))
    }

    /// A complete unpack in a new temporary folder of `root` (its files read-only) and what
    /// it holds, or None when `root` cannot be written.
    fn stage(&self, selection: &Selection, root: &Path) -> Option<(tempfile::TempDir, Vec<Item>)> {
        std::fs::create_dir_all(root).ok()?;
        let tmp = tempfile::Builder::new()
            .prefix(".partial-")
            .tempdir_in(root)
            .ok()?;
        let items = self.extract(tmp.path(), selection).ok()?;
        let mut listing = format!("{LISTING_FORMAT}\nblake3 {}\n", self.hash);
        for item in &items {
            match item {
                Item::Dir(path) => listing.push_str(&format!("d {path}\n")),
                Item::File { path, size, hash } => {
                    listing.push_str(&format!("f {size} {hash} {path}\n"))
                }
            }
        }
        std::fs::write(tmp.path().join(LISTING), listing).ok()?;
        make_read_only(tmp.path(), &items);
        Some((tmp, items))
    }

    /// What `dir` holds if it is a complete unpack of this archive: its listing names this
    /// hash and every folder and file listed is there, each file with its size.
    fn complete(&self, dir: &Path) -> Option<Vec<Item>> {
        let listing = std::fs::read_to_string(dir.join(LISTING)).ok()?;
        let mut lines = listing.lines();
        if lines.next() != Some(LISTING_FORMAT)
            || lines.next() != Some(&format!("blake3 {}", self.hash))
        {
            return None;
        }
        let items: Vec<Item> = lines.map(parse_item).collect::<Option<_>>()?;
        let there = items.iter().all(|item| match item {
            Item::Dir(path) => dir.join(path).is_dir(),
            Item::File { path, size, .. } => {
                std::fs::metadata(dir.join(path)).is_ok_and(|m| m.is_file() && m.len() == *size)
            }
        });
        there.then_some(items)
    }

    fn extract(&self, dir: &Path, selection: &Selection) -> Result<Vec<Item>> {
        extract_selected(
            std::io::Cursor::new(self.bytes()?),
            &self.path,
            dir,
            selection.wanted,
        )
    }
}

/// A listing line: `d PATH` or `f SIZE HASH PATH`.
fn parse_item(line: &str) -> Option<Item> {
    let (kind, rest) = line.split_once(' ')?;
    match kind {
        "d" => Some(Item::Dir(rest.to_string())),
        "f" => {
            let (size, rest) = rest.split_once(' ')?;
            let (hash, path) = rest.split_once(' ')?;
            Some(Item::File {
                path: path.to_string(),
                size: size.parse().ok()?,
                hash: hash.to_string(),
            })
        }
        _ => None,
    }
}

/// Marks the files of a cache folder read-only (an FMU that writes into its resources
/// fails rather than changes what other runs load). Unix only: on Windows a read-only
/// file cannot be deleted without clearing the attribute first.
fn make_read_only(dir: &Path, items: &[Item]) {
    if cfg!(unix) {
        for item in items {
            if let Item::File { path, .. } = item {
                let file = dir.join(path);
                if let Ok(meta) = std::fs::metadata(&file) {
                    let mut perms = meta.permissions();
                    perms.set_readonly(true);
                    let _ = std::fs::set_permissions(&file, perms);
                }
            }
        }
    }
}

/// The text of the entry `name` of the archive at `path`, without unpacking anything else
/// (errors name the archive; a missing entry is "the archive has no NAME").
pub fn entry_text(path: &Path, name: &str) -> Result<String> {
    let file = std::fs::File::open(path).map_err(|e| cannot_open(path, e))?;
    let mut zip = zip::ZipArchive::new(std::io::BufReader::new(file))
        .map_err(|e| file_error(path, format!("not a zip archive: {e}")))?;
    let mut entry = zip
        .by_name(name)
        .map_err(|_| file_error(path, format!("the archive has no {name}")))?;
    let mut text = String::new();
    entry
        .read_to_string(&mut text)
        .map_err(|e| file_error(path, format!("cannot read entry {name}: {e}")))?;
    Ok(text)
}

/// Extracts every entry of the archive read from `reader` into `dir`, refusing absolute
/// paths, `..` and control characters in entry names; errors name `path`.
pub fn extract_from<R: Read + Seek>(reader: R, path: &Path, dir: &Path) -> Result<()> {
    extract_selected(reader, path, dir, ALL.wanted).map(drop)
}

/// The entry name with `/` separators and no `.` parts, or an error if it is unsafe.
fn checked_name(name: &str, path: &Path) -> Result<String> {
    let rel = Path::new(name);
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
    let parts: Vec<_> = rel
        .components()
        .filter_map(|c| match c {
            Component::Normal(p) => Some(p.to_string_lossy()),
            _ => None,
        })
        .collect();
    Ok(parts.join("/"))
}

/// Extracts the entries that `wanted` selects (every name is checked) and returns what was
/// written, a later entry of the same name replacing an earlier one.
fn extract_selected<R: Read + Seek>(
    reader: R,
    path: &Path,
    dir: &Path,
    wanted: fn(&str) -> bool,
) -> Result<Vec<Item>> {
    let mut zip = zip::ZipArchive::new(reader)
        .map_err(|e| file_error(path, format!("not a zip archive: {e}")))?;
    let mut items: Vec<Item> = Vec::new();
    let mut index: HashMap<String, usize> = HashMap::new();
    for i in 0..zip.len() {
        let mut entry = zip
            .by_index(i)
            .map_err(|e| file_error(path, format!("corrupt zip entry {i}: {e}")))?;
        let name = entry.name().to_string();
        let rel = checked_name(&name, path)?;
        if rel.is_empty() || rel == LISTING || !wanted(&rel) {
            continue;
        }
        // errors name the archive and the entry, not the temporary directory
        let cannot =
            |e: std::io::Error| file_error(path, format!("cannot extract entry {name:?}: {e}"));
        let target = dir.join(&rel);
        let item = if entry.is_dir() {
            std::fs::create_dir_all(&target).map_err(cannot)?;
            Item::Dir(rel.clone())
        } else {
            if let Some(parent) = target.parent() {
                std::fs::create_dir_all(parent).map_err(cannot)?;
            }
            let mut file = Hashing {
                inner: std::fs::File::create(&target).map_err(cannot)?,
                hasher: blake3::Hasher::new(),
            };
            // the zip reader checks the entry's CRC-32 at its end
            let size = std::io::copy(&mut entry, &mut file)
                .map_err(|e| file_error(path, format!("cannot read entry {name}: {e}")))?;
            Item::File {
                path: rel.clone(),
                size,
                hash: file.hasher.finalize().to_hex().to_string(),
            }
        };
        match index.get(&rel) {
            Some(&k) => items[k] = item,
            None => {
                index.insert(rel, items.len());
                items.push(item);
            }
        }
    }
    Ok(items)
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

    const SOME: Selection = Selection {
        tag: "some",
        wanted: |n| n == "keep.txt" || n.starts_with("kept/"),
    };

    /// The cache folder of an archive file holding `entries`, and the archive.
    fn cached(cache: &Path, file: &Path, entries: &[(&str, &[u8])]) -> (Archive, Unpacked) {
        std::fs::write(file, archive(entries)).unwrap();
        let a = Archive::read(file).unwrap();
        let u = a.unpack(&SOME, &Cache::Dir(cache.to_path_buf())).unwrap();
        (a, u)
    }

    fn names(dir: &Path) -> Vec<String> {
        let mut n: Vec<String> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        n.sort();
        n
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

    #[test]
    fn only_the_selected_entries_are_unpacked_and_unsafe_names_are_refused_anywhere() {
        let tmp = tempfile::tempdir().unwrap();
        let file = tmp.path().join("x.fmu");
        let entries: &[(&str, &[u8])] = &[
            ("keep.txt", b"1"),
            ("./kept/a.txt", b"2"),
            ("skip.txt", b"3"),
            ("other/b.txt", b"4"),
        ];
        let (_, u) = cached(&tmp.path().join("cache"), &file, entries);
        assert_eq!(names(u.path()), [LISTING, "keep.txt", "kept"]);
        assert_eq!(std::fs::read(u.path().join("kept/a.txt")).unwrap(), b"2");
        // an unsafe name is refused even in an entry that would be skipped
        std::fs::write(&file, archive(&[("keep.txt", b"1"), ("../skip", b"x")])).unwrap();
        let e = Archive::read(&file)
            .unwrap()
            .unpack(&SOME, &Cache::Off)
            .unwrap_err()
            .to_string();
        assert!(e.contains("refusing unsafe entry name \"../skip\""), "{e}");
    }

    #[test]
    fn a_changed_archive_at_the_same_path_and_time_gets_its_own_folder() {
        let tmp = tempfile::tempdir().unwrap();
        let cache = tmp.path().join("cache");
        let file = tmp.path().join("x.fmu");
        let (a1, u1) = cached(&cache, &file, &[("keep.txt", b"old binary")]);
        let stamp = std::fs::metadata(&file).unwrap().modified().unwrap();
        std::fs::write(&file, archive(&[("keep.txt", b"new binary")])).unwrap();
        // the same path and modification time, as after a copy that keeps time stamps
        let f = std::fs::File::options().write(true).open(&file).unwrap();
        f.set_modified(stamp).unwrap();
        drop(f);
        let a2 = Archive::read(&file).unwrap();
        let u2 = a2.unpack(&SOME, &Cache::Dir(cache.clone())).unwrap();
        assert_ne!(a1.hash(), a2.hash());
        assert!(u1.is_cached() && u2.is_cached());
        assert_ne!(u1.path(), u2.path());
        assert_eq!(
            std::fs::read(u2.path().join("keep.txt")).unwrap(),
            b"new binary"
        );
        assert_eq!(
            std::fs::read(u1.path().join("keep.txt")).unwrap(),
            b"old binary",
            "the old folder, which a run may still use, is left as it was"
        );
    }

    #[test]
    fn a_damaged_cache_folder_is_left_alone_and_the_next_generation_used() {
        let tmp = tempfile::tempdir().unwrap();
        let cache = tmp.path().join("cache");
        let file = tmp.path().join("x.fmu");
        let entries: &[(&str, &[u8])] = &[("keep.txt", b"binary"), ("kept/r.txt", b"data")];
        let (a, first) = cached(&cache, &file, entries);
        let first = first.path().to_path_buf();
        let damage: [&dyn Fn(&Path); 4] = [
            // the binary missing
            &|d| std::fs::remove_file(d.join("keep.txt")).unwrap(),
            // truncated
            &|d| std::fs::write(d.join("keep.txt"), b"bin").unwrap(),
            // a folder missing
            &|d| std::fs::remove_dir_all(d.join("kept")).unwrap(),
            // the listing missing (an unpack that never finished)
            &|d| std::fs::remove_file(d.join(LISTING)).unwrap(),
        ];
        let mut dirs = vec![first];
        for (k, harm) in damage.iter().enumerate() {
            let last = dirs.last().unwrap().clone();
            let f = last.join("keep.txt");
            if f.exists() {
                let mut p = std::fs::metadata(&f).unwrap().permissions();
                #[allow(clippy::permissions_set_readonly_false)]
                p.set_readonly(false);
                std::fs::set_permissions(&f, p).unwrap();
            }
            harm(&last);
            let u = a.unpack(&SOME, &Cache::Dir(cache.clone())).unwrap();
            assert_eq!(std::fs::read(u.path().join("keep.txt")).unwrap(), b"binary");
            assert_eq!(std::fs::read(u.path().join("kept/r.txt")).unwrap(), b"data");
            assert!(!dirs.contains(&u.path().to_path_buf()), "damage {k} unseen");
            if k + 1 < GENERATIONS as usize {
                assert!(u.is_cached(), "damage {k}");
                dirs.push(u.path().to_path_buf());
            } else {
                assert!(!u.is_cached(), "after every generation: privately");
            }
        }
        // nothing was deleted: another run may be using any of them
        assert_eq!(
            names(&cache),
            [0, 1, 2, 3].map(|g| match g {
                0 => format!("{}-some", a.hash()),
                g => format!("{}-some.{g}", a.hash()),
            })
        );
    }

    #[test]
    fn concurrent_unpacks_of_one_archive_share_one_folder_and_leave_no_partial_one() {
        let tmp = tempfile::tempdir().unwrap();
        let cache = tmp.path().join("cache");
        let file = tmp.path().join("x.fmu");
        let big = vec![7u8; 1 << 20];
        std::fs::write(&file, archive(&[("keep.txt", &big), ("kept/r", b"r")])).unwrap();
        let dirs: Vec<PathBuf> = std::thread::scope(|s| {
            let handles: Vec<_> = (0..8)
                .map(|_| {
                    s.spawn(|| {
                        let u = Archive::read(&file)
                            .unwrap()
                            .unpack(&SOME, &Cache::Dir(cache.clone()))
                            .unwrap();
                        assert!(u.is_cached());
                        assert_eq!(std::fs::read(u.path().join("keep.txt")).unwrap(), big);
                        u.path().to_path_buf()
                    })
                })
                .collect();
            handles.into_iter().map(|h| h.join().unwrap()).collect()
        });
        assert!(dirs.iter().all(|d| d == &dirs[0]), "{dirs:?}");
        assert_eq!(names(&cache).len(), 1, "{:?}", names(&cache));
    }

    #[test]
    fn an_unwritable_cache_location_unpacks_privately() {
        let tmp = tempfile::tempdir().unwrap();
        let file = tmp.path().join("x.fmu");
        std::fs::write(&file, archive(&[("keep.txt", b"1")])).unwrap();
        // under a regular file: no folder can be made there, not even by root
        let blocked = tmp.path().join("x.fmu").join("cache");
        let a = Archive::read(&file).unwrap();
        let u = a.unpack(&SOME, &Cache::Dir(blocked)).unwrap();
        assert!(!u.is_cached());
        assert_eq!(std::fs::read(u.path().join("keep.txt")).unwrap(), b"1");
        let private = u.path().to_path_buf();
        drop(u);
        assert!(!private.exists(), "a private unpack is removed after use");
        // and the cache off
        let u = a.unpack(&SOME, &Cache::Off).unwrap();
        assert!(!u.is_cached() && u.path().join("keep.txt").exists());
    }

    #[test]
    fn cached_files_are_read_only_on_unix() {
        let tmp = tempfile::tempdir().unwrap();
        let (_, u) = cached(
            &tmp.path().join("cache"),
            &tmp.path().join("x.fmu"),
            &[("kept/r.txt", b"r")],
        );
        let readonly = std::fs::metadata(u.path().join("kept/r.txt"))
            .unwrap()
            .permissions()
            .readonly();
        assert_eq!(readonly, cfg!(unix));
    }

    #[test]
    fn the_cache_folder_comes_from_the_variable_then_xdg_then_home() {
        let p = |s: &str| Some(PathBuf::from(s));
        let home = p("/home/u/.cache");
        assert_eq!(
            Cache::choose(Some("off".into()), None, home.clone()),
            Cache::Off
        );
        assert_eq!(
            Cache::choose(Some("/c".into()), p("/x"), home.clone()),
            Cache::Dir("/c".into())
        );
        let rel = Cache::choose(Some("rel".into()), None, None);
        assert_eq!(
            rel,
            Cache::Dir(std::env::current_dir().unwrap().join("rel"))
        );
        assert_eq!(
            Cache::choose(None, p("/x"), home.clone()),
            Cache::Dir("/x/cosim/fmu".into())
        );
        // a relative XDG_CACHE_HOME is ignored, as the XDG specification says
        assert_eq!(
            Cache::choose(None, p("x"), home.clone()),
            Cache::Dir("/home/u/.cache/cosim/fmu".into())
        );
        assert_eq!(Cache::choose(None, None, None), Cache::Off);
    }

    #[test]
    fn entry_text_reads_one_entry_and_names_a_missing_one() {
        let tmp = tempfile::tempdir().unwrap();
        let file = tmp.path().join("x.fmu");
        std::fs::write(&file, archive(&[("modelDescription.xml", b"<x/>")])).unwrap();
        assert_eq!(entry_text(&file, "modelDescription.xml").unwrap(), "<x/>");
        let e = entry_text(&file, "other.xml").unwrap_err().to_string();
        assert!(e.ends_with("x.fmu: the archive has no other.xml"), "{e}");
    }
}
