#!/usr/bin/env bash
# Installs what a job needs on a fresh Debian machine, with Rust from rustup already there.
# Each package group prints one line before anything is installed: what and why, or that it
# is present (then nothing is installed: a second run only checks).
#
# usage: scripts/setup.sh [JOB...]      (no job: test, which scripts/test.sh and CI run)
#   study    the build of the FMUs and boomsim, and the study (scripts/study.sh):
#            a C compiler, libclang-dev, python3, fonts-dejavu-core
#   dem      boomsim dem: liggghts
#   cluster  the one-node Slurm cluster of the envelope's test: slurm-wlm, munge
#   windows  the Windows build (scripts/build_windows.sh, scripts/package.sh --windows) and
#            its Wine tests: rustc-web, cargo-web, rust-web-src, gcc-mingw-w64-x86-64, wine64
#   fuzz     the fuzz smoke (scripts/fuzz.sh): g++, cargo-fuzz
#   report   report.pdf (boomsim study --pdf, boomsim report --pdf) and the report's browser
#            test: chromium (headless), poppler-utils (pdftoppm, pdftotext, pdffonts)
#   test     every job above and the Python venv .venv (tests/requirements.txt)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
APT_UPDATED=""
apt_install() {
  [ -n "$APT_UPDATED" ] || { $SUDO apt-get update -qq; APT_UPDATED=1; }
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "$@" >/dev/null
}

# group JOB WHAT WHY PRESENT-TEST INSTALL-COMMAND...: one line, then the install if needed
group() {
  local job=$1 what=$2 why=$3 present=$4
  shift 4
  if eval "$present" >/dev/null 2>&1; then
    echo "setup $job: $what present ($why)" >&2
  else
    echo "setup $job: installing $what ($why)" >&2
    "$@"
  fi
}

job_study() {
  group study "a C compiler (gcc, libc6-dev)" "rustc links with it; cc builds boomsim's C log shim" \
    "command -v cc" apt_install gcc libc6-dev
  group study libclang-dev "bindgen in the fmi-sys crate reads the FMI 2.0 headers with it" \
    "ls /usr/lib/llvm-*/lib/libclang.so /usr/lib/*/libclang-[0-9]*.so*" apt_install libclang-dev
  group study python3 "scripts/pack_fmu.py and pack_ssp.py, standard library only" \
    "python3 -c 'import html, xml.etree.ElementTree, zipfile, zlib'" apt_install python3
  group study fonts-dejavu-core "DejaVu Sans, the text of the study's PNG figures" \
    "test -f /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf" apt_install fonts-dejavu-core
}

job_dem() {
  group dem "liggghts 3.8" "the DEM engine of boomsim dem; about 40 packages" \
    "command -v liggghts" apt_install liggghts
}

job_cluster() {
  group cluster "slurm-wlm and munge" "the one-node Slurm cluster of the envelope's test" \
    "command -v sbatch && command -v munged" apt_install slurm-wlm munge
}

job_windows() {
  # Debian's Rust (1.96 from the security suite) with the standard library's sources for
  # -Zbuild-std; it does not replace rustup's toolchain (~/.cargo/bin comes first on PATH)
  group windows "rustc-web, cargo-web, rust-web-src, gcc-mingw-w64-x86-64, wine64" \
    "the win64 DLLs and boomsim.exe of scripts/build_windows.sh, and their Wine tests" \
    "bash '$ROOT/scripts/build_windows.sh' --check && test -x /usr/lib/wine/wine64" \
    apt_install rustc-web cargo-web rust-web-src gcc-mingw-w64-x86-64 wine64
}

job_fuzz() {
  group fuzz g++ "libfuzzer-sys compiles libFuzzer with it" "command -v g++" apt_install g++
  group fuzz "cargo-fuzz 0.13" "the fuzz smoke, on the stable toolchain" \
    "cargo fuzz --version" cargo install --quiet --locked --version ^0.13 cargo-fuzz
}

job_report() {
  group report chromium "headless Chromium prints report.html as report.pdf and opens it in the report's browser test" \
    "command -v chromium" apt_install chromium
  group report poppler-utils "pdftoppm, pdftotext, pdffonts, pdfimages: the report's PDF test" \
    "command -v pdftoppm && command -v pdftotext && command -v pdffonts && command -v pdfimages" \
    apt_install poppler-utils
}

venv_install() {
  [ -x "$ROOT/.venv/bin/python" ] || python3 -m venv "$ROOT/.venv"
  "$ROOT/.venv/bin/pip" install -q --disable-pip-version-check -r "$ROOT/tests/requirements.txt"
}

job_test() {
  job_study
  job_dem
  job_cluster
  job_windows
  job_fuzz
  job_report
  group test "python3-venv" "the venv of the Python tests" \
    "python3 -c 'import ensurepip, venv'" apt_install python3-venv
  group test "a venv at .venv with tests/requirements.txt (fmpy 0.3.32, pytest, pytest-xdist, scipy, pythonfmu, pythonfmu3, libcosimpy, websocket-client)" \
    "the FMU tests in standard tools, two files at a time" \
    "'$ROOT/.venv/bin/python' -c 'import fmpy, pytest, xdist, scipy, pythonfmu, pythonfmu3, libcosimpy, websocket; assert fmpy.__version__ == \"0.3.32\"'" \
    venv_install
}

[ $# -gt 0 ] || set -- test
for job in "$@"; do
  case "$job" in
    study | dem | cluster | windows | fuzz | report | test) ;;
    *)
      echo "setup: unknown job $job (study, dem, cluster, windows, fuzz, report or test)" >&2
      exit 2
      ;;
  esac
done
for job in "$@"; do
  "job_$job"
done
