# The runner benchmark's batch (cargo bench -p fmu-runner --bench runner): 64 glider cases of
# ten simulated minutes each, every output logged at every communication step.
fmu: glider.fmu
stop_time: 600.0
step: 1.0
matrix:
  product:
    autopilot.dive_pitch: [-0.30, -0.35, -0.40, -0.45, -0.50, -0.55, -0.60, -0.65]
    autopilot.dive_depth: [100.0, 120.0, 140.0, 160.0, 180.0, 200.0, 220.0, 240.0]   # m; a steep dive to 60 m overshoots the envelope (1.25 x the dive depth)
metrics:
  depth: [max]
  energy.total: [final]
