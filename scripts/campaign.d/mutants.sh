#!/usr/bin/env bash
# Mutation testing (cargo-mutants): the files a branch changed since a base commit, or whole crates; missed mutants listed.
#   bash scripts/campaign.sh mutants [BASE]          # the lines changed since BASE (default: origin/main, else HEAD~1)
#   bash scripts/campaign.sh mutants crate PACKAGE [FILE_GLOB...]   # scripts/mutants.sh PACKAGE ...
# SHARD=k/n takes a fixed sample (every n-th mutant, round robin), JOBS=2 tests two at a time.
# The changed lines of the plant, the FMU crates, the FMI crates and the runner are mutated
# (`cargo mutants --in-diff`), each mutant tested with the tests of the crates that test it. A
# missed mutant is listed; kill it with a test or exclude it in .cargo/mutants.toml with the reason
# it is equivalent (docs/mutants.md). Timed-out mutants count as caught (docs/mutants.md).
set -euo pipefail
cd "$(dirname "$0")/../.."
command -v cargo-mutants >/dev/null || cargo install cargo-mutants --locked --quiet
if [ "${1:-}" = crate ]; then
  shift
  out_pkg=$1
  bash scripts/mutants.sh "$@"
  [ "$out_pkg" = glider ] && out_pkg=glider-plant
  dir=$(ls -d target/mutants/"$out_pkg"* | head -n 1)
else
  base=${1:-}
  if [ -z "$base" ]; then
    base=$(git rev-parse -q --verify origin/main 2>/dev/null || git rev-parse HEAD~1)
  fi
  dir=target/mutants/campaign
  rm -rf "$dir"
  mkdir -p "$dir"
  git diff -M "$base" -- fmu/src fmu/plant/src fmu/fmi2/src fmi2/src fmu/autopilot/src fmu/ocean/src runner/src >"$dir/change.diff"
  if [ ! -s "$dir/change.diff" ]; then
    echo "figure: no mutated source changed since $base: 0 mutants"
    exit 0
  fi
  sample=()
  [ -n "${SHARD:-}" ] && sample=(--shard "$SHARD" --sharding round-robin)
  n=$(cargo mutants --workspace --in-diff "$dir/change.diff" --list | wc -l)
  echo "figure: $n mutants in the lines changed since $(git rev-parse --short=12 "$base")${SHARD:+, sample $SHARD of them tested}"
  rc=0
  cargo mutants --workspace --in-diff "$dir/change.diff" --profile mutants --jobs "${JOBS:-1}" \
    --test-package fmi2 --test-package fmi2-export --test-package glider-plant --test-package glider \
    --test-package fmu-runner --timeout 300 "${sample[@]}" -o "$dir" || rc=$?
  [ "$rc" -eq 0 ] || [ "$rc" -eq 2 ] || [ "$rc" -eq 3 ] || exit "$rc"
fi
counts=""
for k in caught missed timeout unviable; do
  counts="$counts $k $(cat "$dir/mutants.out/$k.txt" 2>/dev/null | wc -l)"
done
echo "figure:$counts"
if [ -s "$dir/mutants.out/missed.txt" ]; then
  echo "missed mutants:"
  sed 's/^/  /' "$dir/mutants.out/missed.txt"
  echo "figure: missed: $(paste -sd ';' "$dir/mutants.out/missed.txt")"
fi
