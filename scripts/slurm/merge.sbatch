#!/bin/bash
# The study's last step: checks OUT_DIR against the plan and writes the combined summary.csv.
#
#   sbatch --dependency=afterok:<array job id> scripts/slurm/merge.sbatch SCENARIO.yaml OUT_DIR
#
# Usually submitted by scripts/slurm/submit.sh. `fmu-runner merge` lists missing and failed cases
# by id and fails if there are any; resubmit their shards (submit.sh --only ...) and merge again.
#SBATCH --job-name=glider-merge
#SBATCH --cpus-per-task=1
#SBATCH --ntasks=1
#SBATCH --output=glider-merge-%j.log
# Merging is idempotent: on a lost node it simply runs again elsewhere.
#SBATCH --requeue
#SBATCH --open-mode=append
set -euo pipefail

if [ $# -ne 2 ]; then
  echo "usage: sbatch --dependency=afterok:<array job id> merge.sbatch SCENARIO.yaml OUT_DIR" >&2
  exit 2
fi
runner=${FMU_RUNNER:-fmu-runner}
echo "glider-merge: job ${SLURM_JOB_ID:-?} on ${SLURMD_NODENAME:-$(hostname -s)}: $runner merge $1 --out $2" >&2
exec "$runner" merge "$1" --out "$2"
