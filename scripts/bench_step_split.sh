#!/usr/bin/env bash
# Where a communication step of the shipped system goes: `boomsim run` over
# STOP seconds (default 300) with two outputs recorded, sampled by `perf record` at 20 kHz
# on a build with symbols (its own target folder, /tmp/boomsim-prof by default), and the
# samples' self time summed by kind:
#   - the FMUs' own work: model code of the two FMUs and the maths library (sin, cos, …);
#   - the value transfers: the FMUs' FMI layer (fmi2_export: fmi2Get/SetReal; fmu_export: the
#     value store) and the master's calls of them (get_real, set_real, transfer, sample_with);
#   - the master's bookkeeping: the rest of boomsim (stepping, recording, CSV, start-up);
#   - the C library (memory copies, allocation) and the kernel (I/O, page faults).
# Needs linux-perf (apt-get install linux-perf). Usage: scripts/bench_step_split.sh [STOP]
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
STOP="${1:-300}"
PROF="${BOOMSIM_PROF_TARGET:-/tmp/boomsim-prof}"
CARGO_PROFILE_RELEASE_DEBUG=1 CARGO_TARGET_DIR="$PROF" cargo build --release --quiet \
  -p fmu-boom -p fmu-pipeline-force -p orchestrator
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
python3 scripts/pack_fmu.py modelDescription/Boom.xml "$PROF/release/libfmu_boom.so" fmu-boom/documentation "$tmp/Boom.fmu" >/dev/null
python3 scripts/pack_fmu.py modelDescription/PipelineForce.xml "$PROF/release/libfmu_pipeline_force.so" fmu-pipeline-force/documentation "$tmp/PipelineForce.fmu" >/dev/null
python3 scripts/pack_ssp.py systems/boom-pumping "$tmp/sys.ssp" "$tmp/PipelineForce.fmu" "$tmp/Boom.fmu" >/dev/null
COSIM_FMU_CACHE="$tmp/cache" "$PROF/release/boomsim" run "$tmp/sys.ssp" --stop-time 0.01 --out "$tmp/warm.csv" >/dev/null 2>&1
COSIM_FMU_CACHE="$tmp/cache" perf record -q -F 20000 -o "$tmp/perf.data" "$PROF/release/boomsim" run "$tmp/sys.ssp" \
  --stop-time "$STOP" --output boom.tip_mid,boom.tip_upper --out "$tmp/out.csv" 2>/dev/null
perf report -i "$tmp/perf.data" --no-children --sort dso,symbol --stdio 2>/dev/null | python3 -c '
import re, sys
kinds = {"FMUs own work": 0.0, "value transfers": 0.0, "master bookkeeping": 0.0, "C library": 0.0, "kernel": 0.0, "other": 0.0}
transfer = re.compile(r"fmi2_export::(instance::(get|set)|state)|fmu_export::variables|fmi2(Get|Set)(Real|Integer|Boolean|String)|Instance::(get|set)_real|Simulation::(transfer|sample_with)|Fmi2Binding::fmi2(Get|Set)")
for line in sys.stdin:
    m = re.match(r"\s+([0-9.]+)%\s+(\S+)\s+\[.\]\s+(.*)", line)
    if not m:
        continue
    share, dso, sym = float(m.group(1)), m.group(2), m.group(3)
    if transfer.search(sym):
        kinds["value transfers"] += share
    elif dso in ("Boom.so", "PipelineForce.so", "libm.so.6"):
        kinds["FMUs own work"] += share
    elif dso == "boomsim":
        kinds["master bookkeeping"] += share
    elif dso.startswith("libc"):
        kinds["C library"] += share
    elif "kernel" in dso:
        kinds["kernel"] += share
    else:
        kinds["other"] += share
print("| part of a step | share of the samples |")
print("|---|---|")
for k, v in kinds.items():
    print(f"| {k} | {v:.1f} % |")
'
