//! Helpers shared by the integration tests that drive the `boomsim` binary.
#![allow(dead_code)] // each test file uses its own share

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The repository's root.
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// The shipped system (built by scripts/package.sh).
pub fn ssp() -> PathBuf {
    let p = root().join("target/systems/boom-pumping.ssp");
    assert!(
        p.exists(),
        "{} is missing: run scripts/package.sh first",
        p.display()
    );
    p
}

/// Runs `boomsim` with `args` in the repository's root.
pub fn boomsim(args: &[&str]) -> Output {
    boomsim_env(args, &[])
}

/// Runs `boomsim` with `args` in the repository's root, `env` added to its environment.
pub fn boomsim_env(args: &[&str], env: &[(&str, &str)]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_boomsim"))
        .current_dir(root())
        .args(args)
        .envs(env.iter().copied())
        .output()
        .unwrap()
}

/// `boomsim args` succeeds (else the test fails with its stderr); its output.
pub fn succeeds(args: &[&str]) -> Output {
    let o = boomsim(args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    o
}

/// `boomsim args` fails with `want` on one line of stderr.
pub fn fails(args: &[&str], want: &str) {
    let o = boomsim(args);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success(), "expected failure: {args:?}");
    assert!(
        err.contains(want),
        "{args:?}: stderr lacks {want:?}:\n{err}"
    );
    assert_eq!(err.trim().lines().count(), 1, "one line: {err}");
}
