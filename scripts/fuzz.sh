#!/usr/bin/env bash
# Runs the fuzz targets (cargo fuzz on the stable toolchain, --sanitizer none) from their
# corpora in fuzz/corpus/<target>, each for SECONDS, and prints one line per target:
# executions, executions per second, corpus size, findings (crash/timeout/oom artifacts in
# fuzz/artifacts/<target>/). Exits 1 if any target found something.
# Usage: scripts/fuzz.sh [--keep] [SECONDS] [TARGET ...]   (default 15 s, every target;
#   FUZZ_PARALLEL targets at a time, default the number of cores)
#   --build-only: the instrumented build and nothing else (scripts/test.sh starts it early)
#   --keep: new inputs go into fuzz/corpus/<target> (else into a temporary folder: a smoke
#   run reads the corpus and leaves the tree as it was)
#   CI smoke: scripts/fuzz.sh 10; the long runs of issue 14: scripts/fuzz.sh --keep 600 TARGET
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
KEEP=""; [ "${1:-}" = "--keep" ] && { KEEP=1; shift; }
BUILD_ONLY=""; [ "${1:-}" = "--build-only" ] && { BUILD_ONLY=1; shift; }
SECONDS_EACH="${1:-15}"; shift || true
TARGETS=("$@")
[ ${#TARGETS[@]} -gt 0 ] || mapfile -t TARGETS < <(cargo fuzz list --fuzz-dir fuzz)
# 16 codegen units (cargo fuzz's default is 1): a faster build of all of boomsim's
# dependencies, instrumented (2 min 50 s on 2 cores with the build scripts already built)
cargo fuzz build --sanitizer none --codegen-units 16 --fuzz-dir fuzz
[ -z "$BUILD_ONLY" ] || exit 0
LOGS="$ROOT/fuzz/target/logs"; mkdir -p "$LOGS"
SCRATCH="$(mktemp -d)"; trap 'rm -rf "$SCRATCH"' EXIT
# one target: its log, then one line of figures; non-zero when it found something
fuzz_one() {
  local t="$1" log="$LOGS/$1.log" status=0
  mkdir -p "fuzz/corpus/$t" "fuzz/artifacts/$t"
  # -timeout: one input may take at most 10 s; -rss_limit_mb: 2 GB
  local dirs=("fuzz/corpus/$t")
  [ -n "$KEEP" ] || { mkdir -p "$SCRATCH/$t"; dirs=("$SCRATCH/$t" "fuzz/corpus/$t"); }
  cargo fuzz run --sanitizer none --codegen-units 16 --fuzz-dir fuzz "$t" "${dirs[@]}" -- \
      -max_total_time="$SECONDS_EACH" -timeout=10 -rss_limit_mb=2048 \
      -print_final_stats=1 >"$log" 2>&1 || status=1
  local runs speed corpus artifacts
  runs=$(grep -oE '^Done [0-9]+ runs' "$log" | grep -oE '[0-9]+' || echo 0)
  speed=$(grep -oE 'stat::average_exec_per_sec: *[0-9]+' "$log" | grep -oE '[0-9]+$' || echo 0)
  corpus=$(ls "fuzz/corpus/$t" | wc -l)
  artifacts=$(ls "fuzz/artifacts/$t" | wc -l)
  echo "fuzz $t: ${runs} executions in ${SECONDS_EACH} s (${speed}/s), corpus ${corpus}, findings ${artifacts}" >&2
  if [ "$artifacts" -gt 0 ]; then status=1; grep -E 'panicked|ERROR|SUMMARY' "$log" | head -5 >&2 || true; fi
  return $status
}
# as many targets at a time as the machine has cores (each fuzzer is one process)
PARALLEL="${FUZZ_PARALLEL:-$(nproc)}"
found=0
pids=()
for t in "${TARGETS[@]}"; do
  while [ "$(jobs -rp | wc -l)" -ge "$PARALLEL" ]; do wait -n || found=1; done
  fuzz_one "$t" &
  pids+=($!)
done
for pid in "${pids[@]}"; do wait "$pid" || found=1; done
exit $found
