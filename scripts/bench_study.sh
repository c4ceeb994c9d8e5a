#!/usr/bin/env bash
# Timings of the default study on this machine: the bounds run, one deterministic run,
# the Monte Carlo per sample and in total, with 1 and 2 jobs (speed-up), the ratio of
# the Monte Carlo to the bounds run, and the uncertainty budget's cost (the study's wall
# time with the budget against without it: the whole study less the budget's own time,
# which the report prints). Usage: scripts/bench_study.sh (after scripts/package.sh)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for jobs in 1 2; do
  start=$(date +%s.%N)
  target/release/boomsim study --jobs "$jobs" --out "$tmp/j$jobs" > /dev/null
  end=$(date +%s.%N)
  whole=$(echo "$end - $start" | bc)
  echo "== --jobs $jobs: whole study $whole s"
  sed -n '/^## Timings/,/^## The case/p' "$tmp/j$jobs/report.md" | grep '^|'
  budget=$(grep -o 'Uncertainty budget ([0-9]* cases beside the study, each a bounds run and a steady state): [0-9.]* s' "$tmp/j$jobs/report.md" | grep -o '[0-9.]* s$' | cut -d' ' -f1)
  echo "uncertainty budget: $budget s of $whole s; with the budget / without it: $(echo "scale=3; $whole / ($whole - $budget)" | bc)"
done
mc1=$(grep "Monte Carlo, .* total" "$tmp/j1/report.md" | cut -d'|' -f3)
mc2=$(grep "Monte Carlo, .* total" "$tmp/j2/report.md" | cut -d'|' -f3)
echo "speed-up from 1 to 2 jobs: $(echo "scale=2; $mc1 / $mc2" | bc)"
b=$(grep "^| bounds run" "$tmp/j1/report.md" | cut -d'|' -f3)
per=$(grep "per sample" "$tmp/j1/report.md" | cut -d'|' -f3)
echo "bounds run / one Monte Carlo sample (1 job): $(echo "scale=2; $b / $per" | bc)"
cmp -s "$tmp/j1/mc_envelope.csv" "$tmp/j2/mc_envelope.csv" && echo "mc_envelope.csv identical for 1 and 2 jobs"
