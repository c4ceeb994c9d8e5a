#!/usr/bin/env bash
# Start-up of `boomsim run` on the shipped system (issue 21): the wall time of a run with
# --stop-time 0.01 (one step: opening the SSP and the FMUs, instantiating, initialising,
# writing the CSV) against a 30 s run, and the share of the 30 s run that start-up is.
# The two alternate, REPEAT times each (default 15); the median is reported, and the
# fastest run in parentheses (the steadier figure when another process shares the cores).
# The cache of unpacked archives (BOOMSIM_FMU_CACHE) is measured off, cold (an empty cache
# folder for every run) and warm (a folder filled by a run before).
# usage: scripts/bench_startup.sh [REPEAT]   (after scripts/package.sh; BOOMSIM=path times
#        another boomsim binary on the same system, e.g. a build from before a change)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
REPEAT="${1:-15}"
BOOMSIM="${BOOMSIM:-target/release/boomsim}"
SYSTEM=target/systems/boom-pumping.ssp
[ -x "$BOOMSIM" ] && [ -f "$SYSTEM" ] || { echo "bench_startup: run scripts/package.sh first" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# the wall time in microseconds of one run: run_us CACHE STOP
run_us() {
  local t0 t1
  t0=$(date +%s%N)
  BOOMSIM_FMU_CACHE="$1" "$BOOMSIM" run "$SYSTEM" --stop-time "$2" --out "$tmp/out.csv"
  t1=$(date +%s%N)
  echo $(((t1 - t0) / 1000))
}

# "MEDIAN MIN" in ms of the microsecond figures on stdin
stats() {
  sort -n | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)] / 1000, a[1] / 1000}'
}

echo "boomsim run $SYSTEM: wall time, median (fastest) of $REPEAT runs, $(nproc) cores"
printf '%-5s %22s %22s %16s\n' cache "--stop-time 0.01 (ms)" "--stop-time 30 (ms)" "start-up share"
for mode in off cold warm; do
  cache=$mode
  [ "$mode" = warm ] && cache="$tmp/warm" && run_us "$cache" 0.01 >/dev/null
  : >"$tmp/short" && : >"$tmp/long"
  for ((i = 0; i < REPEAT; i++)); do
    [ "$mode" = cold ] && cache="$tmp/cold-$i-short"
    run_us "$cache" 0.01 >>"$tmp/short"
    [ "$mode" = cold ] && cache="$tmp/cold-$i-long"
    run_us "$cache" 30 >>"$tmp/long"
  done
  read -r short short_min < <(stats <"$tmp/short")
  read -r long long_min < <(stats <"$tmp/long")
  awk -v m="$mode" -v s="$short" -v sm="$short_min" -v l="$long" -v lm="$long_min" 'BEGIN {
    printf "%-5s %22s %22s %16s\n", m, sprintf("%.1f (%.1f)", s, sm), sprintf("%.1f (%.1f)", l, lm),
      sprintf("%.0f%% (%.0f%%)", 100 * s / l, 100 * sm / lm) }'
done
