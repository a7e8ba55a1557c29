#!/usr/bin/env bash
# Slurm on three compute nodes in network namespaces: a study spread over the nodes, a node killed mid-shard and requeued, the same shard twice at once.
#   bash scripts/campaign.sh slurm   (needs root)
# Slurm on a multi-node cluster made on this machine (tests/slurm/multinode.sh): a controller and
# three compute nodes, each its own network namespace on a private veth network, sharing the
# study's output folder as a cluster file system. Checks
#   1. the study (scripts/slurm/submit.sh: array + afterok merge) spread over the nodes, as
#      Slurm's records show, with the single-machine summary.csv byte for byte;
#   2. a node killed while its shard runs: Slurm requeues the shard, the study completes on the
#      other nodes, the summary is byte for byte the single-machine one, each case once and whole;
#   3. the same shard run twice at once into one folder, in several interleavings (no Slurm
#      needed, tests/slurm/same-shard-twice.sh).
# Tears the cluster down on exit, also on failure or SIGTERM. Needs root; reuses the install of
# stage 60 (tests/slurm/lib.sh). Prints the stage's time.
set -euo pipefail
cd "$(dirname "$0")/../.."
export GLIDER_PYTHON=${GLIDER_PYTHON:-$PWD/target/venv/bin/python}
[ -x "$GLIDER_PYTHON" ] || bash scripts/test.d/00-python-env.sh
# shellcheck source=tests/slurm/multinode.sh
source tests/slurm/multinode.sh
# shellcheck source=tests/slurm/same-shard-twice.sh
source tests/slurm/same-shard-twice.sh

stage_t0=$(date +%s%3N)
# Built before the cluster starts, so a build error leaves nothing running meanwhile.
cargo build --release --quiet -p fmu-runner --bin fmu-runner
[ -f target/fmu/Glider.fmu ] || cargo run --release --quiet -p glider --bin pack-fmu -- target/fmu/Glider.fmu >/dev/null
build_ms=$(( $(date +%s%3N) - stage_t0 ))
mn_up
mn_runner_study target/release/fmu-runner tests/slurm/multinode-study.yaml
same_shard_twice target/release/fmu-runner tests/slurm/multinode-study.yaml "$MN_WORK/ref"
_slurm_log "install ${SLURM_INSTALL_MS:-0} ms (0 = already installed), cluster startup ${MN_STARTUP_MS} ms, runner build ${build_ms} ms, whole stage $(( $(date +%s%3N) - stage_t0 )) ms"
echo "figure: three-node study over the nodes, a node lost mid-shard and requeued, the same shard twice at once: all checks passed in $(( ($(date +%s%3N) - stage_t0) / 1000 )) s"
