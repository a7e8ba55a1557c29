#!/usr/bin/env bash
# Mutation testing with cargo-mutants (configuration in .cargo/mutants.toml):
#
#   bash scripts/mutants.sh fmi2          # the FMI definitions, tested by the whole workspace
#   bash scripts/mutants.sh fmi2-export   # the export layer, tested by the whole workspace
#   bash scripts/mutants.sh glider [FILE_GLOB...]   # e.g. 'fmu/src/physics/*.rs'
#   SHARD=0/20 bash scripts/mutants.sh glider 'fmu/src/physics/*.rs'   # a fixed sample: every 20th
#   JOBS=2 ...                            # two mutants at a time
#
# Writes target/mutants/<package>/mutants.out (caught.txt, missed.txt, timeout.txt, unviable.txt)
# and prints the counts. A missed mutant is a change to the code that no test notices: kill it
# with a test, or list it in docs/mutants.md with the reason it is equivalent. Installs
# cargo-mutants if it is missing. Not part of the test command: a whole crate takes from a minute
# (fmi2) to hours (glider) on two cores.
set -euo pipefail
cd "$(dirname "$0")/.."
pkg=${1:?package: fmi2, fmi2-export or glider}
shift
command -v cargo-mutants >/dev/null || cargo install cargo-mutants --locked --quiet
case "$pkg" in
  fmi2) tests=(--test-workspace true) ;;
  fmi2-export) tests=(--test-workspace true) ;;
  glider) tests=(--test-package glider) ;;
  *) echo "unknown package $pkg" >&2; exit 2 ;;
esac
files=()
for f in "$@"; do files+=(--file "$f"); done
# A fixed sample: shard k/n, round robin (every n-th mutant), the same mutants every time.
sample=()
[ -n "${SHARD:-}" ] && sample=(--shard "$SHARD" --sharding round-robin)
out=target/mutants/$pkg${SHARD:+-shard-${SHARD/\//of}}
mkdir -p "$out"
rc=0
cargo mutants -p "$pkg" --profile mutants --jobs "${JOBS:-1}" "${tests[@]}" "${files[@]}" "${sample[@]}" -o "$out" || rc=$?
# cargo-mutants exits 2 when mutants were missed, 3 on timeouts: the report is the result.
for k in caught missed timeout unviable; do
  printf '%-9s %s\n' "$k" "$(wc -l <"$out/mutants.out/$k.txt" 2>/dev/null || echo 0)"
done
exit $(( rc == 0 || rc == 2 || rc == 3 ? 0 : rc ))
