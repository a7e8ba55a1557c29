# The cases optimised by optimize-cgsm.yaml: Petrel-L in the CGSM at each swept sensor power.
fmu: glider.fmu
stop_time: 250000.0   # cannot bind: the FMU ends the run when the measured cycle completes
step: 5.0
output_interval: 20.0
timeout_s: 60
outputs: [depth, position.x]
log_samples: false                 # evaluations need their metrics only: no per-step messages
parameters:
  vehicle.preset: 0
  autopilot.mode: 1
  autopilot.max_cycles: 2
  autopilot.cycle_kind: 1
matrix:
  product:
    energy.sensor_power: [0.2, 0.6, 1.0, 1.4, 1.8, 2.2, 2.6, 3.0, 3.4]
metrics:
  range_per_energy: [final]
  cycle.count: [final]
  cycle.kind: [final]
  cycle.time: [final]
  cycle.range: [final]
  cycle.energy: [final]
  stalled: [max]
  flow.speed: [mean]
