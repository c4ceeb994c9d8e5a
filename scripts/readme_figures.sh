#!/usr/bin/env bash
# The README's pictures, generated from the default study: copies figure6.png (Monte Carlo
# samples inside the bounds, the attained worst case) and sweep.png (the stroke-rate
# resonance chart) from results/default-study/ to docs/images/, and adds the report's
# first PDF page (report-page1.png) and a screenshot of report.html in headless Chromium
# (report-screenshot.png; needs bash scripts/setup.sh report and the test venv).
#
# usage: scripts/readme_figures.sh [--rerun]
#   Reuses results/default-study when it is a complete default study: the marker
#   .boomsim-study, both PNGs, and a report.md whose "Reproduce:" line is the command of
#   `bash scripts/study.sh` without extra arguments. Otherwise, or with --rerun, it runs
#   `bash scripts/study.sh` first (which installs what the study needs, builds and runs it).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
RERUN=""
case "${1:-}" in
  "") ;;
  --rerun) RERUN=1 ;;
  *)
    echo "usage: scripts/readme_figures.sh [--rerun]" >&2
    exit 2
    ;;
esac
STUDY=results/default-study
# the command scripts/study.sh runs, as the report's first lines give it
DEFAULT='Reproduce: `target/release/boomsim study --sweep pf.stroke_period=1.5..8:53 --out results/default-study`'
is_default_study() {
  [ -f "$STUDY/.boomsim-study" ] && [ -f "$STUDY/figure6.png" ] && [ -f "$STUDY/sweep.png" ] &&
    [ -f "$STUDY/report.md" ] && grep -qxF "$DEFAULT" "$STUDY/report.md"
}
if [ -n "$RERUN" ] || ! is_default_study; then
  echo "readme_figures: running the default study (bash scripts/study.sh)" >&2
  bash scripts/study.sh
  is_default_study || { echo "readme_figures: $STUDY is not the default study after scripts/study.sh" >&2; exit 1; }
else
  echo "readme_figures: reusing $STUDY (a complete default study; --rerun runs it again)" >&2
fi
mkdir -p docs/images
for f in figure6.png sweep.png; do
  cp "$STUDY/$f" "docs/images/$f.partial"
  mv "docs/images/$f.partial" "docs/images/$f"
done
# the report as a reader sees it: report.pdf's first page and report.html in the browser
bash scripts/setup.sh report
target/release/boomsim report "$STUDY" --pdf >&2
pdftoppm -r 80 -png -f 1 -l 1 -singlefile "$STUDY/report.pdf" docs/images/report-page1.partial
mv docs/images/report-page1.partial.png docs/images/report-page1.png
.venv/bin/python scripts/browser_check.py "$STUDY/report.html" \
  --screenshot docs/images/report-screenshot.partial.png >/dev/null
mv docs/images/report-screenshot.partial.png docs/images/report-screenshot.png
echo "readme_figures: wrote docs/images/figure6.png, sweep.png, report-page1.png and report-screenshot.png from $STUDY" >&2
