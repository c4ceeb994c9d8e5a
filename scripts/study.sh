#!/usr/bin/env bash
# The main job: the study on the paper's default case. Installs what is missing, builds the
# FMUs, the system and boomsim, then runs `boomsim study` into results/default-study
# (replaced if it is a previous study). Extra arguments go to `boomsim study`.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
bash scripts/setup.sh
bash scripts/package.sh
mkdir -p results
target/release/boomsim study --out results/default-study "$@"
echo "report: results/default-study/report.md" >&2
