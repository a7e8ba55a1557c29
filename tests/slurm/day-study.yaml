# The Slurm test's study (scripts/test.d/25-slurm.sh, slurm_runner_study): one simulated day
# of the default CGSM mission per case, 8 dive pitch setpoints x 4 target depths = 32 cases, so
# shard 1 of 4 has 8 cases of about 0.3 s each (release build): long enough to be killed mid-run.
# Outputs are logged once a minute to keep the case files small (about 0.3 MB each).
fmu: ../../target/fmu/Glider.fmu  # relative to this file; built by scripts/test.d/10-pack-fmu.sh
start_time: 0.0
stop_time: 86400.0                # s, one day
step: 1.0                         # communication step, s
output_interval: 60.0             # s, a multiple of step
timeout_s: 600
matrix:
  product:
    autopilot.dive_pitch: [-0.30, -0.35, -0.40, -0.45, -0.50, -0.55, -0.60, -0.65]   # rad
    autopilot.dive_depth: [100.0, 150.0, 200.0, 250.0]   # m
metrics:
  depth: [max, final]
  flow.speed: [mean, max]
  energy.total: [final]
  position.x: [final]
