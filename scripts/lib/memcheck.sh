#!/usr/bin/env bash
# What the memory checks share (the test command's short memcheck, scripts/test.d/35-memcheck.sh,
# and the full memcheck campaign, scripts/campaign.d/memcheck.sh). Sourced with OUT set to the
# folder of the reports: installs valgrind if missing, and defines
#   memcheck NAME CMD...          CMD under memcheck, its report in $OUT/NAME.log
#   memcheck_workers NAME CMD...  CMD and every process it starts, a report per process
#   test_binaries CARGO_ARGS...   the test binaries of the given cargo targets, built first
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


# Runs "$@" with every child process traced, each into $OUT/$name.<pid>.log; fails on an error or
# a definite leak in any of them, and when fewer than two processes were traced (the runner and
# at least one case worker).
memcheck_workers() {
  local name=$1; shift
  local t0; t0=$(date +%s)
  valgrind --trace-children=yes --leak-check=full --errors-for-leak-kinds=definite --show-leak-kinds=definite \
    --num-callers=30 --log-file="$OUT/$name.%p.log" "$@" >"$OUT/$name.out" 2>&1 \
    || { tail -n 40 "$OUT/$name.out" >&2; exit 1; }
  local logs=("$OUT"/"$name".*.log)
  [ "${#logs[@]}" -ge 2 ] || { echo "memcheck $name: expected the runner's and its worker's logs, got ${#logs[@]}" >&2; exit 1; }
  for log in "${logs[@]}"; do
    grep -q 'ERROR SUMMARY: 0 errors' "$log" || { tail -n 80 "$log" >&2; echo "memcheck $name FAILED: $log" >&2; exit 1; }
    if grep -q 'definitely lost: [1-9]' "$log"; then tail -n 80 "$log" >&2; echo "memcheck $name: a definite leak in $log" >&2; exit 1; fi
  done
  echo "memcheck $name: ${#logs[@]} processes, 0 errors and 0 bytes definitely lost in each ($(( $(date +%s) - t0 )) s)"
}
