#!/usr/bin/env bash
# Full valgrind memcheck: a whole mission in-process and in a worker, the system of three FMUs, the FMI misuse tests, the runner's C-fixture tests.
#   bash scripts/campaign.sh memcheck   (about 4 min on 2 cores; the test command runs the short one, stage 35)
# Zero errors and zero bytes definitely lost in
#   1. one whole glider mission through the runner (tests/memcheck/mission.yaml: the packed FMU,
#      dlopened, one 1000 m cycle, MCAP written), in the runner's process and again with its case in
#      a worker process (both processes traced),
#   2. the system of the Glider, Autopilot and Ocean FMUs (tests/memcheck/system.yaml),
#   3. the FMI misuse tests through the C ABI: the export layer's call-state matrix and toy-slave
#      tests, and the glider's own C-ABI tests,
#   4. the runner's tests with the C fixture FMUs (every FMI type, an FMU that fails, one that
#      stops itself, timeouts, bad archives, systems of them), in process.
# Each run's report is kept in target/memcheck-full/<name>.log.
set -euo pipefail
cd "$(dirname "$0")/../.."
OUT=target/memcheck-full
rm -rf "$OUT"
mkdir -p "$OUT"
# shellcheck source=scripts/lib/memcheck.sh
source scripts/lib/memcheck.sh
bash scripts/test.d/10-pack-fmu.sh >/dev/null
cargo build --release --quiet -p fmu-runner --bin fmu-runner
n=0
memcheck mission target/release/fmu-runner run tests/memcheck/mission.yaml -o "$OUT/mission" -j 1 --isolation none; n=$((n + 1))
grep -q ',passed,,terminated by the FMU,' "$OUT/mission/summary.csv" \
  || { cat "$OUT/mission/summary.csv" >&2; echo "the memcheck mission did not fly its cycle to the end" >&2; exit 1; }
memcheck_workers worker-mission target/release/fmu-runner run tests/memcheck/mission.yaml -o "$OUT/worker-mission" -j 1 --isolation process; n=$((n + 1))
cmp "$OUT/mission/summary.csv" "$OUT/worker-mission/summary.csv"
memcheck system target/release/fmu-runner run tests/memcheck/system.yaml -o "$OUT/system" -j 1 --isolation none; n=$((n + 1))
while read -r bin; do
  memcheck "$(basename "$bin")" "$bin" --test-threads=1 -q; n=$((n + 1))
done < <(test_binaries -p fmi2-export --test call_states --test toy; test_binaries -p glider --test fmi_abi;
         test_binaries -p fmu-runner --test batch --test instance --test system)
echo "figure: $n programs under memcheck (the mission in-process and in a worker, the three-FMU system, $((n - 3)) test binaries): 0 errors, 0 bytes definitely lost"
