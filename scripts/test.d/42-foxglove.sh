#!/usr/bin/env bash
# Foxglove opens the runner's files: the reader Foxglove itself uses (npm @mcap/core's
# McapIndexedReader, @foxglove/rosmsg2-serialization for ros2msg, the wasm lz4/zstd decoders),
# pinned by tests/foxglove/package-lock.json and installed into target/foxglove, reads every kind
# of file the runner writes and decodes every message (tests/foxglove/check.mjs): both formats
# under each compression, a system's file, failed cases' files (an fmi2Error, a stalled glider),
# a metrics-only file, the glider's, and every framing setting of the logging benchmark. The
# settings without message indexes are refused by that reader, and the check must say so. The
# glider's and the system's files carry a pose (/tf, /track): each message validates against
# npm @foxglove/schemas (ajv), and the transforms equal the pose of the outputs (--pose).
set -euo pipefail
cd "$(dirname "$0")/../.."
OUT=target/foxglove-check
NODE_DIR=target/foxglove
rm -rf "$OUT"
mkdir -p "$OUT" "$NODE_DIR"

# The reader, installed from the committed lock (once per lock: a stamp holds its hash).
cp tests/foxglove/package.json tests/foxglove/package-lock.json tests/foxglove/check.mjs "$NODE_DIR/"
LOCK_SUM=$(sha256sum tests/foxglove/package-lock.json | cut -d' ' -f1)
if [ "$(cat "$NODE_DIR/.installed" 2>/dev/null)" != "$LOCK_SUM" ]; then
  (cd "$NODE_DIR" && npm ci --no-audit --no-fund --ignore-scripts)
  echo "$LOCK_SUM" > "$NODE_DIR/.installed"
fi
CHECK=(node "$NODE_DIR/check.mjs")

python3 tests/fixtures/build.py "$OUT/fixtures"
cargo build --release -p fmu-runner --bin fmu-runner
R=target/release/fmu-runner

# Both formats under every compression, on the fixture with Real, Integer, Boolean and String
# outputs (several chunks: 64 KiB of messages is passed well before the end).
for format in ros2msg json; do
  for compression in lz4 zstd none; do
    cat > "$OUT/fixtures/mixed-$format-$compression.yaml" <<YAML
fmu: mixed.fmu
stop_time: 20.0
step: 0.001
format: $format
compression: $compression
matrix:
  product:
    k: [0.5, 3.0]
YAML
    "$R" run "$OUT/fixtures/mixed-$format-$compression.yaml" -o "$OUT/mixed-$format-$compression" -j 2
  done
done

# A system's file (a topic per instance, /connections), in both formats.
for format in ros2msg json; do
  cat > "$OUT/fixtures/chain-$format.yaml" <<YAML
system:
  instances:
    a: { fmu: integrator.fmu, step_multiple: 2 }
    b: { fmu: gain.fmu }
    g1: { fmu: gain.fmu }
  connections:
    - { from: a.x, to: b.u }
    - { from: b.y, to: g1.u }
stop_time: 6.0
step: 0.5
format: $format
parameters: { a.u: 1.0, a.x0: 1.0, b.k: 3.0 }
pose: { frame: $([ "$format" = json ] && echo NED || echo ENU), x: a.x, y: b.y, z: g1.y, roll: a.x, pitch: b.y, yaw: g1.y, track_every: 2 }
YAML
  "$R" run "$OUT/fixtures/chain-$format.yaml" -o "$OUT/chain-$format"
done

# A failed case's file (fmi2Error half way) and a metrics-only one (no message at all).
cat > "$OUT/fixtures/failer.yaml" <<'YAML'
fmu: failer.fmu
stop_time: 2.0
step: 0.01
parameters: { fail_time: 1.0 }
YAML
"$R" run "$OUT/fixtures/failer.yaml" -o "$OUT/failer" || true
grep -q ',failed,' "$OUT/failer/summary.csv"
cat > "$OUT/fixtures/metrics-only.yaml" <<'YAML'
fmu: mixed.fmu
stop_time: 2.0
step: 0.01
log_samples: false
YAML
"$R" run "$OUT/fixtures/metrics-only.yaml" -o "$OUT/metrics-only"

# The glider: one cycle of the default mission turned east by its heading loop at 600 s (rolled
# up to 33 degrees, the heading from 0 to 1.5 rad: every angle of the pose moves), and a stalled
# one (a failed case, FailsCase).
cargo run --release -p glider --bin pack-fmu -- target/fmu/Glider.fmu
cat > "$OUT/glider.yaml" <<YAML
fmu: $PWD/target/fmu/Glider.fmu
stop_time: 40000.0
step: 10.0
parameters: { autopilot.max_cycles: 1 }
events:
  - { time: 600.0, set: { control.heading_hold: true, control.heading: 1.5 } }
pose: { frame: NED, x: position.x, y: position.y, z: depth, roll: attitude.roll, pitch: attitude.pitch, yaw: attitude.heading }
matrix:
  cases:
    - { name: preset, set: {} }
    - { name: stalls, set: { engine.dive_ballast: 0.0004 } }
metrics: { range_per_energy: [final] }
YAML
"$R" run "$OUT/glider.yaml" -o "$OUT/glider" || true
grep ',stalls,' "$OUT/glider/summary.csv" | grep -q ',failed,'

"${CHECK[@]}" "$OUT"/mixed-* "$OUT/failer" "$OUT/metrics-only" --pose "$OUT"/chain-* "$OUT/glider"

# Every framing setting of the logging benchmark (the writer the runner uses, on glider samples).
# The ones without message indexes are the framing Foxglove refuses.
cargo bench -p fmu-runner --bench logging -- --steps 2000 --repeat 1 --keep "$PWD/$OUT/framings" > "$OUT/framings.txt"  # the bench runs in runner/
mkdir -p "$OUT/unindexed"
mv "$OUT"/framings/*-no-message-indexes.mcap "$OUT"/framings/*-neither.mcap "$OUT/unindexed/"
"${CHECK[@]}" "$OUT/framings"
if "${CHECK[@]}" "$OUT/unindexed" > "$OUT/unindexed.txt" 2>&1; then
  echo "files without message indexes were expected to be refused by the indexed reader" >&2
  exit 1
fi
grep -q "chunk index without message indexes" "$OUT/unindexed.txt"
echo "without message indexes: $(grep -c '^FAILED' "$OUT/unindexed.txt") files refused by the indexed reader, as expected"
