#!/usr/bin/env bash
# The short memory check (valgrind memcheck): zero errors and zero bytes definitely lost in
#   1. one whole glider mission through the runner with its case in a worker process, both
#      processes traced (tests/memcheck/mission.yaml: the packed FMU dlopened by the worker, one
#      1000 m cycle, MCAP written): the runner's batch, its worker protocol and the Glider FMU;
#   2. the system of the Glider, Autopilot and Ocean FMUs for 600 s (tests/memcheck/system.yaml),
#      in the runner's process: one scenario for each of the other two FMUs and the master.
# The full check (also the FMI misuse tests and the runner's C-fixture tests) is the memcheck
# campaign, `bash scripts/campaign.sh memcheck` (docs/testing.md). Reports in target/memcheck/.
set -euo pipefail
cd "$(dirname "$0")/../.."
OUT=target/memcheck
rm -rf "$OUT"
mkdir -p "$OUT"
# shellcheck source=scripts/lib/memcheck.sh
source scripts/lib/memcheck.sh
[ -f target/fmu/Autopilot.fmu ] && [ -f target/fmu/Ocean.fmu ] || bash scripts/test.d/10-pack-fmu.sh >/dev/null
cargo build --release --quiet -p fmu-runner --bin fmu-runner
memcheck_workers mission target/release/fmu-runner run tests/memcheck/mission.yaml -o "$OUT/mission" -j 1 --isolation process
grep -q ',passed,,terminated by the FMU,' "$OUT/mission/summary.csv" \
  || { cat "$OUT/mission/summary.csv" >&2; echo "the memcheck mission did not fly its cycle to the end" >&2; exit 1; }
memcheck system target/release/fmu-runner run tests/memcheck/system.yaml -o "$OUT/system" -j 1 --isolation none
grep -q ',passed,' "$OUT/system/summary.csv" || { cat "$OUT/system/summary.csv" >&2; echo "the memcheck system did not pass" >&2; exit 1; }
