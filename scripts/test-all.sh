#!/usr/bin/env bash
# The project's one test command (README): installs what the tests need, builds, runs every test.
# Each part of the project adds its stage as scripts/test.d/NN-name.sh; they run in lexical order
# and any failing stage fails the whole run.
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
for s in scripts/test.d/*.sh; do
  printf '\n=== %s ===\n' "$s"
  t0=$(date +%s)
  rc=0
  bash "$s" || rc=$?
  if [ "$rc" -eq 77 ]; then
    not_run+=("$s")
    printf '=== %s NOT RUN (see above) ===\n' "$s"
  elif [ "$rc" -ne 0 ]; then
    printf '=== %s FAILED (exit %s) after %ss ===\n' "$s" "$rc" "$(( $(date +%s) - t0 ))"
    exit "$rc"
  else
    printf '=== %s passed in %ss ===\n' "$s" "$(( $(date +%s) - t0 ))"
  fi
  times+=("$(basename "$s" .sh) $(( $(date +%s) - t0 ))")
done
# The time of each stage, for the README's table of what each stage costs.
printf '\nstage times (s):'
printf ' %s' "${times[@]/ /=}"
printf '\n'
mkdir -p target
printf '%s\n' "stage,seconds" "${times[@]/ /,}" >target/test-times.csv
if [ "${#not_run[@]}" -gt 0 ]; then
  printf '\nall other test stages passed in %ss; not run: %s\n' "$(( $(date +%s) - start ))" "${not_run[*]}"
else
  printf '\nall test stages passed in %ss\n' "$(( $(date +%s) - start ))"
fi
