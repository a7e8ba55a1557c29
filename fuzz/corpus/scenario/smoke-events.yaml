# The runner's scenario features on the glider: fixed parameters, a zipped axis, named cases
# with overrides, a timed event and an input signal (a piecewise-linear added current).
# (The default mission starts with a communication phase at the surface; the dive follows.)
fmu: glider.fmu
stop_time: 1200.0
step: 0.5
output_interval: 5.0
timeout_s: 120
outputs: [depth, attitude.pitch, flow.speed, current.x, energy.total, phase, cycle.count, stalled]
parameters:
  autopilot.dive_depth: 80.0
matrix:
  zip:
    autopilot.dive_pitch: [-0.30, -0.40]
    autopilot.climb_pitch: [0.30, 0.40]
  cases:
    - name: default
    - name: heavy-sensors
      set: {energy.sensor_power: 2.0}
events:
  - time: 600.0
    set: {current.added_x: 0.1}
inputs:
  current.added_z: [[0.0, 0.0], [600.0, 0.02], [1200.0, 0.0]]
metrics:
  depth: [max]
  energy.total: [final, integral]
