#!/usr/bin/env bash
# The project's one test command (README): installs what the tests need, builds, runs every test.
# Each part of the project adds its stage as scripts/test.d/NN-name.sh; they run in lexical order
# and any failing stage fails the whole run.
#
# A stage whose header has the line `# test-all: background` waits mostly on something other
# than the CPU (the Slurm scheduler): it starts at its place in the order but runs beside the
# stages after it, its output kept in target/test-logs/ and printed whole when it ends; the run
# waits for it at the end, and its failure fails the run. If a stage fails meanwhile, the
# background stage is stopped (SIGTERM: its own traps clean up) and the end of its output shown.
set -euo pipefail
cd "$(dirname "$0")/.."
export CARGO_TERM_COLOR=never
export GLIDER_ROOT=$PWD
export GLIDER_PYTHON="$PWD/target/venv/bin/python"

# A stage that cannot run here exits 77 (the automake convention): it is reported as not run,
# never as passed.
start=$(date +%s)
not_run=()
times=()
bg_pids=()
bg_names=()
bg_t0=()
mkdir -p target/test-logs

stop_background() {
  local i
  for i in "${!bg_pids[@]}"; do kill -TERM "${bg_pids[$i]}" 2>/dev/null || true; done
  for i in "${!bg_pids[@]}"; do
    wait "${bg_pids[$i]}" 2>/dev/null || true
    printf '\n=== %s stopped (another stage failed); the end of its output: ===\n' "${bg_names[$i]}"
    tail -n 40 "target/test-logs/$(basename "${bg_names[$i]}" .sh).log"
  done
}

# Records how stage $1 (started at $2) ended with status $3; exits on a failure.
finish() {
  local s=$1 t0=$2 rc=$3
  if [ "$rc" -eq 77 ]; then
    not_run+=("$s")
    printf '=== %s NOT RUN (see above) ===\n' "$s"
  elif [ "$rc" -ne 0 ]; then
    printf '=== %s FAILED (exit %s) after %ss ===\n' "$s" "$rc" "$(( $(date +%s) - t0 ))"
    stop_background
    exit "$rc"
  else
    printf '=== %s passed in %ss ===\n' "$s" "$(( $(date +%s) - t0 ))"
  fi
  times+=("$(basename "$s" .sh) $(( $(date +%s) - t0 ))")
}

for s in scripts/test.d/*.sh; do
  t0=$(date +%s)
  if sed -n '1,20p' "$s" | grep -qx '# test-all: background'; then
    log="target/test-logs/$(basename "$s" .sh).log"
    printf '\n=== %s started in the background (output: %s, shown when it ends) ===\n' "$s" "$log"
    bash "$s" >"$log" 2>&1 &
    bg_pids+=("$!")
    bg_names+=("$s")
    bg_t0+=("$t0")
    continue
  fi
  printf '\n=== %s ===\n' "$s"
  rc=0
  bash "$s" || rc=$?
  finish "$s" "$t0" "$rc"
done
for i in "${!bg_pids[@]}"; do
  s=${bg_names[$i]}
  rc=0
  wait "${bg_pids[$i]}" || rc=$?
  printf '\n=== %s (ran in the background) ===\n' "$s"
  cat "target/test-logs/$(basename "$s" .sh).log"
  unset 'bg_pids[i]'
  finish "$s" "${bg_t0[$i]}" "$rc"
done

# The time of each stage, for the README's table of what each stage costs (a background stage's
# time overlaps the stages after it).
printf '\nstage times (s):'
printf ' %s' "${times[@]/ /=}"
printf '\n'
printf '%s\n' "stage,seconds" "${times[@]/ /,}" >target/test-times.csv
if [ "${#not_run[@]}" -gt 0 ]; then
  printf '\nall other test stages passed in %ss; not run: %s\n' "$(( $(date +%s) - start ))" "${not_run[*]}"
else
  printf '\nall test stages passed in %ss\n' "$(( $(date +%s) - start ))"
fi
