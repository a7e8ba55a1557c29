#!/usr/bin/env bash
# Memory checking with valgrind memcheck: zero errors and zero bytes definitely lost in
#   1. one whole glider mission through the runner (tests/memcheck/mission.yaml: the packed FMU,
#      dlopened, one 1000 m cycle, MCAP written),
#   2. the FMI misuse tests through the C ABI: the export layer's call-state matrix and toy-slave
#      tests, and the glider's own C-ABI tests,
#   3. the runner's tests with the C fixture FMUs (every FMI type, an FMU that fails, one that
#      stops itself, timeouts, bad archives), in process.
# Installs valgrind with apt-get if it is missing (needs root then). Each run's report is kept in
# target/memcheck/<name>.log; the stage fails on the first error and prints its report.
set -euo pipefail
cd "$(dirname "$0")/../.."
OUT=target/memcheck
rm -rf "$OUT"
mkdir -p "$OUT"

if ! command -v valgrind >/dev/null; then
  [ "$(id -u)" = 0 ] || { echo "valgrind is missing and installing it needs root" >&2; exit 1; }
  echo "installing valgrind with apt-get"
  DEBIAN_FRONTEND=noninteractive apt-get update -qq >"$OUT/apt.log" 2>&1
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends valgrind >>"$OUT/apt.log" 2>&1 \
    || { tail -n 20 "$OUT/apt.log" >&2; exit 1; }
fi
echo "$(valgrind --version)"

# The test binaries of the given cargo targets (one path per line), built first.
test_binaries() {
  cargo test --release --no-run --message-format=json "$@" 2>/dev/null | python3 -c '
import json, sys
for line in sys.stdin:
    m = json.loads(line)
    if m.get("reason") == "compiler-artifact" and m.get("profile", {}).get("test") and m.get("executable"):
        print(m["executable"])'
}

# Runs "$@" under memcheck; the log is $OUT/$name.log. Definite leaks count as errors; still
# reachable memory (thread-pool and allocator bookkeeping that lives until exit) does not.
memcheck() {
  local name=$1; shift
  local t0; t0=$(date +%s)
  if ! valgrind --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite \
      --show-leak-kinds=definite --num-callers=30 --log-file="$OUT/$name.log" "$@" >"$OUT/$name.out" 2>&1; then
    echo "memcheck $name FAILED: $*" >&2
    tail -n 40 "$OUT/$name.out" >&2
    tail -n 80 "$OUT/$name.log" >&2
    exit 1
  fi
  local summary; summary=$(grep -E 'ERROR SUMMARY|definitely lost' "$OUT/$name.log" | sed 's/==[0-9]*== *//' | tr '\n' ' ')
  echo "memcheck $name: ${summary:-no leaks possible} ($(( $(date +%s) - t0 )) s)"
}

cargo build --release --quiet -p fmu-runner --bin fmu-runner
cargo run --release --quiet -p glider --bin pack-fmu -- target/fmu/Glider.fmu >/dev/null   # always the current FMU

# 1. The mission: the runner, the packed FMU and its MCAP file, in the runner's own process.
memcheck mission target/release/fmu-runner run tests/memcheck/mission.yaml -o "$OUT/mission" -j 1 --isolation none
grep -q ',passed,,terminated by the FMU,' "$OUT/mission/summary.csv" \
  || { cat "$OUT/mission/summary.csv" >&2; echo "the memcheck mission did not fly its cycle to the end" >&2; exit 1; }

# 1b. The same mission with its case in a worker process (the command line's default): the
# runner and its worker both checked, each process into its own log.
t0=$(date +%s)
valgrind --trace-children=yes --leak-check=full --errors-for-leak-kinds=definite --show-leak-kinds=definite \
  --num-callers=30 --log-file="$OUT/worker-mission.%p.log" \
  target/release/fmu-runner run tests/memcheck/mission.yaml -o "$OUT/worker-mission" -j 1 --isolation process \
  >"$OUT/worker-mission.out" 2>&1 || { tail -n 40 "$OUT/worker-mission.out" >&2; exit 1; }
cmp "$OUT/mission/summary.csv" "$OUT/worker-mission/summary.csv"
logs=("$OUT"/worker-mission.*.log)
[ "${#logs[@]}" -ge 2 ] || { echo "memcheck worker-mission: expected the runner's and its worker's logs, got ${#logs[@]}" >&2; exit 1; }
for log in "${logs[@]}"; do
  grep -q 'ERROR SUMMARY: 0 errors' "$log" || { tail -n 80 "$log" >&2; echo "memcheck worker-mission FAILED: $log" >&2; exit 1; }
  if grep -q 'definitely lost: [1-9]' "$log"; then tail -n 80 "$log" >&2; echo "memcheck worker-mission: a definite leak in $log" >&2; exit 1; fi
done
echo "memcheck worker-mission: ${#logs[@]} processes, 0 errors and 0 bytes definitely lost in each ($(( $(date +%s) - t0 )) s)"

# 2. The FMI misuse tests (one test thread: valgrind serialises threads anyway).
while read -r bin; do
  memcheck "$(basename "$bin")" "$bin" --test-threads=1 -q
done < <(test_binaries -p fmi2-export --test call_states --test toy; test_binaries -p glider --test fmi_abi)

# 3. The runner with the C fixture FMUs, one FMU a case and systems of them.
while read -r bin; do
  memcheck "$(basename "$bin")" "$bin" --test-threads=1 -q
done < <(test_binaries -p fmu-runner --test batch --test instance --test system)
