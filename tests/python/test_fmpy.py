"""FMI conformance of the packed Glider.fmu with the pinned fmpy (scripts/test.d/30-fmi-conformance.sh).

Run: $GLIDER_PYTHON tests/python/test_fmpy.py target/fmu/Glider.fmu DRIVE_FMU_BINARY
Prints 'N passed, N failed' and exits non-zero on any failure.
"""
import ctypes
import csv
import math
import os
import subprocess
import sys
import tempfile
import traceback

import fmpy
from fmpy import read_model_description, simulate_fmu, extract
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, fmi2Error, fmi2LastSuccessfulTime
from fmpy.validation import validate_fmu

FMU = sys.argv[1]
DRIVE = sys.argv[2]
MD = read_model_description(FMU)
VR = {v.name: v.valueReference for v in MD.modelVariables}
TYPE = {v.name: v.type for v in MD.modelVariables}
OUTPUTS = [v.name for v in MD.modelVariables if v.causality == 'output']
REAL_OUTPUTS = [n for n in OUTPUTS if TYPE[n] == 'Real']


def close(a, b, tol=1e-12):
    return abs(a - b) <= tol * max(1.0, abs(b))


def test_validate_zero_problems():
    problems = validate_fmu(FMU)
    assert problems == [], "fmpy validate_fmu problems:\n" + "\n".join(problems)


def test_default_experiment_matches_rust_c_abi_driver():
    ex = MD.defaultExperiment
    stop, step = float(ex.stopTime), float(ex.stepSize)
    # fmpy's own defaults (it coarsens the output interval to <= 1000 points) ...
    res = simulate_fmu(FMU)
    assert len(res) > 100, len(res)
    assert math.isclose(res['time'][-1], stop), (res['time'][-1], stop)
    # ... and every communication step of the DefaultExperiment, compared with Rust.
    res = simulate_fmu(FMU, output_interval=step)
    assert math.isclose(res['time'][-1], stop), (res['time'][-1], stop)
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, 'rust.csv')
        subprocess.run([DRIVE, FMU, out, repr(stop), repr(step)], check=True)
        with open(out) as f:
            rows = list(csv.DictReader(f))
    assert len(rows) == len(res), (len(rows), len(res))
    names = [n for n in res.dtype.names]
    assert set(OUTPUTS) <= set(names), set(OUTPUTS) - set(names)
    worst = (0.0, '')
    for i, row in enumerate(rows):
        for n in names:
            a = float(res[n][i])
            b = float(row[n])
            if not close(a, b):
                raise AssertionError(f"row {i} (t={row['time']}) {n}: fmpy {a!r} vs Rust C ABI {b!r}")
            worst = max(worst, (abs(a - b), n))
    # The run must actually do something: the glider dives and comes back.
    depth = [float(r['depth']) for r in rows] if 'depth' in rows[0] else None
    if depth:
        assert max(depth) > 100.0, max(depth)
    print(f"  {len(rows)} rows x {len(names)} columns equal to 1e-12 (max abs diff {worst[0]:.3g})")


class Log:
    def __init__(self):
        self.lines = []
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = fmi2CallbackLoggerTYPE(self._log)
        from fmpy.logging import addLoggerProxy
        addLoggerProxy(ctypes.byref(self.callbacks))

    def _log(self, env, name, status, category, message):
        self.lines.append((status, category.decode(), message.decode()))

    def has(self, *needles):
        return any(all(n in m for n in needles) for _, _, m in self.lines)


def slave(d, log=None):
    fmu = FMU2Slave(guid=MD.guid, unzipDirectory=d, modelIdentifier=MD.coSimulation.modelIdentifier, instanceName='t')
    fmu.instantiate(callbacks=None if log is None else log.callbacks)
    return fmu


def outputs(fmu):
    return fmu.getReal([VR[n] for n in REAL_OUTPUTS])


def start(fmu):
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()


def test_fmu_state_and_serialisation_round_trip():
    d = str(extract(FMU))
    fmu = slave(d)
    start(fmu)
    t, h = 0.0, 1.0
    for _ in range(300):
        fmu.doStep(t, h)
        t += h
    s = fmu.getFMUstate()
    ref = []
    for k in range(50):
        fmu.doStep(t + k * h, h)
        ref.append(outputs(fmu))
    fmu.setFMUstate(s)
    again = []
    for k in range(50):
        fmu.doStep(t + k * h, h)
        again.append(outputs(fmu))
    assert again == ref, "get/set FMU state did not roll back exactly"
    blob = fmu.serializeFMUstate(s)
    fmu.freeFMUstate(s)
    fmu.terminate()
    fmu.freeInstance()
    # Restore in a fresh instance of this process...
    other = slave(d)
    s2 = other.deSerializeFMUstate(blob)
    other.setFMUstate(s2)
    got = []
    for k in range(50):
        other.doStep(t + k * h, h)
        got.append(outputs(other))
    assert got == ref, "deserialised state did not continue bit-identically"
    other.freeFMUstate(s2)
    other.terminate()
    other.freeInstance()
    # ... and in a fresh process.
    with tempfile.TemporaryDirectory() as td:
        blob_path = os.path.join(td, 'state.bin')
        with open(blob_path, 'wb') as f:
            f.write(bytes(blob))
        code = f"""
import sys, json
sys.argv = ['x', {FMU!r}, {DRIVE!r}]
sys.path.insert(0, {os.path.dirname(os.path.abspath(__file__))!r})
import test_fmpy as T
fmu = T.slave({d!r})
s = fmu.deSerializeFMUstate(open({blob_path!r}, 'rb').read())
fmu.setFMUstate(s)
out = []
for k in range(50):
    fmu.doStep({t!r} + k * {h!r}, {h!r})
    out.append([x.hex() for x in T.outputs(fmu)])
print(json.dumps(out))
"""
        r = subprocess.run([sys.executable, '-c', code], check=True, capture_output=True, text=True)
        import json
        child = json.loads(r.stdout.strip().splitlines()[-1])
        assert child == [[x.hex() for x in row] for row in ref], "fresh-process restore differs"


