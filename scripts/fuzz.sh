#!/usr/bin/env bash
# Runs the fuzz targets (cargo fuzz on the stable toolchain, --sanitizer none) from their
# corpora, each for SECONDS, and prints one line per target: executions, executions per
# second, corpus size, findings (crash/timeout/oom artifacts in fuzz/artifacts/<target>/).
# Exits 1 if any target found something.
# A target's corpus is two things in the tree: fuzz/corpus/<target>/ holds the seeds
# (seed-*, scripts/fuzz_seeds.sh) and the inputs of earlier findings (regression-*) as
# files; fuzz/corpus/<target>.tar.xz holds the inputs the fuzzer found (minimised), flat,
# unpacked into a temporary folder for the run (thousands of small files, kept out of the
# tracked tree).
# Usage: scripts/fuzz.sh [--keep] [SECONDS] [TARGET ...]   (default 15 s, every target;
#   FUZZ_PARALLEL targets at a time, default the number of cores)
#   --build-only: the instrumented build and nothing else (scripts/test.sh starts it early)
#   --keep: the new inputs are packed into fuzz/corpus/<target>.tar.xz after the run (else
#   they stay in the temporary folder: a smoke run reads the corpus and leaves the tree as
#   it was)
#   --unpack DIR / --pack DIR: every target's archive unpacked into DIR/<target>, or packed
#   again from there (for `cargo fuzz cmin` by hand: unpack, minimise DIR/<target>, pack)
#   CI smoke: scripts/fuzz.sh 10; the long runs (docs/development.md): scripts/fuzz.sh --keep 600 TARGET
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
CALLER="$PWD"
cd "$ROOT"
# the archive of a target's found inputs: unpacked into a folder, packed from one (every
# file but the seeds and regressions, sorted, no times or owners: the same inputs give the
# same bytes)
unpack_corpus() { # TARGET DIR
  mkdir -p "$2"
  [ ! -f "fuzz/corpus/$1.tar.xz" ] || tar -xJf "fuzz/corpus/$1.tar.xz" -C "$2"
}
pack_corpus() { # TARGET DIR
  local out="fuzz/corpus/$1.tar.xz"
  find "$2" -maxdepth 1 -type f ! -name 'seed-*' ! -name 'regression-*' -printf '%f\n' |
    LC_ALL=C sort |
    tar --owner=0 --group=0 --numeric-owner --mtime=@0 --format=gnu -C "$2" -cf - -T - |
    xz -9 -T1 >"$out.partial"
  mv "$out.partial" "$out"
}
case "${1:-}" in
  --unpack | --pack)
    [ $# -eq 2 ] || { echo "usage: scripts/fuzz.sh $1 DIR" >&2; exit 2; }
    case "$2" in /*) DIR="$2" ;; *) DIR="$CALLER/$2" ;; esac
    set -- "$1" "$DIR"
    # every target: its archive unpacked, or its folder in DIR packed
    for t in $(cargo fuzz list --fuzz-dir fuzz); do
      if [ "$1" = --unpack ]; then
        unpack_corpus "$t" "$2/$t"
      elif [ -d "$2/$t" ]; then
        pack_corpus "$t" "$2/$t"
      else
        continue
      fi
      echo "fuzz ${1#--} $t: $(find "$2/$t" -maxdepth 1 -type f | wc -l) inputs" >&2
    done
    exit 0
    ;;
esac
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
  local found="$SCRATCH/corpus/$t"
  unpack_corpus "$t" "$found"
  # libFuzzer writes new inputs into the first folder: the unpacked archive with --keep,
  # else a folder of their own
  local dirs=("$found" "fuzz/corpus/$t")
  [ -n "$KEEP" ] || { mkdir -p "$SCRATCH/new/$t"; dirs=("$SCRATCH/new/$t" "${dirs[@]}"); }
  # -timeout: one input may take at most 10 s; -rss_limit_mb: 2 GB
  cargo fuzz run --sanitizer none --codegen-units 16 --fuzz-dir fuzz "$t" "${dirs[@]}" -- \
      -max_total_time="$SECONDS_EACH" -timeout=10 -rss_limit_mb=2048 \
      -print_final_stats=1 >"$log" 2>&1 || status=1
  local runs speed corpus artifacts
  runs=$(grep -oE '^Done [0-9]+ runs' "$log" | grep -oE '[0-9]+' || echo 0)
  speed=$(grep -oE 'stat::average_exec_per_sec: *[0-9]+' "$log" | grep -oE '[0-9]+$' || echo 0)
  corpus=$(($(ls "$found" | wc -l) + $(ls "fuzz/corpus/$t" | wc -l)))
  [ -z "$KEEP" ] || pack_corpus "$t" "$found"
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
