#!/usr/bin/env bash
# Faults injected into a study run (the 180 glider cases of scenarios/combined.yaml, release
# runner, cases in worker processes), checked by tests/faults/campaign.py with the PyPI mcap
# reader:
#  - kill -9 at KILLS random moments (default 10 here; the published campaign ran 50), each
#    followed by a rerun: every file left whole, the rerun completes, summary.csv byte for byte
#    the uninterrupted run's;
#  - a full disk (the output on a 1 MiB tmpfs): exit 4 with a clear error, no partial file, and
#    a rerun with space completes to the same summary.csv; a read-only file system and an output
#    path that is a file: exit 4 with a clear error.
set -euo pipefail
cd "$(dirname "$0")/../.."
PY="${GLIDER_PYTHON:-target/venv/bin/python}"
OUT=target/faults
cargo build --release -p fmu-runner --bin fmu-runner
cargo run --release -p glider --bin pack-fmu -- target/fmu/Glider.fmu
"$PY" tests/faults/campaign.py kill target/release/fmu-runner scenarios/combined.yaml "$OUT/kill" --kills "${KILLS:-10}" --seed "${KILL_SEED:-$RANDOM}"
"$PY" tests/faults/campaign.py disk target/release/fmu-runner scenarios/combined.yaml "$OUT/disk"
rm -rf "$OUT"
