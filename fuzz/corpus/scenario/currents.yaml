# Currents (seed 004): Petrel-L held on a steady dive (actuators at the trim of the pitch
# setpoint, constant water and a rigid hull so the net buoyancy is constant, as in seed 004)
# over pitch setpoints, with no current, a uniform ±0.1 m/s current along / against the track,
# a depth-sheared current and a vertical (upwelling) current.
fmu: glider.fmu
stop_time: 2000.0
step: 2.0
output_interval: 10.0
timeout_s: 120
outputs: [depth, position.x, flow.glide_angle]
parameters:
  vehicle.preset: 0
  autopilot.mode: 3                 # steady glide at the trim
  env.water_model: 0                # constant density
  hull.compression: 1               # rigid
  engine.dive_ballast: 7.8e-4       # seed 000 group 1 m_b1
  init.depth: 10.0
matrix:
  cases:
    - name: none
      set: {current.kind: 0}
    - name: along+0.1
      set: {current.kind: 1, current.uniform_x: 0.1}
    - name: against-0.1
      set: {current.kind: 1, current.uniform_x: -0.1}
    - name: sheared
      # 0.2 m/s along track at the surface, falling linearly to 0 at 400 m
      set: {current.kind: 2, current.count: 2, "current.depth[1]": 0.0, "current.cx[1]": 0.2, "current.depth[2]": 400.0, "current.cx[2]": 0.0}
    - name: upwelling-0.01
      set: {current.kind: 1, current.uniform_z: -0.01}
  product:
    autopilot.dive_pitch: [-0.14, -0.18, -0.22, -0.26, -0.30, -0.36, -0.42, -0.50, -0.58, -0.68, -0.80, -0.95]
metrics:
  velocity.horizontal: [mean]
  velocity.vertical: [mean]
  flow.glide_angle: [final]
  flow.speed: [final]
  position.x: [final]
  depth: [final]
