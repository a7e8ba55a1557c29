#!/usr/bin/env bash
# The README's main job: builds the runner, the studies and the three FMUs (Glider, Ocean,
# Autopilot) in one cargo call, runs the design card's combined matrix (scenarios/combined.yaml:
# six KMOU wing positions x sensor powers x current profiles) on every core with a progress bar,
# and draws the plots. Leaves one MCAP file per case, summary.csv and the plots, and prints where
# they are and where the programs and FMUs the README's next commands use are.
#   bash scripts/main-job.sh            # combined matrix -> out/main-job
#   bash scripts/main-job.sh --all      # every study of scenarios/ + docs/studies.md and docs/plots/
set -euo pipefail
cd "$(dirname "$0")/.."
OUT="${OUT:-out/main-job}"
# One build of every binary (fmu-runner, glider-studies, pack-fmu, ...) and the FMUs' cdylibs; the
# packing below reuses it (the crate workspace-hack gives every cargo call the same features).
cargo build --release --workspace --bins
target/release/pack-fmu target/fmu/Glider.fmu
target/release/pack-fmu --model ocean target/fmu/Ocean.fmu
target/release/pack-fmu --model autopilot target/fmu/Autopilot.fmu
JOBS="$(nproc)"
if [ "${1:-}" = "--all" ]; then
  target/release/glider-studies run --docs -o "$OUT" -j "$JOBS"
else
  target/release/glider-studies run --only-combined -o "$OUT" -j "$JOBS"
fi
echo "built: target/release/fmu-runner (the runner), target/release/glider-studies, target/fmu/Glider.fmu, target/fmu/Ocean.fmu, target/fmu/Autopilot.fmu"
