#!/usr/bin/env bash
# The results a change that must not move any number is checked on (a byte
# comparison): the default study (scripts/study.sh's case), the same study on the FMI 3.0
# system, and a 300-pose envelope, into OUT/study, OUT/study-fmi3, OUT/envelope, with
# SOURCE_DATE_EPOCH fixed so that the reports' written-by line repeats. Compare two
# snapshots with scripts/compare_results.py (timings aside):
#   bash scripts/results_snapshot.sh /tmp/before   # on the code before the change
#   bash scripts/results_snapshot.sh /tmp/after    # after it
#   for d in study study-fmi3 envelope; do python3 scripts/compare_results.py /tmp/before/$d /tmp/after/$d; done
# Usage: scripts/results_snapshot.sh OUT   (after scripts/package.sh; OUT is replaced)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
[ $# -eq 1 ] || { echo "usage: scripts/results_snapshot.sh OUT" >&2; exit 2; }
OUT="$1"
mkdir -p "$OUT"
export SOURCE_DATE_EPOCH="${SOURCE_DATE_EPOCH:-1798070400}"
B=target/release/boomsim
$B study --sweep pf.stroke_period=1.5..8:53 --force --out "$OUT/study" >/dev/null
$B study target/systems/boom-pumping-fmi3.ssp --sweep pf.stroke_period=1.5..8:53 --force \
  --out "$OUT/study-fmi3" >/dev/null
$B envelope --poses 300 --force --out "$OUT/envelope" >/dev/null
echo "results_snapshot: $OUT/study, $OUT/study-fmi3, $OUT/envelope" >&2
