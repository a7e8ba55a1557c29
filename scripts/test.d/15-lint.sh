#!/usr/bin/env bash
# Lint: the tree is formatted (rustfmt.toml) and clippy finds nothing, warnings denied.
set -euo pipefail
cd "$(dirname "$0")/../.."
cargo fmt --all -- --check
cargo clippy --workspace --all-targets --release -- -D warnings
