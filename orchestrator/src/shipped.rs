//! Where the shipped system is: the `boom-pumping.ssp` that `scripts/package.sh` builds,
//! which `boomsim study`, `envelope` and `nonlinear` use when no system is given.

use std::path::PathBuf;

/// The shipped system: `../systems/boom-pumping.ssp` beside the `boomsim` executable
/// (`target/release/boomsim` → `target/systems/`), else `target/systems/` of the current
/// directory.
pub fn default_system() -> PathBuf {
    let beside = std::env::current_exe().ok().and_then(|e| {
        e.parent()
            .and_then(|d| d.parent())
            .map(|t| t.join("systems").join("boom-pumping.ssp"))
    });
    match beside {
        Some(p) if p.exists() => p,
        _ => PathBuf::from("target/systems/boom-pumping.ssp"),
    }
}
