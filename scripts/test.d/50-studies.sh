#!/usr/bin/env bash
# The trade studies, checked in seconds from their committed result rows
# (scenarios/studies/results/, written by the full run `glider-studies run --docs`, which is the
# studies campaign scripts/campaign.d/studies.sh). `glider-studies check`: docs/studies.md (its
# speed section aside) and the README's trade-study section must be what the committed report
# gives, number for number, and its key numbers must hold (Table 4 piston offsets, flown steady
# glides, the shifter-travel trend, range per energy falling with power, the optima feasible and
# not worse than the start, ballast growing with power, the ±0.1 m/s current shift, the
# speed-peak glide angle, the waypoint missions dived and level); then the current FMU flies every case of the batch studies and of the
# seed-difference runs again, the waypoint study's check cases (waypoints::CHECK_CASES) again, and optimises the lowest-power case of each strategy again in full,
# and every fresh row must be its committed row byte for byte (a physics constant changed moves
# the last digits of some row). Then: scenarios/wing-cases.yaml must match the plant's trims, and
# the runner's `optimize` command on one case is checked from its optimum.csv.
set -euo pipefail
cd "$(dirname "$0")/../.."
OUT=target/studies-check
rm -rf "$OUT"
cargo build --release -p glider-studies -p fmu-runner
cargo run --release -p glider --bin pack-fmu -- target/fmu/Glider.fmu   # always the current FMU
target/release/glider-studies gen --check
target/release/glider-studies check -o "$OUT" -j 2
# The generic optimize command: one case, its optimum must be feasible and beat the start point,
# and be the committed optimum of that case, byte for byte (the command and the library agree).
target/release/fmu-runner optimize scenarios/optimize-hgsm.yaml --cases 0 -o "$OUT/optimize-cli" -j 2
python3 - "$OUT/optimize-cli" scenarios/studies/results/optimize-hgsm.optimum.csv <<'PY'
import csv, sys
d, committed = sys.argv[1], sys.argv[2]
rows = list(csv.DictReader(open(f"{d}/optimum.csv", newline="")))
assert len(rows) == 1, rows
r = rows[0]
assert r["feasible"] == "true", r
ev = list(csv.DictReader(open(f"{d}/evaluations.csv", newline="")))
start = float(ev[0]["range_per_energy.final"])
best = float(r["objective:range_per_energy.final"])
assert best >= start, (best, start)
assert int(r["evaluations"]) == len(ev), (r["evaluations"], len(ev))
old = [c for c in csv.DictReader(open(committed, newline="")) if c["id"] == r["id"]]
assert old == [r], f"optimize --cases 0 gives {r}, {committed} has {old}"
print(f"optimize: {len(ev)} evaluations, range per energy {start:.5f} -> {best:.5f} m/J, the committed optimum")
PY
