#!/usr/bin/env bash
# Start-up of `boomsim run` on the shipped system: the wall time of a run with
# --stop-time 0.01 (one step: opening the SSP and the FMUs, instantiating, initialising,
# writing the CSV) against a 30 s run, and the share of the 30 s run that start-up is.
# The two alternate, REPEAT times each (default 15); the median is reported, and the
# fastest run in parentheses (the steadier figure when another process shares the cores).
# The cache of unpacked archives (COSIM_FMU_CACHE) is measured warm (a folder filled by a
# run before), off and cold (an empty cache folder for every run, removed after it), in this
# order and after a sync: the unpacks of the last two slow the fsync of the CSVs that follow.
# The two runs write CSVs of their own: a short run that replaced the long run's 1 MB CSV
# would pay for freeing it (about 3 ms here).
# usage: scripts/bench_startup.sh [REPEAT]   (after scripts/package.sh; BOOMSIM=path times
#        another boomsim binary on the same system, e.g. a build from before a change)
set -euo pipefail
[ -n "${EPOCHREALTIME:-}" ] || { echo "bench_startup: needs bash 5 (EPOCHREALTIME)" >&2; exit 1; }
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
REPEAT="${1:-15}"
BOOMSIM="${BOOMSIM:-target/release/boomsim}"
SYSTEM=target/systems/boom-pumping.ssp
[ -x "$BOOMSIM" ] && [ -f "$SYSTEM" ] || { echo "bench_startup: run scripts/package.sh first" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# the wall time in microseconds of one run: run_us CACHE STOP (bash's clock, not `date`:
# two forks of `date` would add about 2 ms to every figure)
run_us() {
  local t0=${EPOCHREALTIME/[.,]/}
  COSIM_FMU_CACHE="$1" "$BOOMSIM" run "$SYSTEM" --stop-time "$2" --out "$tmp/out-$2.csv"
  local t1=${EPOCHREALTIME/[.,]/}
  echo $((t1 - t0))
}

# "MEDIAN MIN" in ms of the microsecond figures on stdin
stats() {
  sort -n | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)] / 1000, a[1] / 1000}'
}

echo "boomsim run $SYSTEM: wall time, median (fastest) of $REPEAT runs, $(nproc) cores"
printf '%-5s %22s %22s %16s\n' cache "--stop-time 0.01 (ms)" "--stop-time 30 (ms)" "start-up share"
for mode in warm off cold; do
  cache=$mode
  [ "$mode" = warm ] && cache="$tmp/warm" && run_us "$cache" 0.01 >/dev/null
  : >"$tmp/short" && : >"$tmp/long"
  sync
  for ((i = 0; i < REPEAT; i++)); do
    for stop in 0.01 30; do
      [ "$mode" = cold ] && cache="$tmp/cold"
      [ "$stop" = 30 ] && file="$tmp/long" || file="$tmp/short"
      run_us "$cache" "$stop" >>"$file"
      [ "$mode" = cold ] && rm -rf "$tmp/cold"
    done
  done
  read -r short short_min < <(stats <"$tmp/short")
  read -r long long_min < <(stats <"$tmp/long")
  awk -v m="$mode" -v s="$short" -v sm="$short_min" -v l="$long" -v lm="$long_min" 'BEGIN {
    printf "%-5s %22s %22s %16s\n", m, sprintf("%.1f (%.1f)", s, sm), sprintf("%.1f (%.1f)", l, lm),
      sprintf("%.0f%% (%.0f%%)", 100 * s / l, 100 * sm / lm) }'
done
