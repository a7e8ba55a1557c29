# The glider and its ocean as two FMUs in one system (docs/systems.md): the KMOU wing cases
# flown in the CGSM for one cycle by the plant's built-in autopilot, the current supplied by the
# Ocean FMU: a tide along the track of 0.2 m/s amplitude at three phases (flood, slack, ebb).
# Gauss-Seidel, the plant first: each plant step is flown in the current of the ocean at the
# step's start, at the glider's depth then (the ocean's outputs depend directly on it).
#   fmu-runner run scenarios/system-tide.yaml -o target/system-tide
system:
  algorithm: gauss-seidel
  instances:
    plant: { fmu: ../target/fmu/Glider.fmu }
    ocean: { fmu: ../target/fmu/Ocean.fmu }
  connections:
    - { from: plant.depth, to: ocean.depth }
    - { from: ocean.current.x, to: plant.current.added_x }
    - { from: ocean.current.z, to: plant.current.added_z }
stop_time: 3000.0
step: 10.0
timeout_s: 300
outputs: [plant.depth, plant.position.x, plant.attitude.pitch, plant.flow.speed, plant.phase, ocean.temperature, ocean.density]
parameters:
  plant.vehicle.preset: 1             # KMOU
  plant.autopilot.mode: 1             # CGSM
  plant.autopilot.max_cycles: 1
  ocean.tide.amplitude_x: 0.2         # m/s
matrix:
  product:
    plant.vehicle.wing_case: [1, 2, 5, 6, 7, 8]   # 3 and 4: the plant refuses them (no stable pitch loop with the KMOU shifter)
    ocean.tide.phase: [0.0, 1.5707963267948966, 3.141592653589793]
metrics:
  plant.cycle.range: [final]
  plant.cycle.energy: [final]
  plant.cycle.time: [final]
  plant.attitude.pitch: [min, max]
  plant.depth: [max]
  ocean.current.x: [mean]
