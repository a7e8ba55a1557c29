# The multi-node Slurm test's study (scripts/test.d/61-slurm-multinode.sh): three simulated days
# of the default CGSM mission per case, 4 dive pitch setpoints x 4 target depths = 16 cases, so
# each of 4 shards has 4 cases of about a second each (release build): a node can be killed while
# its shard is between cases. Outputs are logged once a minute.
fmu: ../../target/fmu/Glider.fmu  # relative to this file; built by scripts/test.d/10-pack-fmu.sh
start_time: 0.0
stop_time: 259200.0               # s, three days
step: 1.0                         # communication step, s
output_interval: 60.0             # s, a multiple of step
timeout_s: 600
matrix:
  product:
    autopilot.dive_pitch: [-0.30, -0.40, -0.50, -0.60]   # rad
    autopilot.dive_depth: [100.0, 150.0, 200.0, 250.0]   # m
metrics:
  depth: [max, final]
  flow.speed: [mean, max]
  energy.total: [final]
  position.x: [final]
