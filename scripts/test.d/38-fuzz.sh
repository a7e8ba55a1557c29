#!/usr/bin/env bash
# The fuzz targets in CI: every target replays its committed seed corpus and regression inputs,
# then fuzzes for a short bounded time (FUZZ_SECONDS, default 15 s each). Longer campaigns:
# `bash scripts/fuzz.sh 600`. See scripts/fuzz.sh and docs/reliability.md.
set -euo pipefail
cd "$(dirname "$0")/../.."
# Its own folder, so that a longer campaign running meanwhile keeps its logs and figures apart.
FUZZ_OUT=${FUZZ_OUT:-$PWD/target/fuzz-ci} bash scripts/fuzz.sh "${FUZZ_SECONDS:-15}"
