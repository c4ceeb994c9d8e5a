#!/usr/bin/env bash
# Builds the release cdylibs and boomsim, writes the FMUs to target/fmu/ (Boom.fmu and
# PipelineForce.fmu) and the system to target/systems/boom-pumping.ssp. Usage: scripts/package.sh
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
cargo build --release --quiet -p fmu-boom -p fmu-pipeline-force -p orchestrator
python3 scripts/pack_fmu.py modelDescription/Boom.xml target/release/libfmu_boom.so \
  fmu-boom/documentation target/fmu/Boom.fmu
python3 scripts/pack_fmu.py modelDescription/PipelineForce.xml target/release/libfmu_pipeline_force.so \
  fmu-pipeline-force/documentation target/fmu/PipelineForce.fmu
python3 scripts/pack_ssp.py systems/boom-pumping target/systems/boom-pumping.ssp \
  target/fmu/PipelineForce.fmu target/fmu/Boom.fmu
