#!/usr/bin/env bash
# Benchmark: per-step cost of the shipped system with and without recording
# every output (cosim/examples/record_cost.rs). After scripts/package.sh.
# Usage: scripts/bench_output.sh [STEPS] [REPEATS]   (default 10^4 steps, best of 5)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
cargo build --release --quiet -p cosim --example record_cost
exec target/release/examples/record_cost "$@"
