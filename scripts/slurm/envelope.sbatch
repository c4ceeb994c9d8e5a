#!/bin/bash
# One shard of `boomsim envelope` per Slurm array task (the shard is SLURM_ARRAY_TASK_ID -
# SLURM_ARRAY_TASK_MIN of SLURM_ARRAY_TASK_COUNT; boomsim reads them itself).
#
#   sbatch --array=0-15 scripts/slurm/envelope.sbatch PARTS_DIR [envelope options...]
#
# Every task must get the same envelope options; PARTS_DIR must be on a file system all
# nodes share. BOOMSIM (default: target/release/boomsim of the submit directory) is the
# binary; the system defaults to the shipped target/systems/boom-pumping.ssp beside it.
# Submit with scripts/slurm/submit.sh to chain the merge job.
#SBATCH --job-name=boomsim-envelope
#SBATCH --cpus-per-task=2
set -euo pipefail
BOOMSIM="${BOOMSIM:-$SLURM_SUBMIT_DIR/target/release/boomsim}"
PARTS="$1"
shift
exec "$BOOMSIM" envelope --jobs "${SLURM_CPUS_PER_TASK:-1}" "$@" --out "$PARTS"
