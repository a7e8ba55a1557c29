#!/usr/bin/env bash
# Creates target/venv with the pinned Python packages the tests use (fmpy, mcap reader, libcosimpy, pandas).
set -euo pipefail
cd "$(dirname "$0")/../.."
VENV=target/venv
REQ=tests/python/requirements.txt
if [ ! -x "$VENV/bin/python" ] || ! cmp -s "$REQ" "$VENV/requirements.installed"; then
  rm -rf "$VENV"
  python3 -m venv "$VENV"
  "$VENV/bin/python" -m pip install --quiet --disable-pip-version-check -r "$REQ"
  cp "$REQ" "$VENV/requirements.installed"
fi
"$VENV/bin/python" -c 'import fmpy, mcap, libcosimpy, pandas; print("fmpy", fmpy.__version__)'
