#!/bin/bash
# The merge of a sharded `boomsim envelope` run, as a job that depends on the array:
#
#   sbatch --dependency=afterok:ARRAY_JOB scripts/slurm/merge.sbatch PARTS_DIR OUT_DIR
#
# It checks that the parts belong to one run (same case, every index once) and writes
# OUT_DIR: envelope.csv, worst.md, reach_diagram.svg/png, report.md.
#SBATCH --job-name=boomsim-envelope-merge
#SBATCH --cpus-per-task=1
set -euo pipefail
BOOMSIM="${BOOMSIM:-$SLURM_SUBMIT_DIR/target/release/boomsim}"
exec "$BOOMSIM" envelope merge "$1" --out "$2"
