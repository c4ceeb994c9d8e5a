#!/usr/bin/env bash
# Cross-builds the Windows (win64) binaries: the two FMU DLLs and boomsim.exe, in one cargo
# invocation, for x86_64-pc-windows-gnu. rustup cannot download targets here, so it uses
# Debian's Rust (rustc-web, cargo-web; /usr/bin/rustc and /usr/bin/cargo) with the standard
# library built from its sources (rust-web-src, -Zbuild-std) and mingw-w64's gcc as linker;
# scripts/setup.sh installs all of it.
#
# usage: scripts/build_windows.sh          build into target/win64-build/ (cargo's folder;
#                                          BOOMSIM_WIN64_TARGET_DIR overrides it)
#        scripts/build_windows.sh --check  exit 0 if the toolchain is here, else 1 and why
#        scripts/build_windows.sh --dir    print the folder that holds the built binaries
#        scripts/build_windows.sh --export-tests
#                                          build fmi2-export's state-machine tests (logging,
#                                          state copies, panic catching) as a Windows program
#                                          and print its path (tests/test_windows.py runs it)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

TARGET=x86_64-pc-windows-gnu
export CARGO_TARGET_DIR="${BOOMSIM_WIN64_TARGET_DIR:-$ROOT/target/win64-build}"
OUT="$CARGO_TARGET_DIR/$TARGET/release"
RUSTC=/usr/bin/rustc
CARGO=/usr/bin/cargo

# Why the toolchain is unusable (empty: it is usable).
missing() {
  if [ ! -x "$RUSTC" ] || [ ! -x "$CARGO" ]; then
    echo "no Debian Rust at $RUSTC and $CARGO (apt-get install rustc-web cargo-web)"
    return
  fi
  local minor
  minor="$("$RUSTC" --version | sed -n 's/^rustc 1\.\([0-9]*\).*/\1/p')"
  if [ -z "$minor" ] || [ "$minor" -lt 89 ]; then
    echo "$RUSTC is $("$RUSTC" --version), older than the workspace's 1.89 (apt-get install rustc-web cargo-web)"
    return
  fi
  if [ ! -f "$("$RUSTC" --print sysroot)/lib/rustlib/src/rust/library/Cargo.lock" ]; then
    echo "no standard library sources for $RUSTC (apt-get install rust-web-src)"
    return
  fi
  if ! command -v x86_64-w64-mingw32-gcc >/dev/null 2>&1; then
    echo "no x86_64-w64-mingw32-gcc (apt-get install gcc-mingw-w64-x86-64)"
    return
  fi
  if [ -z "$(clang_include)" ]; then
    echo "no clang resource include folder for bindgen (apt-get install libclang-dev)"
  fi
}

# The newest clang resource include folder (mm_malloc.h for bindgen's Windows headers).
clang_include() {
  ls -d /usr/lib/llvm-*/lib/clang/*/include 2>/dev/null | sort -V | tail -1
}

case "${1:-}" in
  --check)
    why="$(missing)"
    if [ -n "$why" ]; then
      echo "$why" >&2
      exit 1
    fi
    exit 0
    ;;
  --dir)
    echo "$OUT"
    exit 0
    ;;
  "" | --export-tests) ;;
  *)
    echo "usage: scripts/build_windows.sh [--check | --dir | --export-tests]" >&2
    exit 2
    ;;
esac

why="$(missing)"
if [ -n "$why" ]; then
  echo "build_windows: $why" >&2
  exit 1
fi
# bindgen (fmi-sys) parses the FMI headers for the Windows target with the host's clang
export BINDGEN_EXTRA_CLANG_ARGS_x86_64_pc_windows_gnu="-I$(clang_include)"
# -Zbuild-std on Debian's stable compiler
export RUSTC="$RUSTC" RUSTC_BOOTSTRAP=1
if [ "${1:-}" = --export-tests ]; then
  "$CARGO" test --quiet --locked --release --target "$TARGET" -Zbuild-std=std,panic_abort \
    -p fmi2-export --test state_machine --no-run --message-format=json |
    python3 -c 'import json, sys
paths = [m["executable"] for m in map(json.loads, sys.stdin) if m.get("executable")]
sys.exit("build_windows: no test program was built") if not paths else print(paths[-1])'
  exit 0
fi
"$CARGO" build --quiet --locked --release --target "$TARGET" -Zbuild-std=std,panic_abort \
  -p fmu-boom -p fmu-pipeline-force -p orchestrator
for f in fmu_boom.dll fmu_pipeline_force.dll boomsim.exe; do
  [ -f "$OUT/$f" ] || { echo "build_windows: $OUT/$f was not built" >&2; exit 1; }
done
