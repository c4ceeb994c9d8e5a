#!/usr/bin/env bash
# Soak test (cosim/examples/soak.rs): the shipped system for STEPS
# communication steps, every FMU state saved and restored every 100 steps, resident memory
# (RSS, peak) at each checkpoint. After scripts/package.sh.
#   scripts/soak.sh                 the measurement: 10^6 steps, checkpoints 10^5 and 10^6
#   scripts/soak.sh --ci            CI: 10^5 steps, states saved and restored every 25
#                                   steps, fails if RSS grows by more than 16 MB between the
#                                   checkpoints 2*10^4 and 10^5 (a state never freed, 21.6 kB
#                                   for both components, would add 69 MB; measured flat: 0.0)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
cargo build --release --quiet -p cosim --example soak
if [ "${1:-}" = "--ci" ]; then
  exec target/release/examples/soak --steps 100000 --every 25 --at 20000,100000 --max-growth 16
fi
exec target/release/examples/soak --steps 1000000 --every 100 --at 100000,1000000 "$@"
