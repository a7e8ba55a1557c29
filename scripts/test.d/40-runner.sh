#!/usr/bin/env bash
# The generic FMU runner end to end (release binary), checked from Python:
#  - C fixture FMUs (built here): the PyPI mcap reader reads every case file and finds every
#    message, the metadata and both attachments; runner vs fmpy simulate_fmu agree to 1e-12;
#    JSON output reads too; the VanDerPol fixture validates in fmpy and follows explicit Euler's
#    closed form at mu = 0.
#  - the glider (target/fmu/Glider.fmu): the smoke scenario, same checks, and 1 vs 2 threads
#    give byte-identical MCAP files and summary.csv.
set -euo pipefail
cd "$(dirname "$0")/../.."
PY="${GLIDER_PYTHON:-target/venv/bin/python}"
OUT=target/runner-check
rm -rf "$OUT"
mkdir -p "$OUT"
python3 tests/fixtures/build.py "$OUT/fixtures"
cargo build --release -p fmu-runner --bin fmu-runner
R=target/release/fmu-runner

# Fixture: parity matrix (Real/Integer/Boolean/String outputs, a last short step).
cat > "$OUT/fixtures/parity.yaml" <<'YAML'
fmu: mixed.fmu
stop_time: 2.005
step: 0.01
parameters: {label: parity}
matrix:
  product:
    k: [0.5, 3.0]
    x0: [-1.0, 2.5]
  zip:
    gain: [1.0, -2.0]
    offset: [0, 4]
YAML
"$R" run "$OUT/fixtures/parity.yaml" -o "$OUT/fixture-ros2" -j 2
"$PY" tests/fixtures/check_mcap.py "$OUT/fixture-ros2"
"$PY" tests/fixtures/fmpy_parity.py "$OUT/fixtures/mixed.fmu" "$OUT/fixture-ros2" 1e-12
sed 's/^stop_time/format: json\nstop_time/' "$OUT/fixtures/parity.yaml" > "$OUT/fixtures/parity-json.yaml"
"$R" run "$OUT/fixtures/parity-json.yaml" -o "$OUT/fixture-json" -j 2
"$PY" tests/fixtures/check_mcap.py "$OUT/fixture-json"
"$PY" tests/fixtures/fmpy_parity.py "$OUT/fixtures/mixed.fmu" "$OUT/fixture-json" 1e-12

# VanDerPol (the benchmark's cheap-step model): fmpy validates it, the runner and fmpy agree, and
# at mu = 0 fmpy's results follow explicit Euler's closed form.
"$PY" -c "import fmpy.validation, sys; p = fmpy.validation.validate_fmu(sys.argv[1]); print('VanDerPol: fmpy validation problems:', len(p)); sys.exit(1 if p else 0)" "$OUT/fixtures/vanderpol.fmu"
cat > "$OUT/fixtures/vanderpol.yaml" <<'YAML'
fmu: vanderpol.fmu
stop_time: 20.0
step: 0.01
matrix:
  product:
    mu: [0.0, 1.0]
YAML
"$R" run "$OUT/fixtures/vanderpol.yaml" -o "$OUT/vanderpol" -j 2
"$PY" tests/fixtures/check_mcap.py "$OUT/vanderpol"
"$PY" tests/fixtures/fmpy_parity.py "$OUT/fixtures/vanderpol.fmu" "$OUT/vanderpol" 1e-12

