#!/usr/bin/env bash
# Lint: the tree is formatted (rustfmt.toml), clippy finds nothing (warnings denied), and every
# package resolves its dependencies with the workspace's features (scripts/lib/features-unified.sh).
set -euo pipefail
cd "$(dirname "$0")/../.."
cargo fmt --all -- --check
cargo clippy --workspace --all-targets --release -- -D warnings
bash scripts/lib/features-unified.sh
