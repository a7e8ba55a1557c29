#!/usr/bin/env bash
# The runner under load: studies of 100, 1,000 and 10,000 cases of the `mixed` C fixture (1 s in
# steps of 0.1 s, metrics only), run by the release runner on 2 threads, in-process and with the
# cases in worker processes. Prints, per study: cases, isolation, wall time (s), peak resident
# memory of the runner (MB, /usr/bin/time), and the output folder's size.
#   usage: bash scripts/load-study.sh [N ...]       (default: 100 1000 10000)
set -euo pipefail
cd "$(dirname "$0")/.."
W=target/load-study
rm -rf "$W"
mkdir -p "$W"
python3 tests/fixtures/build.py "$W/fixtures" > /dev/null
cargo build -q --release -p fmu-runner --bin fmu-runner
printf 'cases\tisolation\twall_s\tpeak_rss_mb\tfolder\n'
for n in "${@:-100 1000 10000}"; do
  for n1 in $n; do
    python3 - "$n1" "$PWD/$W/fixtures/mixed.fmu" > "$W/s$n1.yaml" <<'PY'
import sys
n, fmu = int(sys.argv[1]), sys.argv[2]
print(f"fmu: {fmu}\nstop_time: 1\nstep: 0.1\nlog_samples: false\nmatrix:\n  product:\n    k: [" +
      ", ".join(repr(1 + i / n) for i in range(n)) + "]\nmetrics:\n  lag.x: [final]")
PY
    for iso in none process; do
      rm -rf "$W/out"
      /usr/bin/time -o "$W/time" -f '%e %M' target/release/fmu-runner run "$W/s$n1.yaml" -o "$W/out" -j 2 --isolation "$iso" 2> "$W/log" || { tail -5 "$W/log"; exit 1; }
      read -r wall kb < "$W/time"
      printf '%s\t%s\t%s\t%.1f\t%s\n' "$n1" "$iso" "$wall" "$(echo "$kb / 1024" | bc -l)" "$(du -sh "$W/out" | cut -f1)"
    done
  done
done
rm -rf "$W"
