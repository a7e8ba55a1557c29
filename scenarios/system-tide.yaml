# The glider, its autopilot and its ocean as three FMUs in one system (docs/systems.md): the KMOU
# wing cases flown in the CGSM for one cycle by the Autopilot FMU, the plant in guided mode, the
# current supplied by the Ocean FMU: a tide along the track of 0.2 m/s amplitude at three phases
# (flood, slack, ebb).
# Jacobi at 1 s: each FMU steps from the values of the point before, so the autopilot's commands
# act one to two steps after the plant crossed what it switches on (docs/systems.md, "The
# autopilot as its own FMU"); at 1 s the surfacing glider stays in the water.
#   fmu-runner run scenarios/system-tide.yaml -o target/system-tide
system:
  algorithm: jacobi
  instances:
    plant: { fmu: ../target/fmu/Glider.fmu }
    autopilot: { fmu: ../target/fmu/Autopilot.fmu }
    ocean: { fmu: ../target/fmu/Ocean.fmu }
  connections:
    # what the autopilot reads of the plant
    - { from: plant.position.x, to: autopilot.position.x }
    - { from: plant.depth, to: autopilot.depth }
    - { from: plant.velocity.vertical, to: autopilot.velocity.vertical }
    - { from: plant.engine.offset, to: autopilot.engine.offset }
    - { from: plant.movable_mass.position, to: autopilot.movable_mass.position }
    - { from: plant.energy.total, to: autopilot.energy.total }
    # the vehicle it flies: the autopilot refuses to fly another (docs/systems.md)
    - { from: plant.vehicle.preset_flown, to: autopilot.vehicle.preset_flown }
    - { from: plant.vehicle.wing_case_flown, to: autopilot.vehicle.wing_case_flown }
    - { from: plant.vehicle.tag, to: autopilot.vehicle.tag }
    # its commands
    - { from: autopilot.control.movable_mass, to: plant.control.movable_mass }
    - { from: autopilot.control.buoyancy, to: plant.control.buoyancy }
    - { from: autopilot.control.pitch_hold, to: plant.control.pitch_hold }
    - { from: autopilot.control.pitch, to: plant.control.pitch }
    - { from: autopilot.control.surface_hold, to: plant.control.surface_hold }
    - { from: autopilot.control.communication_power, to: plant.control.communication_power }
    # the ocean at the glider
    - { from: plant.depth, to: ocean.depth }
    - { from: ocean.current.x, to: plant.current.added_x }
    - { from: ocean.current.y, to: plant.current.added_y }
    - { from: ocean.current.z, to: plant.current.added_z }
stop_time: 4000.0
step: 1.0
timeout_s: 300
outputs: [plant.depth, plant.position.x, plant.attitude.pitch, plant.flow.speed, autopilot.phase, ocean.temperature, ocean.density]
# The vehicle in Foxglove's 3-D panel: /tf and /track in every case file (docs/scale-out.md,
# "Looking at a flight").
pose: {frame: NED, x: plant.position.x, y: plant.position.y, z: plant.depth, roll: plant.attitude.roll, pitch: plant.attitude.pitch, yaw: plant.attitude.heading}
parameters:
  plant.vehicle.preset: 1             # KMOU
  plant.autopilot.mode: 4             # guided: the commands come from the autopilot
  plant.autopilot.max_cycles: 1
  autopilot.vehicle.preset: 1         # the same vehicle and mission on both
  autopilot.autopilot.mode: 1         # CGSM
  autopilot.autopilot.max_cycles: 1
  ocean.tide.amplitude_x: 0.2         # m/s
matrix:
  # the same wing case on both (a matrix axis names one variable: two zipped axes)
  zip:
    plant.vehicle.wing_case: [1, 2, 5, 6, 7, 8]   # 3 and 4: the plant refuses them (no stable pitch loop with the KMOU shifter)
    autopilot.vehicle.wing_case: [1, 2, 5, 6, 7, 8]
  product:
    ocean.tide.phase: [0.0, 1.5707963267948966, 3.141592653589793]
metrics:
  autopilot.cycle.range: [final]
  autopilot.cycle.energy: [final]
  autopilot.cycle.time: [final]
  plant.attitude.pitch: [min, max]
  plant.depth: [max]
  plant.flow.speed: [max]
  ocean.current.x: [mean]
