#!/usr/bin/env bash
# What the Windows build and its Wine tests add to CI: the cross build from an
# empty cargo folder (std from source, both FMU DLLs and boomsim.exe in one invocation), the
# export layer's tests built for Windows, and tests/test_windows.py. Prints wall and CPU
# seconds of each step and the load average before it (a loaded machine stretches the wall
# time; on a quiet 2-core machine wall is about (user + sys) / 2 for the build). The apt
# installs are timed by the first `scripts/setup.sh windows`. Needs target/win64
# (scripts/package.sh --windows).
# usage: scripts/bench_windows.sh
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
bash scripts/build_windows.sh --check
[ -x target/win64/bin/boomsim.exe ] || { echo "run scripts/package.sh --windows first" >&2; exit 1; }
EMPTY="$(mktemp -d /tmp/boomsim-win64-bench-XXXXXX)"
trap 'rm -rf "$EMPTY"' EXIT

step() {
  local label="$1"
  shift
  echo "== $label (load average before: $(cut -d' ' -f1-3 /proc/loadavg))" >&2
  /usr/bin/time -f "$label: wall %e s, user %U s, sys %S s" "$@" >/dev/null
}
step "windows build from an empty cargo folder" \
  env BOOMSIM_WIN64_TARGET_DIR="$EMPTY" bash scripts/build_windows.sh
step "export-layer tests built for Windows" \
  env BOOMSIM_WIN64_TARGET_DIR="$EMPTY" bash scripts/build_windows.sh --export-tests
# the test module builds its export-layer program in the usual folder: build it there first
bash scripts/build_windows.sh --export-tests >/dev/null
step "tests/test_windows.py under Wine (a new Wine prefix included)" \
  .venv/bin/python -m pytest -q tests/test_windows.py