# Glider.
cargo run --release -p glider --bin pack-fmu -- target/fmu/Glider.fmu   # always the current FMU
"$R" plan scenarios/smoke.yaml
"$R" run scenarios/smoke.yaml -o "$OUT/smoke-j1" -j 1
"$R" run scenarios/smoke.yaml -o "$OUT/smoke-j2" -j 2
for f in "$OUT"/smoke-j1/*.mcap; do
  cmp "$f" "$OUT/smoke-j2/$(basename "$f")"
done
# summary.csv is deterministic (wall time is in timing.csv): byte for byte.
cmp "$OUT/smoke-j1/summary.csv" "$OUT/smoke-j2/summary.csv"
echo "1 and 2 threads: $(ls "$OUT"/smoke-j1/*.mcap | wc -l) byte-identical MCAP files, byte-identical summary.csv"
"$PY" tests/fixtures/check_mcap.py "$OUT/smoke-j1"
"$PY" tests/fixtures/fmpy_parity.py target/fmu/Glider.fmu "$OUT/smoke-j1" 1e-12
# `export`: the tables pandas reads equal the case files the PyPI reader decodes (CDR and JSON,
# Real/Integer/Boolean/String columns, a failed or refused case's header alone), per case and long,
# and summary.csv with its units (tests/fixtures/check_export.py).
for study in fixture-ros2 fixture-json smoke-j1; do
  "$R" export "$OUT/$study" -o "$OUT/export-$study"
  "$PY" tests/fixtures/check_export.py "$OUT/$study" "$OUT/export-$study"
  "$R" export "$OUT/$study" -o "$OUT/export-$study-long" --long
  "$PY" tests/fixtures/check_export.py "$OUT/$study" "$OUT/export-$study-long" --long
done
"$R" run scenarios/smoke-events.yaml -o "$OUT/smoke-events" -j 2
"$PY" tests/fixtures/check_mcap.py "$OUT/smoke-events"
# Both integrators through the runner and through fmpy (bit for bit), and the error-controlled
# one within 1e-4 of the fine RK4 reference on every wing case, closer than RK4 at its default.
"$R" run scenarios/integrators.yaml -o "$OUT/integrators" -j 2
"$PY" tests/fixtures/check_mcap.py "$OUT/integrators"
"$PY" tests/fixtures/fmpy_parity.py target/fmu/Glider.fmu "$OUT/integrators" 1e-12
"$PY" - "$OUT/integrators/summary.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert len(rows) == 9 and all(r["status"] == "passed" for r in rows), rows
by = {(r["name"], r["vehicle.wing_case"]): r for r in rows}
keys = ["cycle.range.final", "cycle.time.final", "cycle.energy.final"]
for w in ["1", "5", "6"]:
    ref = by[("rk4-fine", w)]
    err = {k: max(abs(float(by[(k, w)][m]) / float(ref[m]) - 1) for m in keys) for k in ["rk4-default", "rosenbrock"]}
    assert max(abs(float(by[(k, w)]["attitude.pitch.max"])) for k in ["rk4-default", "rosenbrock"]) < 1.0
    assert err["rosenbrock"] < 1e-4 and err["rosenbrock"] < err["rk4-default"], (w, err)
    print(f"integrators, KMOU case {w}: error-controlled {err['rosenbrock']:.1e}, RK4 default {err['rk4-default']:.1e} from RK4 at 0.02 s")
PY

# The glider's String parameter nav.waypoints from YAML: the route flown (metres and geographic),
# the text in summary.csv, in the case file's metadata and its String column; a malformed route
# fails its case at initialisation with the position in the error (docs/physics.md §18.1).
cat > "$OUT/route-text.yaml" <<'YAML'
fmu: ../fmu/Glider.fmu
stop_time: 12000.0
step: 30.0
output_interval: 60.0
outputs: [position.x, position.y, nav.active, nav.waypoints]
parameters: { autopilot.dive_depth: 200.0 }
matrix:
  cases:
    - { name: metres, set: { nav.waypoints: "2000,0; 2000,800" } }
    - { name: geo, set: { nav.waypoints: "geo: 45.018,-5; 45.018,-4.99", nav.origin_latitude: 45.0, nav.origin_longitude: -5.0 } }
    - { name: malformed, set: { nav.waypoints: "2000,0;;" } }
metrics: { nav.active: [final] }
YAML
"$R" run "$OUT/route-text.yaml" -o "$OUT/route-text" -j 2 || true   # one case fails by design
"$PY" tests/fixtures/check_mcap.py "$OUT/route-text"
"$PY" - "$OUT/route-text" <<'PY'
import csv, os, sys
from mcap.reader import make_reader
rows = {r["name"]: r for r in csv.DictReader(open(os.path.join(sys.argv[1], "summary.csv")))}
for name, text in [("metres", "2000,0; 2000,800"), ("geo", "geo: 45.018,-5; 45.018,-4.99")]:
    r = rows[name]
    assert r["status"] == "passed" and r["nav.waypoints"] == text and r["nav.active.final"] == "2.0", r
    with open(os.path.join(sys.argv[1], r["id"] + ".mcap"), "rb") as f:
        meta = {m.name: m.metadata for m in make_reader(f).iter_metadata()}
    assert meta["case"]["parameter.nav.waypoints"] == text, meta["case"]
bad = rows["malformed"]
assert bad["status"] == "failed" and "`nav.waypoints`" in bad["error"] and "at character 8" in bad["error"], bad
print("nav.waypoints from YAML: two routes flown to their last waypoint, the text in summary.csv and the case files; the malformed one refused at character 8")
PY

# Systems. The fixture chain (decimated source and destination, Integer and Boolean connections,
# a feedthrough chain) written as SSP runs in libcosim (libcosimpy) and in fmu-runner with the
# same Jacobi algorithm and step: every output equal to 1e-12 at every point, the outputs of the
# memoryless gains one point later in libcosim (its observer records before it sets inputs).
cat > "$OUT/fixtures/chain.yaml" <<'YAML'
system:
  instances:
    a: { fmu: integrator.fmu, step_multiple: 2 }
    b: { fmu: gain.fmu }
    c: { fmu: integrator.fmu, step_multiple: 3 }
    g1: { fmu: gain.fmu }
    g2: { fmu: gain.fmu }
  connections:
    - { from: a.x, to: b.u }
    - { from: b.y, to: c.u }
    - { from: c.x, to: g1.u }
    - { from: g1.n_plus_one, to: g2.n }
    - { from: g1.not_b, to: g2.b }
stop_time: 6.0
step: 0.5
format: json
parameters: { a.u: 1.0, a.x0: 1.0, b.k: 3.0, g1.n: 40, g1.b: true }
YAML
"$R" ssp "$OUT/fixtures/chain.yaml" -o "$OUT/chain.ssp"
"$R" run "$OUT/fixtures/chain.yaml" -o "$OUT/chain-runner"
"$PY" tests/fixtures/libcosim_run.py "$OUT/chain.ssp" "$OUT/chain-libcosim.csv" --step 0.5 --stop 6
"$PY" tests/fixtures/libcosim_parity.py "$OUT/chain.ssp" "$OUT/chain-runner" "$OUT/chain-libcosim.csv" --memoryless b,g1,g2
# The glider, its autopilot and its ocean (three FMUs of ours): the system study, every case file
# readable; and the same system in a sheared tide (the ocean reading the glider's depth) as SSP in
# libcosim and in fmu-runner: every output of the glider and the autopilot equal at every point
# of a 3000 s CGSM run at 1 s (the connections are the study's).
cargo run --release -p glider --bin pack-fmu -- --model ocean target/fmu/Ocean.fmu
cargo run --release -p glider --bin pack-fmu -- --model autopilot target/fmu/Autopilot.fmu
"$R" run scenarios/system-tide.yaml -o "$OUT/system-tide" -j 2
"$PY" tests/fixtures/check_mcap.py "$OUT/system-tide"
{
  sed -n '/^system:/,/^stop_time:/p' scenarios/system-tide.yaml | sed '$d' | sed "s#\.\./target/fmu/#$PWD/target/fmu/#"
  cat <<YAML
stop_time: 3000.0
step: 1.0
format: json
parameters: { plant.vehicle.preset: 1, plant.autopilot.mode: 4, autopilot.vehicle.preset: 1, autopilot.autopilot.mode: 1, ocean.tide.amplitude_x: 0.2, ocean.tide.period: 7200.0, ocean.current.shear_x: -0.0005 }
YAML
} >"$OUT/glider-ocean.yaml"
"$R" ssp "$OUT/glider-ocean.yaml" -o "$OUT/glider-ocean.ssp"
"$R" run "$OUT/glider-ocean.yaml" -o "$OUT/glider-ocean-runner"
"$PY" tests/fixtures/libcosim_run.py "$OUT/glider-ocean.ssp" "$OUT/glider-ocean-libcosim.csv" --step 1 --stop 3000
"$PY" tests/fixtures/libcosim_parity.py "$OUT/glider-ocean.ssp" "$OUT/glider-ocean-runner" "$OUT/glider-ocean-libcosim.csv"
