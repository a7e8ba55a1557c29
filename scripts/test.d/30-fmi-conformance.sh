#!/usr/bin/env bash
# fmpy (pinned, stage 00) validates and simulates the packed FMU; the result must equal the same
# run driven from Rust through the C ABI (drive-fmu) to 1e-12; FMU state and serialisation round
# trips, in-process and in a fresh process; bad calls give fmi2Error and a log line.
set -euo pipefail
cd "$(dirname "$0")/../.."
PY="${GLIDER_PYTHON:-target/venv/bin/python}"
# Re-pack (a no-op build after stage 10) so the FMU always matches the drive-fmu binary.
cargo run --release -p glider --bin pack-fmu -- target/fmu/Glider.fmu
cargo build --release -p glider --bin drive-fmu
"$PY" tests/python/test_fmpy.py target/fmu/Glider.fmu target/release/drive-fmu
