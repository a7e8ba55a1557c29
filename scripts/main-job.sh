#!/usr/bin/env bash
# The README's main job: builds the glider FMU, runs the design card's combined matrix
# (scenarios/combined.yaml: six KMOU wing positions x sensor powers x current profiles) on every
# core with a progress bar, and draws the plots. Leaves one MCAP file per case, summary.csv and the
# plots, and prints where they are.
#   bash scripts/main-job.sh            # combined matrix -> out/main-job
#   bash scripts/main-job.sh --all      # every study of scenarios/ + docs/studies.md and docs/plots/
set -euo pipefail
cd "$(dirname "$0")/.."
OUT="${OUT:-out/main-job}"
cargo build --release -p glider -p glider-studies
cargo run --release -p glider --bin pack-fmu -- target/fmu/Glider.fmu
JOBS="$(nproc)"
if [ "${1:-}" = "--all" ]; then
  target/release/glider-studies run --docs -o "$OUT" -j "$JOBS"
else
  target/release/glider-studies run --only-combined -o "$OUT" -j "$JOBS"
fi
