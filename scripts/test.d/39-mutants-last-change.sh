#!/usr/bin/env bash
# Mutation testing of the last change (docs/mutants.md): cargo-mutants over the lines of the
# physics, the variable binding, the rest of the plant and the FMI crates that the last commit
# changed (`--in-diff`), each mutant tested with the glider's and the FMI crates' tests. A missed
# mutant fails the stage: kill it with a test, or, if it is equivalent, exclude it in
# .cargo/mutants.toml with the reason. A change that touches none of these lines has no mutants
# and costs nothing. The whole modules take hours and are run by scripts/mutants.sh, not here.
# MUTANTS_BASE=<commit> compares with another commit than the parent.
set -euo pipefail
cd "$(dirname "$0")/../.."
base=${MUTANTS_BASE:-HEAD~1}
out=target/mutants/last-change
rm -rf "$out"
mkdir -p "$out"
if ! git rev-parse -q --verify "$base^{commit}" >/dev/null; then
  echo "mutants: there is no commit $base to compare with (a clone without history): not run"
  exit 77
fi
git diff -M "$base" -- fmu/src fmu/plant/src fmu/fmi2/src fmi2/src >"$out/change.diff"
if [ ! -s "$out/change.diff" ]; then
  echo "mutants: the change since $base touches no mutated source (fmu/src, fmu/plant/src, fmu/fmi2/src, fmi2/src): 0 mutants"
  exit 0
fi
command -v cargo-mutants >/dev/null || cargo install cargo-mutants --locked --quiet
n=$(cargo mutants --workspace --in-diff "$out/change.diff" --list | wc -l)
echo "mutants: $n mutant(s) in the lines changed since $base"
[ "$n" -eq 0 ] && exit 0
rc=0
cargo mutants --workspace --in-diff "$out/change.diff" --profile mutants \
  --test-package fmi2 --test-package fmi2-export --test-package glider-plant --test-package glider --timeout 300 -o "$out" || rc=$?
for k in caught missed timeout unviable; do
  printf '%-9s %s\n' "$k" "$(cat "$out/mutants.out/$k.txt" 2>/dev/null | wc -l)"
done
# cargo-mutants exits 2 when mutants were missed, 3 on timeouts (a timed-out mutant kept the
# tests from finishing: counted as caught, as in docs/mutants.md).
if [ "$rc" -eq 2 ]; then
  echo "missed mutants (kill each with a test, or exclude it in .cargo/mutants.toml if it is equivalent):"
  cat "$out/mutants.out/missed.txt"
  exit 1
fi
[ "$rc" -eq 0 ] || [ "$rc" -eq 3 ]
