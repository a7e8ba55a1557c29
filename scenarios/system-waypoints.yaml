# The glider, its autopilot and its ocean as three FMUs flying a route (docs/systems.md, "A route
# flown by the Autopilot FMU"): Petrel-L's CGSM to 200 m on a route 3 km and 6 km north, the
# Autopilot FMU navigating (dead reckoning from the plant's velocity through the water, a GPS fix
# at each surfacing, the depth-averaged current estimated from it and the heading corrected for it,
# docs/physics.md §18), the plant in guided mode holding the heading it is given, the Ocean FMU
# supplying a 0.1 m/s current across the route with a tide on both components. With the current
# correction on and off.
#   fmu-runner run scenarios/system-waypoints.yaml -o target/system-waypoints
system:
  algorithm: jacobi
  instances:
    plant: { fmu: ../target/fmu/Glider.fmu }
    autopilot: { fmu: ../target/fmu/Autopilot.fmu }
    ocean: { fmu: ../target/fmu/Ocean.fmu }
  connections:
    # what the autopilot reads of the plant
    - { from: plant.position.x, to: autopilot.position.x }
    - { from: plant.position.y, to: autopilot.position.y }
    - { from: plant.depth, to: autopilot.depth }
    - { from: plant.attitude.pitch, to: autopilot.attitude.pitch }
    - { from: plant.velocity.vertical, to: autopilot.velocity.vertical }
    - { from: plant.velocity.water_north, to: autopilot.velocity.water_north }
    - { from: plant.velocity.water_east, to: autopilot.velocity.water_east }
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
    - { from: autopilot.control.heading_hold, to: plant.control.heading_hold }
    - { from: autopilot.control.heading, to: plant.control.heading }
    # the ocean at the glider
    - { from: plant.depth, to: ocean.depth }
    - { from: ocean.current.x, to: plant.current.added_x }
    - { from: ocean.current.y, to: plant.current.added_y }
    - { from: ocean.current.z, to: plant.current.added_z }
stop_time: 40000.0
step: 1.0
timeout_s: 600
outputs: [plant.depth, plant.position.x, plant.position.y, plant.attitude.pitch, plant.attitude.roll, plant.attitude.heading, plant.flow.speed, autopilot.phase, autopilot.nav.active, autopilot.nav.dr_north, autopilot.nav.dr_east, autopilot.nav.current_north, autopilot.nav.current_east, autopilot.control.heading, ocean.current.x, ocean.current.y]
# the vehicle's pose and track for Foxglove's 3-D panel (README, "Look at a flight")
pose: {frame: NED, x: plant.position.x, y: plant.position.y, z: plant.depth, roll: plant.attitude.roll, pitch: plant.attitude.pitch, yaw: plant.attitude.heading}
parameters:
  plant.vehicle.preset: 0             # Petrel-L
  plant.autopilot.mode: 4             # guided: the commands come from the autopilot
  plant.autopilot.dive_depth: 200.0
  autopilot.vehicle.preset: 0         # the same vehicle and mission on both
  autopilot.autopilot.mode: 1         # CGSM
  autopilot.autopilot.dive_depth: 200.0
  autopilot.autopilot.max_cycles: 0   # the route ends the mission
  autopilot.nav.count: 2
  autopilot.nav.north[1]: 3000.0
  autopilot.nav.north[2]: 6000.0
  autopilot.nav.acceptance_radius: 150.0
  ocean.current.mean_y: 0.1           # m/s, across the route
  ocean.tide.amplitude_x: 0.03        # m/s
  ocean.tide.amplitude_y: 0.03
matrix:
  product:
    autopilot.nav.current_correction: [true, false]
metrics:
  autopilot.nav.active: [final]
  autopilot.nav.worst_miss: [final]
  autopilot.nav.current_north: [final]
  autopilot.nav.current_east: [final]
  autopilot.nav.fix_count: [final]
  plant.energy.total: [final]
  plant.attitude.pitch: [min, max]
  plant.attitude.roll: [min, max]
  plant.depth: [max]
