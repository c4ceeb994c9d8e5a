#!/usr/bin/env bash
# Runs every test: installs what is missing (scripts/setup.sh), checks formatting and
# lints, runs the Rust tests, packs the FMUs and runs the Python tests in standard tools.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
bash scripts/setup.sh
echo "== cargo fmt --check" >&2
cargo fmt --all -- --check
echo "== cargo clippy" >&2
cargo clippy --workspace --all-targets --quiet -- -D warnings
echo "== cargo test" >&2
cargo test --workspace --quiet
echo "== package FMUs" >&2
bash scripts/package.sh
echo "== pytest (fmpy)" >&2
.venv/bin/python -m pytest -q tests
