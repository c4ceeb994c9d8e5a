#!/usr/bin/env bash
# The main job: the study on the paper's default case. Installs what the study needs and is
# missing (bash scripts/setup.sh study: no test-only tools), builds the Linux FMUs, the
# system and boomsim (scripts/package.sh, no Windows build), then runs `boomsim study` into
# results/default-study (replaced if it is a previous study), with the stroke-rate resonance
# chart (a sweep of the pump's stroke period from 1.5 to 8 s, 14.8 strokes per minute meets
# the first mode).
# The report is report.md and report.html; with --pdf also report.pdf (headless Chromium:
# bash scripts/setup.sh report is run first).
# Extra arguments go to `boomsim study` (a second --sweep replaces this one).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
bash scripts/setup.sh study
for a in "$@"; do [ "$a" != --pdf ] || bash scripts/setup.sh report; done
bash scripts/package.sh
mkdir -p results
target/release/boomsim study --sweep pf.stroke_period=1.5..8:53 --out results/default-study "$@"
echo "report: results/default-study/report.html (and report.md$([ -f results/default-study/report.pdf ] && echo ', report.pdf'))" >&2
