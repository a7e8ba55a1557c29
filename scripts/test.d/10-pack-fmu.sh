#!/usr/bin/env bash
# Builds the release cdylib and packs target/fmu/Glider.fmu (later stages and tests use it).
set -euo pipefail
cd "$(dirname "$0")/../.."
cargo run --release -p glider --bin pack-fmu -- target/fmu/Glider.fmu
