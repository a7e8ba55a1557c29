#!/usr/bin/env bash
# Runs the coverage-guided fuzz targets (fuzz/, cargo fuzz + libFuzzer with AddressSanitizer).
#
#   bash scripts/fuzz.sh [SECONDS] [TARGET...]
#
# Each target first replays its committed seed corpus (fuzz/corpus/<target>), then fuzzes for
# SECONDS (default 60) from a copy of it in target/fuzz/corpus/<target>, so the committed corpus
# only changes when someone adds to it. A crash, a timeout (one input taking over 60 s: the machine may be shared) or running out
# of memory (2 GiB) fails the run and leaves the input in target/fuzz/artifacts/<target>/; add it to
# the target's regression inputs (fuzz/regressions/<target>/) once fixed. One line per target is
# appended to target/fuzz/runs.csv (or $FUZZ_OUT/runs.csv): target, seconds, runs, executions per
# second, corpus size.
#
# Needs cargo-fuzz (installed with `cargo install cargo-fuzz --locked` if missing). The machine's
# stable toolchain builds the targets with RUSTC_BOOTSTRAP=1 (libFuzzer's flags are unstable).
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_PER_TARGET=${1:-60}
shift || true
ALL=(fmi_calls fmu_state model_description fmu_archive scenario ssp)
TARGETS=("${@:-${ALL[@]}}")
export RUSTC_BOOTSTRAP=1
export GLIDER_FMU=${GLIDER_FMU:-$PWD/target/fmu/Glider.fmu}
OUT=${FUZZ_OUT:-$PWD/target/fuzz}
mkdir -p "$OUT"

command -v cargo-fuzz >/dev/null || cargo install cargo-fuzz --locked --quiet
[ -f "$GLIDER_FMU" ] || cargo run --release --quiet -p glider --bin pack-fmu -- "$GLIDER_FMU" >/dev/null
: >"$OUT/build.log"
for t in "${TARGETS[@]}"; do
  cargo fuzz build -O "$t" >>"$OUT/build.log" 2>&1 || { tail -n 30 "$OUT/build.log" >&2; exit 1; }
done
[ -f "$OUT/runs.csv" ] || echo "target,seconds,runs,exec_per_s,corpus_files" >"$OUT/runs.csv"

for t in "${TARGETS[@]}"; do
  bin=fuzz/target/x86_64-unknown-linux-gnu/release/$t
  work=$OUT/corpus/$t
  art=$OUT/artifacts/$t
  mkdir -p "$work" "$art"
  cp -r fuzz/corpus/"$t"/. "$work"/
  # The regression inputs (earlier findings) and the seeds must all pass before new fuzzing.
  replay=(fuzz/corpus/"$t")
  [ -d fuzz/regressions/"$t" ] && replay+=(fuzz/regressions/"$t")
  ASAN_OPTIONS=detect_leaks=1 "$bin" -runs=0 -timeout=60 -rss_limit_mb=2048 "${replay[@]}" >"$OUT/$t-replay.log" 2>&1 \
    || { tail -n 40 "$OUT/$t-replay.log" >&2; echo "fuzz: $t fails on its committed inputs" >&2; exit 1; }
  ASAN_OPTIONS=detect_leaks=1 "$bin" -max_total_time="$SECONDS_PER_TARGET" -timeout=60 -rss_limit_mb=2048 \
    -artifact_prefix="$art/" -print_final_stats=1 "$work" >"$OUT/$t.log" 2>&1 \
    || { tail -n 40 "$OUT/$t.log" >&2; echo "fuzz: $t found a failing input in $art" >&2; exit 1; }
  runs=$(grep -oE '^Done [0-9]+ runs' "$OUT/$t.log" | tail -n 1 | grep -oE '[0-9]+' || echo 0)
  eps=$(awk -v r="$runs" -v s="$SECONDS_PER_TARGET" 'BEGIN { printf "%.0f", r / s }')
  files=$(find "$work" -type f | wc -l)
  echo "$t,$SECONDS_PER_TARGET,$runs,$eps,$files" >>"$OUT/runs.csv"
  echo "fuzz $t: $runs runs in $SECONDS_PER_TARGET s ($eps/s), corpus $files files, no failure"
done
