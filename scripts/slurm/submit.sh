#!/usr/bin/env bash
# Submits a sharded `boomsim envelope` run to Slurm: an array of SHARDS tasks, then the
# merge job that runs when every task succeeded.
#
#   scripts/slurm/submit.sh SHARDS PARTS_DIR OUT_DIR [envelope options...]
#
# e.g. scripts/slurm/submit.sh 16 /shared/env/parts /shared/env/result --poses 1000000
# Prints the two job ids. Add sbatch options (partition, account, time) with SBATCH_* env
# variables (sbatch reads them), e.g. SBATCH_PARTITION=compute.
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
SHARDS="$1"; PARTS="$(realpath -m "$2")"; OUT="$(realpath -m "$3")"; shift 3
ARRAY=$(sbatch --parsable --array="0-$((SHARDS - 1))" -o "$PARTS.%A_%a.log" "$HERE/envelope.sbatch" "$PARTS" "$@")
MERGE=$(sbatch --parsable --dependency="afterok:$ARRAY" -o "$OUT.merge.log" "$HERE/merge.sbatch" "$PARTS" "$OUT")
echo "array $ARRAY, merge $MERGE"