def test_errors_are_reported_and_the_host_survives():
    d = extract(FMU)
    log = Log()
    fmu = slave(d, log)
    # A step before initialisation is an error with a log line naming the function and state.
    try:
        fmu.doStep(0.0, 1.0)
        raise AssertionError("doStep before initialization did not fail")
    except FMICallException as e:
        assert e.status == fmi2Error
    assert log.has('fmi2DoStep', 'instantiated'), log.lines
    fmu.reset()
    start(fmu)
    try:
        fmu.doStep(5.0, 1.0)
        raise AssertionError("non-continuing communication point accepted")
    except FMICallException as e:
        assert e.status == fmi2Error
    assert log.has('fmi2DoStep', 'currentCommunicationPoint = 5.0', 'does not continue'), log.lines
    fmu.reset()
    start(fmu)
    inputs = [v for v in MD.modelVariables if v.causality == 'input' and v.type == 'Real']
    assert inputs, "the FMU has Real inputs"
    try:
        fmu.setReal([inputs[0].valueReference], [float('nan')])
        raise AssertionError("NaN input accepted")
    except FMICallException as e:
        assert e.status == fmi2Error
    assert log.has('fmi2SetReal', inputs[0].name, 'NaN'), log.lines
    fmu.reset()
    bounded = [v for v in MD.modelVariables if v.causality == 'parameter' and v.type == 'Real' and v.max is not None]
    p = bounded[0]
    bad = float(p.max) + 1.0
    try:
        fmu.setReal([p.valueReference], [bad])
        raise AssertionError("out-of-range parameter accepted")
    except FMICallException as e:
        assert e.status == fmi2Error
    assert log.has('fmi2SetReal', p.name, repr(bad)), log.lines
    fmu.reset()
    start(fmu)
    fmu.doStep(0.0, 1.0)
    assert fmu.getRealStatus(fmi2LastSuccessfulTime) == 1.0
    fmu.terminate()
    fmu.freeInstance()


def test_the_route_as_a_string_parameter():
    """fmpy reads the String parameter nav.waypoints from the description, sets it, reads it back
    and flies it (docs/physics.md §18.1); a malformed route is refused at the exit of
    initialization mode, the log naming the character position."""
    v = next(v for v in MD.modelVariables if v.name == 'nav.waypoints')
    assert (v.type, v.causality, v.variability, v.start) == ('String', 'parameter', 'fixed', ''), vars(v)
    route = '2000,0; 2000,800'
    # fmpy's logger proxy forwards every FMU's messages to the last Python logger registered: a
    # live one is registered here (an earlier test's Log is gone), and it sees the mission's end
    sim_log = Log()
    r = simulate_fmu(FMU, stop_time=20000.0, output_interval=60.0,
                     start_values={'nav.waypoints': route, 'autopilot.dive_depth': 200.0},
                     output=['nav.active', 'position.x', 'position.y'])
    active = [int(a) for a in r['nav.active']]
    assert active[0] == 0 and active[-1] == 2 and sorted(active) == active, active
    assert r['time'][-1] < 20000.0, "the mission ends after the last waypoint"
    assert sim_log.has('fmi2DoStep', 'mission complete'), sim_log.lines
    assert r['position.x'].max() > 1800.0 and r['position.y'][-1] > 500.0, (r['position.x'].max(), r['position.y'][-1])
    d = extract(FMU)
    fmu = slave(d)
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.setString([VR['nav.waypoints']], [route])
    assert fmu.getString([VR['nav.waypoints']]) == [route.encode()], fmu.getString([VR['nav.waypoints']])
    fmu.exitInitializationMode()
    fmu.terminate()
    fmu.freeInstance()
    log = Log()
    fmu = slave(d, log)
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.setString([VR['nav.waypoints']], ['2000,0; 2000,x'])
    try:
        fmu.exitInitializationMode()
        raise AssertionError("a malformed route was accepted")
    except FMICallException as e:
        assert e.status == fmi2Error
    assert log.has('fmi2ExitInitializationMode', 'nav.waypoints', 'at character 14', "found 'x'"), log.lines
    fmu.freeInstance()
    print(f"  nav.waypoints = {route!r}: waypoints reached {active[-1]}, mission ended at t = {r['time'][-1]:.0f} s")


def main():
    tests = [(n, f) for n, f in sorted(globals().items()) if n.startswith('test_') and callable(f)]
    passed = failed = 0
    for name, f in tests:
        try:
            f()
            passed += 1
            print(f"ok   {name}")
        except Exception:
            failed += 1
            print(f"FAIL {name}")
            traceback.print_exc()
    print(f"fmpy {fmpy.__version__}: {passed} passed, {failed} failed")
    sys.exit(1 if failed else 0)


if __name__ == '__main__':
    main()
