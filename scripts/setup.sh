#!/usr/bin/env bash
# Installs what the build and the tests need on a fresh Debian machine:
#  - libclang-dev (bindgen in the fmi-sys crate reads the FMI 2.0 headers with it)
#  - liggghts (the DEM engine of `boomsim dem`; its smoke runs are part of the tests)
#  - slurm-wlm and munge (a one-node Slurm cluster runs the sharded envelope in a test)
#  - fonts-dejavu-core (DejaVu Sans: the text of the study's PNG figures)
#  - a Python venv at .venv with fmpy 0.3.32 and pytest (the FMU tests run in standard tools)
#  - cargo-fuzz (the fuzz smoke of scripts/test.sh; libfuzzer-sys builds libFuzzer with the
#    system C++ compiler, g++, installed with build-essential)
#  - the Windows cross build and Wine for its tests: rustc-web, cargo-web, rust-web-src,
#    gcc-mingw-w64-x86-64, wine64 (scripts/build_windows.sh)
# Idempotent: a second run only checks.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
APT_UPDATED=""
apt_install() {
  [ -n "$APT_UPDATED" ] || { $SUDO apt-get update -qq; APT_UPDATED=1; }
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "$@" >/dev/null
}
if ! ls /usr/lib/llvm-*/lib/libclang.so /usr/lib/*/libclang-[0-9]*.so* >/dev/null 2>&1; then
  echo "setup: installing libclang-dev (needed by bindgen in fmi-sys)" >&2
  apt_install libclang-dev
fi
if ! command -v liggghts >/dev/null 2>&1; then
  echo "setup: installing liggghts 3.8 (the DEM engine of boomsim dem, about 40 packages)" >&2
  apt_install liggghts
fi
if ! command -v sbatch >/dev/null 2>&1 || ! command -v munged >/dev/null 2>&1; then
  echo "setup: installing slurm-wlm and munge (the one-node Slurm cluster of the envelope's test)" >&2
  apt_install slurm-wlm munge
fi
if [ ! -f /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf ]; then
  echo "setup: installing fonts-dejavu-core (DejaVu Sans, the text of the PNG figures)" >&2
  apt_install fonts-dejavu-core
fi

VENV="$ROOT/.venv"
if [ ! -x "$VENV/bin/python" ]; then
  echo "setup: creating Python venv at $VENV" >&2
  python3 -m venv "$VENV"
fi
if ! "$VENV/bin/python" -c "import fmpy, pytest, scipy; assert fmpy.__version__ == '0.3.32'; import pythonfmu, libcosimpy" >/dev/null 2>&1; then
  echo "setup: installing fmpy 0.3.32, pytest, scipy, pythonfmu 0.7.0 and libcosimpy 0.0.6 into the venv" >&2
  "$VENV/bin/pip" install -q --disable-pip-version-check -r "$ROOT/tests/requirements.txt"
fi

# fuzz smoke (issue 14): cargo-fuzz on the stable toolchain with --sanitizer none
if ! command -v g++ >/dev/null 2>&1; then
  echo "setup: installing g++ (libfuzzer-sys compiles libFuzzer with it)" >&2
  apt_install g++
fi
if ! cargo fuzz --version >/dev/null 2>&1; then
  echo "setup: installing cargo-fuzz 0.13 (about 1 minute)" >&2
  cargo install --quiet --locked --version ^0.13 cargo-fuzz
fi

# Windows build and its tests under Wine (issue 13): Debian's Rust (rustc-web, cargo-web; 1.96
# from the security suite) with the standard library's sources for -Zbuild-std (rust-web-src),
# the mingw-w64 cross gcc (linker, the C host and the test-only shim of tests/windows/) and
# Wine 8 (wine64). They do not replace rustup's toolchain: ~/.cargo/bin comes first on PATH.
if ! bash "$ROOT/scripts/build_windows.sh" --check 2>/dev/null || [ ! -x /usr/lib/wine/wine64 ]; then
  echo "setup: installing rustc-web, cargo-web, rust-web-src, gcc-mingw-w64-x86-64 and wine64 (the Windows build and its Wine tests, about 1 minute)" >&2
  apt_install rustc-web cargo-web rust-web-src gcc-mingw-w64-x86-64 wine64
fi
