#!/usr/bin/env bash
# Figures of `boomsim envelope` on this machine (nothing fails on time; the numbers are for
# docs/envelope.md and the issue's closing note):
#  1. 10^5 poses with all cores: wall time and poses per second;
#  2. one thread: the cost per computed pose against one 60 s time-marched bounds run of the
#     study (co-simulation of the two FMUs);
#  3. shard scaling on the one-node Slurm test cluster (scripts/slurm/test_cluster.sh):
#     N shards of one thread each against one process of one thread.
# Usage: scripts/bench_envelope.sh [SHARDS=4] [POSES_FOR_SHARDS=20000]
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
B=target/release/boomsim
[ -x "$B" ] || bash scripts/package.sh
SHARDS="${1:-4}"
SHARD_POSES="${2:-20000}"
T="$(mktemp -d)"
chmod 0755 "$T"
trap 'rm -rf "$T"' EXIT
now() { date +%s.%N; }

t0=$(now)
"$B" envelope --poses 100000 --out "$T/e100k" >/dev/null
t1=$(now)
computed=$(awk -F, 'NR > 1 && $2 == "ok"' "$T/e100k/envelope.csv" | wc -l)
awk -v a="$t0" -v b="$t1" -v c="$computed" 'BEGIN {printf "10^5 poses, all cores: %.1f s wall, %.0f poses/s (%d computed, the rest below the ground plane)\n", b - a, 1e5 / (b - a), c}'

"$B" envelope --poses 4000 --jobs 1 --out "$T/e1" >/dev/null
seconds=$(grep -o '^[0-9.]* s of computation' "$T/e1/report.md" | awk '{print $1}')
computed=$(awk -F, 'NR > 1 && $2 == "ok"' "$T/e1/envelope.csv" | wc -l)
"$B" study --samples 1 --stop-time 60 --jobs 1 --out "$T/s" >/dev/null
bounds=$(grep '^| bounds run |' "$T/s/report.md" | awk -F'|' '{print $3}')
awk -v s="$seconds" -v c="$computed" -v b="$bounds" 'BEGIN {printf "one thread: %.3f ms per computed pose (%d of 4000), a 60 s bounds run of the study %.1f ms: %.0f x faster\n", 1e3 * s / c, c, 1e3 * b, b / (s / c)}'

bash scripts/slurm/test_cluster.sh "$T/slurm" "$SHARDS" --poses "$SHARD_POSES" --jobs 1 | grep '^test_cluster:'
