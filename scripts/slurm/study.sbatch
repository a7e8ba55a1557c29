#!/bin/bash
# One shard of a study per array task: fmu-runner picks its cases from the array's environment.
#
#   sbatch --array=0-3 scripts/slurm/study.sbatch SCENARIO.yaml OUT_DIR [SHARD_COUNT]
#
# Usually submitted by scripts/slurm/submit.sh, which also queues the merge job. Task i of an
# array of N runs the cases k of the plan with k mod N = i (`--shard auto`). With SHARD_COUNT
# (`--shard-count N`) the task id is the shard index itself, so a subset of the shards can be
# resubmitted alone (`sbatch --array=2 ... 4` reruns shard 2/4). The runner uses
# SLURM_CPUS_PER_TASK threads. OUT_DIR must be on a file system every node sees; each task writes
# only its own cases' files there, atomically.
#
# The runner binary: $FMU_RUNNER if set (sbatch exports the submitting shell's environment by
# default), else `fmu-runner` on PATH.
#
# A task whose node dies goes back to the queue and runs again elsewhere (--requeue; the cluster
# must declare the node DOWN: SlurmdTimeout, and not forbid it: JobRequeue). That is safe: the
# rerun skips its shard's complete cases, clears only what dead runs left, and a run of the same
# shard that is still alive keeps its files. The log of every run is kept (--open-mode=append).
#SBATCH --job-name=glider-study
#SBATCH --array=0-3
#SBATCH --cpus-per-task=2
#SBATCH --ntasks=1
#SBATCH --output=glider-study-%A_%a.log
#SBATCH --requeue
#SBATCH --open-mode=append
set -euo pipefail

if [ $# -lt 2 ] || [ $# -gt 3 ]; then
  echo "usage: sbatch --array=0-<N-1> study.sbatch SCENARIO.yaml OUT_DIR [SHARD_COUNT]" >&2
  exit 2
fi
scenario=$1
out=$2
runner=${FMU_RUNNER:-fmu-runner}
args=(run "$scenario" --out "$out" --shard auto)
[ $# -eq 3 ] && args+=(--shard-count "$3")

echo "glider-study: array job ${SLURM_ARRAY_JOB_ID:-?} task ${SLURM_ARRAY_TASK_ID:-?}" \
  "(run $(( ${SLURM_RESTART_COUNT:-0} + 1 ))) on ${SLURMD_NODENAME:-$(hostname -s)}," \
  "${SLURM_CPUS_PER_TASK:-?} CPUs: $runner ${args[*]}" >&2
exec "$runner" "${args[@]}"
