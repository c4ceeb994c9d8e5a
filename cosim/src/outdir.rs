//! A results directory written atomically: everything goes into a temporary sibling that is
//! renamed into place when complete (a previous directory of the same kind is moved aside
//! first and restored if the move fails), so DIR is complete or absent. A marker file names
//! the kind (the caller names it, e.g. `.study`): an existing DIR is replaced only if it
//! carries the same marker, or with `force`, and never if it is the working directory or
//! contains it.

use crate::error::{file_error, Result};
use std::path::{Path, PathBuf};

/// The directory `out` is written beside.
pub fn parent_of(out: &Path) -> PathBuf {
    match out.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// A results directory being written.
pub struct ResultDir {
    tmp: tempfile::TempDir,
    out: PathBuf,
    marker: &'static str,
    kind: &'static str,
}

impl ResultDir {
    /// Checks `out` (its parent exists; an existing `out` is a directory of this kind — its
    /// `marker` — unless `force`; never the working directory or one of its ancestors) and
    /// opens the temporary sibling. `kind` names it in messages ("study", "envelope").
    pub fn open(
        out: &Path,
        marker: &'static str,
        kind: &'static str,
        force: bool,
    ) -> Result<ResultDir> {
        let parent = parent_of(out);
        if !parent.is_dir() {
            return Err(file_error(
                out,
                format!("the parent directory {} does not exist", parent.display()),
            ));
        }
        if out.exists() {
            let (o, cwd) = (
                std::fs::canonicalize(out),
                std::env::current_dir().and_then(std::fs::canonicalize),
            );
            if let (Ok(o), Ok(cwd)) = (o, cwd) {
                if cwd.starts_with(&o) {
                    return Err(file_error(
                        out,
                        "is the working directory or contains it: choose another --out",
                    ));
                }
            }
            if !out.join(marker).exists() && !force {
                return Err(file_error(
                    out,
                    format!("exists and is not a previous {kind} (use --force to replace it)"),
                ));
            }
            if !out.is_dir() {
                return Err(file_error(out, "exists and is not a directory"));
            }
        }
        let mut builder = tempfile::Builder::new();
        let prefix = format!(".cosim-{kind}-partial-");
        builder.prefix(&prefix);
        // the results directory is as readable as any the user makes (0777 less the umask)
        #[cfg(unix)]
        builder.permissions(std::os::unix::fs::PermissionsExt::from_mode(0o777));
        let tmp = builder.tempdir_in(&parent).map_err(|e| {
            file_error(&parent, format!("cannot create a temporary directory: {e}"))
        })?;
        Ok(ResultDir {
            tmp,
            out: out.to_path_buf(),
            marker,
            kind,
        })
    }

    /// The partial directory being written (for a tool that writes a file there itself).
    pub fn path(&self) -> &Path {
        self.tmp.path()
    }

    /// Writes `name` (a path relative to the directory; its folder must exist).
    pub fn write_bytes(&self, name: &str, bytes: &[u8]) -> Result<()> {
        std::fs::write(self.tmp.path().join(name), bytes)
            .map_err(|e| file_error(self.tmp.path().join(name), e.to_string()))
    }

    /// Writes text.
    pub fn write(&self, name: &str, text: &str) -> Result<()> {
        self.write_bytes(name, text.as_bytes())
    }

    /// Creates a folder in the directory.
    pub fn create_dir(&self, name: &str) -> Result<()> {
        std::fs::create_dir(self.tmp.path().join(name))
            .map_err(|e| file_error(self.tmp.path().join(name), e.to_string()))
    }

    /// Writes the marker and moves the directory into place, replacing a previous one
    /// through a backup sibling that is restored if the move fails.
    pub fn finish(self) -> Result<()> {
        self.write(
            self.marker,
            &format!("a complete {} directory\n", self.kind),
        )?;
        let out = self.out;
        let kept = self.tmp.keep();
        let backup = if out.exists() {
            let b =
                parent_of(&out).join(format!(".cosim-{}-old-{}", self.kind, std::process::id()));
            std::fs::rename(&out, &b).map_err(|e| {
                file_error(
                    &out,
                    format!("cannot move the previous {} aside: {e}", self.kind),
                )
            })?;
            Some(b)
        } else {
            None
        };
        if let Err(e) = std::fs::rename(&kept, &out) {
            if let Some(b) = &backup {
                let _ = std::fs::rename(b, &out);
            }
            let _ = std::fs::remove_dir_all(&kept);
            return Err(file_error(
                &out,
                format!("cannot move the results into place: {e}"),
            ));
        }
        if let Some(b) = backup {
            std::fs::remove_dir_all(&b).map_err(|e| {
                file_error(&b, format!("cannot remove the previous {}: {e}", self.kind))
            })?;
        }
        Ok(())
    }
}
