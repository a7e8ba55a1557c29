#!/usr/bin/env bash
# Coverage-guided fuzzing of the six targets with AddressSanitizer and LeakSanitizer; the corpus merged and minimised back into fuzz/corpus/.
#   bash scripts/campaign.sh fuzz [SECONDS_PER_TARGET [TARGET...]]   (default 300 s each, every target)
# Builds the targets (cargo fuzz, sanitizer flags), replays each target's committed seeds and
# regressions, fuzzes for SECONDS from a copy of the corpus (scripts/fuzz.sh), then merges the new
# inputs into fuzz/corpus/<target> with libFuzzer's -merge=1: the committed inputs stay as they
# are, and of the new ones only those that add coverage are added. A crash fails the campaign
# and leaves its input in target/fuzz/artifacts/<target>/ (add it to fuzz/regressions/ once fixed:
# the test command replays it from then on, tests/fuzz_replay.rs).
set -euo pipefail
cd "$(dirname "$0")/../.."
secs=${1:-300}
shift || true
ALL=(fmi_calls fmu_state model_description fmu_archive scenario ssp)
TARGETS=("${@:-${ALL[@]}}")
export FUZZ_OUT=$PWD/target/fuzz
rm -f "$FUZZ_OUT/runs.csv"
bash scripts/fuzz.sh "$secs" "${TARGETS[@]}"
export RUSTC_BOOTSTRAP=1
for t in "${TARGETS[@]}"; do
  bin=fuzz/target/x86_64-unknown-linux-gnu/release/$t
  before=$(find fuzz/corpus/"$t" -type f | wc -l)
  merged=$FUZZ_OUT/merged/$t
  rm -rf "$merged"
  mkdir -p "$merged"
  # Minimise: the committed inputs stay, under their names; of the campaign's corpus only the
  # inputs that add coverage to them are kept (libFuzzer names those by their SHA-1).
  cp fuzz/corpus/"$t"/* "$merged"/
  ASAN_OPTIONS=detect_leaks=0 "$bin" -merge=1 -timeout=60 -rss_limit_mb=2048 "$merged" "$FUZZ_OUT/corpus/$t" \
    >"$FUZZ_OUT/$t-merge.log" 2>&1 || { tail -n 20 "$FUZZ_OUT/$t-merge.log" >&2; exit 1; }
  rm -rf fuzz/corpus/"$t"
  mkdir -p fuzz/corpus/"$t"
  cp "$merged"/* fuzz/corpus/"$t"/
  after=$(find fuzz/corpus/"$t" -type f | wc -l)
  IFS=, read -r _ s runs eps _ < <(grep "^$t," "$FUZZ_OUT/runs.csv" | tail -n 1)
  echo "figure: $t $runs executions in $s s ($eps/s), 0 crashes, corpus $before -> $after files"
done
