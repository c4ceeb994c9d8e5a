#!/usr/bin/env bash
# The default study's wall time against the boom's section count N = 3..7: for each N a
# truck (3 and 7: scripts/illustrative_boom.py at 20 m and 62 m; 4 and 5: the shipped
# illustrative trucks; 6: the paper's boom file), packaged once, then `boomsim study` of its
# system with the defaults (200 samples, 30 s, the per-stroke bound, the structure box,
# the budget and box check; all cores), timed by the wall clock, best of REPEATS.
# Usage: scripts/bench_study_sections.sh [REPEATS]   (after scripts/package.sh)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
REPEATS="${1:-1}"
B=target/release/boomsim
WORK="$(mktemp -d)"
trap 'rm -rf "$WORK"' EXIT
python3 scripts/illustrative_boom.py 3 20 "$WORK/boom-3.toml"
python3 scripts/illustrative_boom.py 7 62 "$WORK/boom-7.toml"
declare -A FILE=([3]="$WORK/boom-3.toml" [4]=booms/illustrative-4-section-28m.toml
  [5]=booms/illustrative-5-section-42m.toml [6]=booms/paper-53m.toml [7]="$WORK/boom-7.toml")
echo "| N | reach (m) | default study, wall time (s, best of $REPEATS) | of which the structure box's search | first mode (Hz) | tip bound from rest (m) |"
echo "|---|---|---|---|---|---|"
for n in 3 4 5 6 7; do
  "$B" package --boom "${FILE[$n]}" --out "$WORK/truck-$n" >/dev/null
  best=""
  for _ in $(seq "$REPEATS"); do
    start=$EPOCHREALTIME
    "$B" study "$WORK/truck-$n/systems/boom-pumping.ssp" --force --out "$WORK/study-$n" >"$WORK/out-$n.txt"
    took=$(awk -v a="$start" -v b="$EPOCHREALTIME" 'BEGIN { print b - a }')
    best=$(awk -v t="$took" -v b="${best:-$took}" 'BEGIN { print (t < b) ? t : b }')
  done
  line=$(tail -1 "$WORK/out-$n.txt")
  reach=$(sed -n 's/.*the boom: [0-9]* sections, \([0-9.]*\) m.*/\1/p' "$WORK/study-$n/report.md" | head -1)
  mode=$(echo "$line" | sed -n 's/.*first mode \([0-9.]*\) Hz.*/\1/p')
  tip=$(echo "$line" | sed -n 's/.*bounded in \(\[[^]]*\]\) m from rest.*/\1/p')
  search=$(sed -n 's/^Cost: \([0-9]*\) bounds runs from rest and \([0-9]*\) steady states (wall time \([0-9.]*\) s).*/\3 s (\1 bounds runs, \2 steady states)/p' "$WORK/study-$n/report.md")
  printf '| %s | %s | %.1f | %s | %s | %s |\n' "$n" "$reach" "$best" "${search:-none}" "$mode" "$tip"
done
