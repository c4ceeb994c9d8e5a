#!/usr/bin/env bash
# Runs every test: installs what is missing (scripts/setup.sh, every job), checks formatting
# and lints, packs the two-platform FMUs, the SSP and the Windows release folder
# (scripts/package.sh --windows: the Windows tests run them under Wine), runs the Rust tests
# and the Python tests in standard tools (fmpy, libcosimpy, pythonfmu). The Rust tests run
# on the release build (cargo test --release): the code that ships, with the workspace's
# overflow checks on (Cargo.toml), and no second build of every dependency in the debug
# profile. The tests' unpacked FMUs are cached in target/fmu-cache (COSIM_FMU_CACHE), not in
# the user's cache.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
# each phase's wall time, printed as it ends (bash's SECONDS)
PHASE=""; PHASE_START=$SECONDS
phase() {
  [ -z "$PHASE" ] || echo "== $PHASE: $((SECONDS - PHASE_START)) s (at $SECONDS s)" >&2
  PHASE="$1"; PHASE_START=$SECONDS
  [ -z "$1" ] || echo "== $1" >&2
}
phase "setup"
bash scripts/setup.sh test
export COSIM_FMU_CACHE="$ROOT/target/fmu-cache"
phase "cargo fmt --check"
cargo fmt --all -- --check
phase "cargo clippy"
cargo clippy --workspace --all-targets --quiet -- -D warnings
phase "package FMUs, the system and the Windows release folder (the tests load them)"
bash scripts/package.sh --windows
# The instrumented fuzz build (about 3 minutes of both cores) runs beside the tests, which
# leave a core idle much of the time; its log is fuzz/target/build.log, the smoke runs last.
mkdir -p fuzz/target
bash scripts/fuzz.sh --build-only >fuzz/target/build.log 2>&1 &
FUZZ_BUILD=$!
phase "cargo test --release"
cargo test --release --workspace --quiet
# two workers, each running whole files (--dist loadfile: a file's module fixtures, the Wine
# prefix or a pythonfmu FMU, are built once); the tests mostly wait on one FMU or subprocess
phase "pytest (fmpy), two files at a time"
.venv/bin/python -m pytest -q -n 2 --dist loadfile tests
phase "soak: 10^5 steps, FMU states saved and restored every 25, RSS flat"
bash scripts/soak.sh --ci
phase "fuzz smoke: every target from its corpus, 10 s each, one per core at a time"
cargo fmt --manifest-path fuzz/Cargo.toml -- --check
wait "$FUZZ_BUILD" || { tail -40 fuzz/target/build.log >&2; echo "the fuzz build failed (fuzz/target/build.log)" >&2; exit 1; }
bash scripts/fuzz.sh 10
phase ""
