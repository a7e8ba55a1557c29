# Sensor-power study (seed 000 §5): Petrel-L, CGSM and HGSM at the seed-000 group-1 settings
# (m_b1 = 780 g, m_b2 = 1060 g, pitch ±17°) over the swept hotel load 0.2–3.4 W. Like is compared
# with like: the CGSM flies two surface-to-surface cycles and is measured on the second (the first
# starts from neutral); the HGSM flies its descent leg and one yo-yo (351 ↔ 1000 m) and is measured
# on the yo-yo. The FMU ends each run when its measured cycle completes (autopilot.max_cycles of
# autopilot.cycle_kind), so the stop time only guards against a stalled run and cannot bind.
# Energy by subsystem per cycle is taken from the traces (JSON messages) by glider-studies.
#   fmu-runner run scenarios/sensor-power.yaml -o target/studies/sensor-power
fmu: glider.fmu
stop_time: 250000.0
step: 5.0
output_interval: 10.0
format: json
timeout_s: 120
outputs: [depth, position.x, phase, cycle.count, energy.pump, energy.valve, energy.movable_mass,
          energy.hotel, energy.communication, energy.total]
parameters:
  vehicle.preset: 0                 # Petrel-L
matrix:
  cases:
    - {name: cgsm, set: {autopilot.mode: 1, autopilot.cycle_kind: 1, autopilot.max_cycles: 2}}  # the 2nd cycle
    - {name: hgsm, set: {autopilot.mode: 2, autopilot.cycle_kind: 3, autopilot.max_cycles: 1}}  # the 1st yo-yo
  product:
    energy.sensor_power: [0.2, 0.6, 1.0, 1.4, 1.8, 2.2, 2.6, 3.0, 3.4]   # W
metrics:
  cycle.time: [final]
  cycle.range: [final]
  cycle.energy: [final]
  range_per_energy: [final]
  cycle.count: [final]
  cycle.kind: [final]
  depth: [max]
  flow.speed: [mean]
  stalled: [max]
