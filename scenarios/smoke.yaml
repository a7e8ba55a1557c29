# Smoke study of the glider through the generic runner: ten minutes of the default Petrel-L CGSM
# mission, two dive pitch setpoints x two target depths, with a few reductions per case.
#   fmu-runner plan scenarios/smoke.yaml
#   fmu-runner run scenarios/smoke.yaml -o target/smoke
fmu: ../target/fmu/Glider.fmu     # relative to this file; built by scripts/test.d/10-pack-fmu.sh
start_time: 0.0
stop_time: 600.0
step: 1.0                         # communication step, s
output_interval: 1.0              # s, a multiple of step
timeout_s: 120
# The vehicle in Foxglove's 3-D panel: /tf and /track in every case file (docs/scale-out.md,
# "Looking at a flight").
pose: {frame: NED, x: position.x, y: position.y, z: depth, roll: attitude.roll, pitch: attitude.pitch, yaw: attitude.heading}
matrix:
  product:
    autopilot.dive_pitch: [-0.35, -0.45]   # rad
    autopilot.dive_depth: [100.0, 200.0]   # m
metrics:
  depth: [max, final]
  flow.speed: [mean, max]
  energy.total: [final]
  position.x: [final]
