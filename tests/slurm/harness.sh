#!/usr/bin/env bash
# Real-Slurm smoke test: brings up the private one-node cluster of lib.sh, submits a 4-task array
# job plus a job that depends on it (afterok), waits by polling squeue, checks what they wrote,
# and stops every daemon it started (EXIT trap, also on failure). Run as root.
#
#   bash tests/slurm/harness.sh            # the trivial job
#   source tests/slurm/harness.sh          # only defines the study functions (used by 25-slurm.sh)
set -euo pipefail
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# shellcheck source=tests/slurm/lib.sh
source "$HERE/lib.sh"

# A 4-task array where every task records what the scheduler told it, then a dependent job that
# checks all four are there and combines them. Checks the array contract the runner's
# `--shard auto` relies on: ids 0..3, SLURM_ARRAY_TASK_COUNT=4, min/max 0/3, CPUs per task.
slurm_trivial_study() {
  local out; out=$(mktemp -d "$SLURM_HARNESS_DIR/trivial.XXXXXX")
  cat >"$out/task.sh" <<'EOF'
#!/bin/bash
set -eu
f="$OUT/task-$SLURM_ARRAY_TASK_ID.txt"
printf '%s %s %s %s %s %s\n' "$SLURM_ARRAY_JOB_ID" "$SLURM_ARRAY_TASK_ID" "$SLURM_ARRAY_TASK_COUNT" \
  "$SLURM_ARRAY_TASK_MIN" "$SLURM_ARRAY_TASK_MAX" "${SLURM_CPUS_PER_TASK:-unset}" >"$f.tmp"
mv "$f.tmp" "$f"
EOF
  cat >"$out/merge.sh" <<'EOF'
#!/bin/bash
set -eu
for i in 0 1 2 3; do [ -f "$OUT/task-$i.txt" ] || { echo "task $i wrote nothing" >&2; exit 1; }; done
cat "$OUT"/task-0.txt "$OUT"/task-1.txt "$OUT"/task-2.txt "$OUT"/task-3.txt >"$OUT/merged.tmp"
mv "$OUT/merged.tmp" "$OUT/merged.txt"
EOF
  local t0 array merge
  t0=$(date +%s%3N)
  array=$(slurm_submit --export=ALL,OUT="$out" --array=0-3 --cpus-per-task=1 \
    --output="$out/task-%a.log" --job-name=trivial-array "$out/task.sh")
  merge=$(slurm_submit --export=ALL,OUT="$out" --dependency=afterok:"$array" \
    --output="$out/merge.log" --job-name=trivial-merge "$out/merge.sh")
  _slurm_log "submitted array $array and merge $merge (afterok:$array)"
  slurm_wait "$array" "$merge"
  _slurm_log "trivial study finished in $(( $(date +%s%3N) - t0 )) ms"
  slurm_expect_completed "$array"
  slurm_expect_completed "$merge"
  local want="" i
  for i in 0 1 2 3; do want+="$array $i 4 0 3 1"$'\n'; done
  if [ "$(cat "$out/merged.txt")"$'\n' != "$want" ]; then
    printf 'want:\n%sgot:\n' "$want" >&2; cat "$out/merged.txt" >&2
    _slurm_die "the merged output of the trivial study is wrong"
    return 1
  fi
  _slurm_log "trivial study ok: 4 array tasks + afterok merge, outputs as expected"
}

# The shipped scripts (scripts/slurm/submit.sh, study.sbatch, merge.sbatch) on the real cluster,
# with tests/slurm/fake-runner.sh standing in for fmu-runner: checks the arguments and the array
# environment every task gets, that the merge waits for the array (afterok), and that a failed
# shard blocks the merge until `submit.sh --only <shard>` reruns it and queues the merge again.
slurm_scripts_study() {
  local root; root=$(cd "$HERE/../.." && pwd)
  local out; out=$(mktemp -d "$SLURM_HARNESS_DIR/scripts.XXXXXX")
  local scenario="$out/study.yaml" ids array merge
  echo "name: plumbing" >"$scenario"
  export FMU_RUNNER="$HERE/fake-runner.sh"

  ids=$("$root/scripts/slurm/submit.sh" -n 4 -c 1 --logs "$out/logs" "$scenario" "$out/ok")
  read -r array merge <<<"$ids"
  slurm_wait_study "$array" "$merge" "$out/logs"
  local want="" i
  for i in 0 1 2 3; do want+="$scenario --out $out/ok --shard auto --shard-count 4 "$'\n'; done
  [ "$(cat "$out/ok/merged.txt")"$'\n' = "$want" ] \
    || { cat "$out/ok/merged.txt" >&2; _slurm_die "submit.sh: merged output is wrong"; return 1; }
  for i in 0 1 2 3; do
    grep -q "| $i 0 3 1\$" "$out/ok/task-$i.txt" \
      || { cat "$out/ok/task-$i.txt" >&2; _slurm_die "submit.sh: task $i saw the wrong array environment"; return 1; }
  done
  _slurm_log "submit.sh: 4 shards + merge ok"

  # Shard 2 fails once: the merge must not run; resubmitting shard 2 alone completes the study.
  ids=$(FAKE_RUNNER_FAIL_TASK=2 "$root/scripts/slurm/submit.sh" -n 4 -c 1 --logs "$out/logs" "$scenario" "$out/retry")
  read -r array merge <<<"$ids"
  slurm_wait "$array" "$merge"
  grep -q "^${array}_2 FAILED$" <<<"$(slurm_state "$array")" \
    || { slurm_state "$array" >&2; _slurm_die "shard 2 should have failed"; return 1; }
  [ ! -e "$out/retry/merged.txt" ] || { _slurm_die "the merge ran although shard 2 failed"; return 1; }
  [ "$(slurm_state "$merge" | awk '{print $2}')" != COMPLETED ] || { _slurm_die "merge completed after a failed shard"; return 1; }
  ids=$("$root/scripts/slurm/submit.sh" -n 4 -c 1 --only 2 --logs "$out/logs" "$scenario" "$out/retry")
  read -r array merge <<<"$ids"
  slurm_wait_study "$array" "$merge" "$out/logs"
  want=""
  for i in 0 1 2 3; do want+="$scenario --out $out/retry --shard auto --shard-count 4 "$'\n'; done
  [ "$(cat "$out/retry/merged.txt")"$'\n' = "$want" ] \
    || { cat "$out/retry/merged.txt" >&2; _slurm_die "submit.sh --only 2: merged output is wrong"; return 1; }
  grep -q "| 2 2 2 1\$" "$out/retry/task-2.txt" \
    || { cat "$out/retry/task-2.txt" >&2; _slurm_die "the rerun of shard 2 saw the wrong environment"; return 1; }
  _slurm_log "submit.sh: failed shard blocks the merge; --only 2 reruns it and the merge completes"
  unset FMU_RUNNER
}

if [ "${BASH_SOURCE[0]}" = "$0" ]; then
  slurm_up
  slurm_trivial_study
  slurm_scripts_study
  _slurm_log "install ${SLURM_INSTALL_MS:-0} ms (0 = already installed), startup ${SLURM_STARTUP_MS} ms"
fi
