#!/usr/bin/env bash
# Runs every test: installs what is missing (scripts/setup.sh), checks formatting and
# lints, packs the FMUs and the SSP, runs the Rust tests and the Python tests in standard
# tools (fmpy, libcosimpy, pythonfmu).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
bash scripts/setup.sh
echo "== cargo fmt --check" >&2
cargo fmt --all -- --check
echo "== cargo clippy" >&2
cargo clippy --workspace --all-targets --quiet -- -D warnings
echo "== package FMUs and the system (the orchestrator's tests load them)" >&2
bash scripts/package.sh
echo "== cargo test" >&2
cargo test --workspace --quiet
echo "== pytest (fmpy)" >&2
.venv/bin/python -m pytest -q tests
echo "== soak: 10^5 steps, FMU states saved and restored every 25, RSS flat (issue 14)" >&2
bash scripts/soak.sh --ci
echo "== fuzz smoke: every target from its corpus, 10 s each (issue 14)" >&2
cargo fmt --manifest-path fuzz/Cargo.toml -- --check
bash scripts/fuzz.sh 10
