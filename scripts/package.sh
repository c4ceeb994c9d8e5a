#!/usr/bin/env bash
# Builds the release cdylibs and boomsim, writes the FMUs to target/fmu/ (Boom.fmu and
# PipelineForce.fmu) and the system to target/systems/boom-pumping.ssp. Usage: scripts/package.sh
# With the Windows toolchain (scripts/setup.sh installs it; scripts/build_windows.sh) the FMUs
# carry binaries/win64/<id>.dll beside binaries/linux64/<id>.so, and target/win64/ is the
# Windows release folder: bin/boomsim.exe, systems/boom-pumping.ssp, fmu/*.fmu. Without it
# the FMUs are linux64 only (and target/win64/ is removed, as it would be stale).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
cargo build --release --quiet -p fmu-boom -p fmu-pipeline-force -p orchestrator
BOOM_DLL=() PF_DLL=()
if bash scripts/build_windows.sh --check; then
  bash scripts/build_windows.sh
  WIN="$(bash scripts/build_windows.sh --dir)"
  BOOM_DLL=("$WIN/fmu_boom.dll") PF_DLL=("$WIN/fmu_pipeline_force.dll")
else
  echo "package: no Windows toolchain (bash scripts/setup.sh installs it): built linux64 only" >&2
fi
python3 scripts/pack_fmu.py modelDescription/Boom.xml target/release/libfmu_boom.so \
  fmu-boom/documentation target/fmu/Boom.fmu "${BOOM_DLL[@]}"
python3 scripts/pack_fmu.py modelDescription/PipelineForce.xml target/release/libfmu_pipeline_force.so \
  fmu-pipeline-force/documentation target/fmu/PipelineForce.fmu "${PF_DLL[@]}"
python3 scripts/pack_ssp.py systems/boom-pumping target/systems/boom-pumping.ssp \
  target/fmu/PipelineForce.fmu target/fmu/Boom.fmu
if [ ${#BOOM_DLL[@]} -eq 0 ]; then
  rm -rf target/win64
  exit 0
fi
# the Windows release folder, assembled beside and renamed into place
rm -rf target/win64.partial
mkdir -p target/win64.partial/bin target/win64.partial/systems target/win64.partial/fmu
cp "$WIN/boomsim.exe" target/win64.partial/bin/
cp target/systems/boom-pumping.ssp target/win64.partial/systems/
cp target/fmu/Boom.fmu target/fmu/PipelineForce.fmu target/win64.partial/fmu/
rm -rf target/win64
mv target/win64.partial target/win64
echo "wrote target/win64 (bin/boomsim.exe, systems/boom-pumping.ssp, fmu/)"
