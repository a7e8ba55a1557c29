# The design card's combined matrix (README main job): the six seed-001 wing positions of the
# KMOU glider (cases 01-06) x sensor powers x current profiles, flown in the CGSM for two cycles.
#   bash scripts/main-job.sh      (builds the FMU, runs this on both cores, draws the plots)
fmu: ../target/fmu/Glider.fmu
stop_time: 12000.0
step: 1.0
output_interval: 10.0
timeout_s: 300
format: json
outputs: [depth, position.x, attitude.pitch, flow.speed, movable_mass.position, engine.offset, phase]
# The vehicle in Foxglove's 3-D panel: /tf and /track in every case file (docs/scale-out.md,
# "Looking at a flight").
pose: {frame: NED, x: position.x, y: position.y, z: depth, roll: attitude.roll, pitch: attitude.pitch, yaw: attitude.heading}
parameters:
  vehicle.preset: 1                 # KMOU
  autopilot.mode: 1                 # CGSM
  autopilot.max_cycles: 2
matrix:
  cases:
    - name: none
      set: {current.kind: 0}
    - name: along+0.1
      set: {current.kind: 1, current.uniform_x: 0.1}
    - name: against-0.1
      set: {current.kind: 1, current.uniform_x: -0.1}
    - name: sheared
      set: {current.kind: 2, current.count: 2, "current.depth[1]": 0.0, "current.cx[1]": 0.2, "current.depth[2]": 200.0, "current.cx[2]": 0.0}
    - name: upwelling-0.01
      set: {current.kind: 1, current.uniform_z: -0.01}
  product:
    vehicle.wing_case: [1, 2, 3, 4, 5, 6]
    energy.sensor_power: [0.2, 0.6, 1.0, 1.8, 2.6, 3.4]
metrics:
  cycle.range: [final]
  cycle.time: [final]
  cycle.energy: [final]
  range_per_energy: [final]
  cycle.count: [final]
  velocity.horizontal: [mean]
  depth: [max]
  movable_mass.position: [min, max]
  attitude.pitch: [min, max]         # the README quotes the largest |pitch| of a flown case
  stalled: [max]
