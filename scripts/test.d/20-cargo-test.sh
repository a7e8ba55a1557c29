#!/usr/bin/env bash
# Every Rust test of the workspace (unit, integration, benches in test mode, doc), release profile.
# The test binaries are those of `cargo test --workspace --release --all-targets`, run two at a time
# (scripts/lib/cargo-tests.py) instead of one after another.
set -euo pipefail
cd "$(dirname "$0")/../.."
"${GLIDER_PYTHON:-python3}" scripts/lib/cargo-tests.py --workspace --release --all-targets
cargo test --workspace --release --doc
