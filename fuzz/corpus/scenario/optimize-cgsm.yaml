# Seed 000 §4-5: for each sensor power, the dive/climb ballast (m_b1, m_b2; oil volume, 1 g of the
# seed's oil = 1e-6 m3) and pitch angles that maximise range per energy in the CGSM,
# within the seed's side constraints on m_b1, m_b2 (eqs 36-39). The seed optimises
# glide angles 10-30 deg; the autopilot takes pitch setpoints, bounded here to 8-35 deg.
# Runs with: fmu-runner optimize scenarios/optimize-cgsm.yaml -o target/studies/optimize-cgsm
scenario: optimize-cgsm-cases.yaml
parameters:
  - {name: engine.dive_ballast, min: 6.6e-4, max: 1.2e-3, start: 7.8e-4}
  - {name: engine.climb_ballast, min: 7.6e-4, max: 1.3e-3, start: 1.06e-3}
  - {name: autopilot.dive_pitch, min: -0.61, max: -0.14, start: -0.2967}
  - {name: autopilot.climb_pitch, min: 0.14, max: 0.61, start: 0.2967}
objective: {metric: range_per_energy.final, goal: maximize}
constraints:
  - {metric: cycle.count.final, min: 2}   # the second, surface-to-surface cycle was completed
  - {metric: stalled.max, max: 0}
method: {name: nelder-mead, max_evaluations: 400, x_tolerance: 0.002, initial_step: 0.15, starts: 4, restarts: 1}
