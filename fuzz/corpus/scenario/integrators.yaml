# The two integrators side by side (docs/physics.md §13): the KMOU wing cases 01, 05 and 06
# flown in the CGSM for one cycle with RK4 at a fine 0.02 s substep (the reference), RK4 at its
# default substep (`solver.step`, shortened to the stable substep where the pitch mode needs it)
# and the error-controlled ROS34PW2 at its default tolerance (1e-5). Choose the integrator of a
# study the same way: `solver.kind: 1` under `parameters`.
#   fmu-runner run scenarios/integrators.yaml -o target/integrators
fmu: glider.fmu
stop_time: 3000.0
step: 10.0                        # communication step, s
output_interval: 10.0
timeout_s: 300
outputs: [depth, attitude.pitch, flow.speed, phase]
parameters:
  vehicle.preset: 1               # KMOU
  autopilot.mode: 1               # CGSM
  autopilot.max_cycles: 1
matrix:
  cases:
    - name: rk4-fine
      set: {solver.kind: 0, solver.step: 0.02}
    - name: rk4-default
      set: {solver.kind: 0}
    - name: rosenbrock
      set: {solver.kind: 1}
  product:
    vehicle.wing_case: [1, 5, 6]
metrics:
  cycle.range: [final]
  cycle.time: [final]
  cycle.energy: [final]
  solver.step_used: [final]
  attitude.pitch: [min, max]
