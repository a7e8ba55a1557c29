#!/usr/bin/env bash
# Mutation testing with cargo-mutants (configuration in .cargo/mutants.toml):
#
#   bash scripts/mutants.sh fmi2          # the FMI definitions, with the export layer's and the glider's tests
#   bash scripts/mutants.sh fmi2-export   # the export layer, with the glider's tests (its C-ABI tests)
#   bash scripts/mutants.sh glider [FILE_GLOB...]   # the plant (crate glider-plant), e.g. 'fmu/plant/src/physics/*.rs'
#   bash scripts/mutants.sh glider-plant [FILE_GLOB...]   # the plant with its own tests only
#   bash scripts/mutants.sh runner [FILE_GLOB...]   # the runner (crate fmu-runner), with its own tests
#   SHARD=0/20 bash scripts/mutants.sh glider 'fmu/plant/src/physics/*.rs'   # a fixed sample: every 20th
#   JOBS=2 ...                            # two mutants at a time
#
# Writes target/mutants/<package>/mutants.out (caught.txt, missed.txt, timeout.txt, unviable.txt)
# and prints the counts. A missed mutant is a change to the code that no test notices: kill it
# with a test, or list it in docs/mutants.md with the reason it is equivalent. Installs
# cargo-mutants if it is missing. Not part of the test command: a whole crate takes from a minute
# (fmi2) to hours (glider) on two cores.
set -euo pipefail
cd "$(dirname "$0")/.."
name=${1:?package: fmi2, fmi2-export, glider, glider-plant or runner}
pkg=$name
shift
command -v cargo-mutants >/dev/null || cargo install cargo-mutants --locked --quiet
# The FMI crates are tested through their callers too: the glider's C-ABI tests exercise the
# export layer. cargo-mutants times its baseline with the mutated crate's own tests only and sets
# the test timeout from that, which would time out the callers' tests: the timeout is given here.
case "$pkg" in
  fmi2) tests=(--test-package fmi2 --test-package fmi2-export --test-package glider --timeout 300) ;;
  fmi2-export) tests=(--test-package fmi2-export --test-package glider --timeout 300) ;;
  # the plant lives in glider-plant; the glider crate (its FMU) holds most of its tests
  glider) pkg=glider-plant; tests=(--test-package glider-plant --test-package glider) ;;
  # the plant crate's own tests alone: what `cargo test -p glider-plant` catches
  glider-plant) tests=(--test-package glider-plant) ;;
  # the runner's tests run the C fixture FMUs (tests/fixtures, built by each test binary)
  runner) pkg=fmu-runner; tests=(--test-package fmu-runner --timeout 300) ;;
  *) echo "unknown package $pkg" >&2; exit 2 ;;
esac
files=()
for f in "$@"; do files+=(--file "$f"); done
# A fixed sample: shard k/n, round robin (every n-th mutant), the same mutants every time.
sample=()
[ -n "${SHARD:-}" ] && sample=(--shard "$SHARD" --sharding round-robin)
out=target/mutants/$name${SHARD:+-shard-${SHARD/\//of}}
mkdir -p "$out"
rc=0
cargo mutants -p "$pkg" --profile mutants --jobs "${JOBS:-1}" "${tests[@]}" "${files[@]}" "${sample[@]}" -o "$out" || rc=$?
# cargo-mutants exits 2 when mutants were missed, 3 on timeouts: the report is the result.
for k in caught missed timeout unviable; do
  printf '%-9s %s\n' "$k" "$(cat "$out/mutants.out/$k.txt" 2>/dev/null | wc -l)"
done
exit $(( rc == 0 || rc == 2 || rc == 3 ? 0 : rc ))
