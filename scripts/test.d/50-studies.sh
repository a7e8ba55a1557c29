#!/usr/bin/env bash
# Every trade study of scenarios/*.yaml, full size, through the runner library, with its key
# numbers asserted by `glider-studies run --check-docs` (Table 4 piston offsets, flown steady
# glides, the shifter-travel trend, range per energy falling with power, the optimiser's optima
# feasible and not worse than the start, ballast growing with power, the ±0.1 m/s current shift,
# the speed-peak glide angle). The same run checks that docs/studies.md and the README's
# trade-study section are what the model gives now, number for number (the speed section aside).
# Then: scenarios/wing-cases.yaml must match the plant's trims, and the runner's `optimize`
# command on one case is checked from its optimum.csv.
set -euo pipefail
cd "$(dirname "$0")/../.."
OUT=target/studies-check
rm -rf "$OUT"
cargo build --release -p glider-studies -p fmu-runner
cargo run --release -p glider --bin pack-fmu -- target/fmu/Glider.fmu   # always the current FMU
target/release/glider-studies gen --check
target/release/glider-studies run --check-docs -o "$OUT" -j 2
for f in studies.md plots/range-per-energy-vs-sensor-power.png plots/range-per-energy-vs-sensor-power.svg \
         plots/sawtooth-cgsm-hgsm.png plots/horizontal-speed-vs-glide-angle-currents.png \
         plots/shifter-travel-per-wing-case.png plots/combined-sawtooth-per-wing-case.png; do
  [ -s "$OUT/$f" ] || { echo "missing $OUT/$f"; exit 1; }
done
# The generic optimize command: one case, its optimum must be feasible and beat the start point.
target/release/fmu-runner optimize scenarios/optimize-cgsm.yaml --cases 0 -o "$OUT/optimize-cli" -j 2
python3 - "$OUT/optimize-cli" <<'PY'
import csv, sys
d = sys.argv[1]
rows = list(csv.DictReader(open(f"{d}/optimum.csv")))
assert len(rows) == 1, rows
r = rows[0]
assert r["feasible"] == "true", r
ev = list(csv.DictReader(open(f"{d}/evaluations.csv")))
start = float(ev[0]["range_per_energy.final"])
best = float(r["objective:range_per_energy.final"])
assert best >= start, (best, start)
assert int(r["evaluations"]) == len(ev), (r["evaluations"], len(ev))
print(f"optimize: {len(ev)} evaluations, range per energy {start:.5f} -> {best:.5f} m/J")
PY
