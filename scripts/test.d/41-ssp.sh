#!/usr/bin/env bash
# The SSP export in three SSP tools (docs/systems.md, "SSP"): the glider, its autopilot and its
# ocean (scenarios/system-tide.yaml, two KMOU wing cases, 3000 s at 1 s, continuous cycles)
# written by `fmu-runner ssp --case 1` and run in FMPy's SSP runner (every case, from
# resources/cases/), libcosim and ecos (the bound case), each compared with fmu-runner's own run
# of the scenario by tests/fixtures/ssp_tools.py: libcosim and ecos equal to 1e-12, FMPy within a
# step (its pitch to 1e-6 rad from the first dive on); each tool run without the archive's values
# must not agree (the default vehicle), nor FMPy given the other case's values (12 s).
# The whole of scenarios/system-tide.yaml is exported and its SSD and every .ssv validated
# against the SSP 1.0 schemas (FMPy's copy). ecos needs Debian's libtbb12 (installed with
# apt-get if missing, as root); without it ecos is not run and the stage reports itself not run
# (exit 77) after the other checks.
# Uses the FMUs target/fmu/*.fmu packed by stage 10 and the runner built by stage 40.
set -euo pipefail
cd "$(dirname "$0")/../.."
PY="${GLIDER_PYTHON:-target/venv/bin/python}"
OUT=target/ssp-check
rm -rf "$OUT"
mkdir -p "$OUT"
cargo build --release -p fmu-runner --bin fmu-runner
R=target/release/fmu-runner
for f in Glider Autopilot Ocean; do
  [ -f "target/fmu/$f.fmu" ] || { echo "41-ssp: target/fmu/$f.fmu missing (stage 10 packs it)" >&2; exit 1; }
done

tools=fmpy,libcosim,ecos
if ! ldconfig -p | grep -q 'libtbb\.so\.12 '; then
  if [ "$(id -u)" = 0 ]; then
    echo "41-ssp: installing Debian's libtbb12 (ecos needs it) with apt-get"
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends libtbb12 >"$OUT/apt.log" 2>&1 \
      || { DEBIAN_FRONTEND=noninteractive apt-get update -qq >>"$OUT/apt.log" 2>&1 \
        && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends libtbb12 >>"$OUT/apt.log" 2>&1; } \
      || { tail -n 20 "$OUT/apt.log" >&2; echo "41-ssp: apt-get install libtbb12 failed" >&2; }
  fi
  ldconfig -p | grep -q 'libtbb\.so\.12 ' || { echo "41-ssp: NOT RUN: ecos (libtbb.so.12 missing; not root or apt-get failed)" >&2; tools=fmpy,libcosim; }
fi
"$PY" -c 'import ecospy, fmpy, libcosimpy; from ecospy import EcosLib; print("ecos", EcosLib.version(), "fmpy", fmpy.__version__)' 2>/dev/null \
  || [ "$tools" = fmpy,libcosim ]

{
  sed -n '/^system:/,/^stop_time:/p' scenarios/system-tide.yaml | sed '$d' | sed "s#\.\./target/fmu/#$PWD/target/fmu/#"
  cat <<'YAML'
stop_time: 3000.0
step: 1.0
format: json
outputs: [plant.depth, plant.position.x, plant.attitude.pitch]
parameters: { plant.vehicle.preset: 1, plant.autopilot.mode: 4, autopilot.vehicle.preset: 1, autopilot.autopilot.mode: 1, ocean.tide.amplitude_x: 0.2, ocean.tide.phase: 1.5707963267948966 }
matrix:
  zip:
    plant.vehicle.wing_case: [1, 5]
    autopilot.vehicle.wing_case: [1, 5]
YAML
} >"$OUT/tide.yaml"
"$R" run "$OUT/tide.yaml" -o "$OUT/tide-runner" -j 2
"$R" ssp "$OUT/tide.yaml" -o "$OUT/tide.ssp" --case 1
"$PY" tests/fixtures/ssp_tools.py "$OUT/tide.ssp" "$OUT/tide-runner" --step 1 --stop 3000 --case 1 --tools "$tools"

# The whole study: one .ssv per case, the SSD and every .ssv valid SSP 1.0.
"$R" ssp scenarios/system-tide.yaml -o "$OUT/system-tide.ssp"
"$PY" - "$OUT/system-tide.ssp" <<'PY'
import sys, zipfile
from fmpy.ssp.ssd import read_ssd, read_ssv
ssp = sys.argv[1]
read_ssd(ssp)  # validates the SSD and the .ssv files it binds
cases = [n for n in zipfile.ZipFile(ssp).namelist() if n.startswith("resources/cases/")]
assert len(cases) == 18, cases
for n in cases:
    assert len(read_ssv(ssp, resource=n).parameters) == 10, n
print(f"system-tide.ssp: the SSD, its bindings and {len(cases)} case files valid against the SSP 1.0 schemas")
PY
if [ "$tools" != fmpy,libcosim,ecos ]; then
  echo "41-ssp: FMPy and libcosim checked; ecos NOT RUN (see above)" >&2
  exit 77
fi
