#!/usr/bin/env bash
# Builds the release cdylibs and writes the FMUs to target/fmu/ (Boom.fmu; PipelineForce.fmu
# once that crate exports an FMU). Usage: scripts/package.sh
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
cargo build --release --quiet -p fmu-boom
python3 scripts/pack_fmu.py modelDescription/Boom.xml target/release/libfmu_boom.so \
  fmu-boom/documentation target/fmu/Boom.fmu
