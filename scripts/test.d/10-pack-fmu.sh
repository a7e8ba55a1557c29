#!/usr/bin/env bash
# Builds the release cdylibs and packs target/fmu/Glider.fmu, Ocean.fmu and Autopilot.fmu (later
# stages and tests use them).
set -euo pipefail
cd "$(dirname "$0")/../.."
cargo run --release -p glider --bin pack-fmu -- target/fmu/Glider.fmu
cargo run --release -p glider --bin pack-fmu -- --model ocean target/fmu/Ocean.fmu
cargo run --release -p glider --bin pack-fmu -- --model autopilot target/fmu/Autopilot.fmu
