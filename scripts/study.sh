#!/usr/bin/env bash
# The main job on the paper's default case. Until `boomsim study` exists (issue 5), this
# builds the FMUs and prints the Boom model's figures for the default case: modes of both
# mass models, the bound under a reference interval load, the held-input bound against the
# communication step.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
bash scripts/package.sh
cargo run --release --quiet -p fmu-boom --example boom_case
