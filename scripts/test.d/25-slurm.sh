#!/usr/bin/env bash
# test-all: background
# A real Slurm on this machine: installs Debian's slurm-wlm and munge (root, apt-get,
# once), starts a private one-node cluster (munged, slurmctld, slurmd; tests/slurm/lib.sh), and runs
#   1. a trivial 4-task array job plus an afterok-dependent job (the array contract --shard auto
#      relies on),
#   2. the shipped scripts/slurm/submit.sh + study.sbatch + merge.sbatch with a stand-in runner
#      (arguments, environment, afterok, a failed shard rerun with --only),
#   3. the runner study (see runner_study below).
# Every daemon it started is stopped on exit, also when a step fails. Needs root.
set -euo pipefail
cd "$(dirname "$0")/../.."
export GLIDER_PYTHON=${GLIDER_PYTHON:-$PWD/target/venv/bin/python}
# shellcheck source=tests/slurm/harness.sh
source tests/slurm/harness.sh
# shellcheck source=tests/slurm/runner-study.sh
source tests/slurm/runner-study.sh

# ==== The runner study ==========================================================================
# The real fmu-runner (tests/slurm/runner-study.sh): --shard auto as a 4-task array writes the
# single-machine case files; a 4-task array + afterok merge writes the single-machine summary.csv
# byte for byte; one task killed mid-run leaves no partial file, merge refuses the folder and names
# the missing cases, and `submit.sh --only 1` completes the study byte for byte.
# Built before the cluster starts, so a build error leaves no daemon running meanwhile.
runner_prepare() {
  cargo build --release --quiet -p fmu-runner --bin fmu-runner
  cargo run --release --quiet -p glider --bin pack-fmu -- target/fmu/Glider.fmu >/dev/null   # always the current FMU
}
runner_study() {
  slurm_runner_shards_check target/release/fmu-runner scenarios/smoke.yaml
  slurm_runner_study target/release/fmu-runner tests/slurm/day-study.yaml
}
# ================================================================================================

stage_t0=$(date +%s%3N)
runner_prepare
build_ms=$(( $(date +%s%3N) - stage_t0 ))
slurm_up
slurm_trivial_study
slurm_scripts_study
runner_study
_slurm_log "install ${SLURM_INSTALL_MS:-0} ms (0 = already installed), cluster startup ${SLURM_STARTUP_MS} ms, runner build ${build_ms} ms, whole stage $(( $(date +%s%3N) - stage_t0 )) ms"
