#!/usr/bin/env bash
# The time to write the default study's report.html and report.pdf: `boomsim report DIR
# --pdf` REPEATS times on a copy of results/default-study (the default study, run by
# scripts/study.sh if it is not there), best and median of each, the PDF's pages and size.
# Usage: scripts/bench_report.sh [REPEATS]   (default 5; needs bash scripts/setup.sh report)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
REPEATS="${1:-5}"
STUDY=results/default-study
[ -f "$STUDY/.boomsim-study" ] || bash scripts/study.sh
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cp -r "$STUDY" "$tmp/study"
: >"$tmp/times"
for _ in $(seq "$REPEATS"); do
  # "wrote DIR/report.html (0.02 s), DIR/report.pdf (2.80 s)"
  target/release/boomsim report "$tmp/study" --pdf | grep -oE '\([0-9.]+ s\)' | tr -d '()s ' |
    paste -sd' ' >>"$tmp/times"
done
stats() { # column: best and median
  cut -d' ' -f"$1" "$tmp/times" | sort -g | awk '{v[NR]=$1} END {printf "best %.3f s, median %.3f s", v[1], v[int((NR+1)/2)]}'
}
echo "report.html: $(stats 1) over $REPEATS runs"
echo "report.pdf:  $(stats 2) over $REPEATS runs ($(pdfinfo "$tmp/study/report.pdf" | awk '/^Pages:/ {print $2}') pages, $(stat -c %s "$tmp/study/report.pdf") bytes; report.html $(stat -c %s "$tmp/study/report.html") bytes)"
