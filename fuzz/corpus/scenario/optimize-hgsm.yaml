# Seed 000 §4-5: for each sensor power, the dive/climb ballast (m_b1, m_b2; oil volume, 1 g of the
# seed's oil = 1e-6 m3) and pitch angles that maximise range per energy in the HGSM,
# within the seed's side constraints on m_b1, m_b2 (eqs 44-47). The seed optimises
# glide angles 10-30 deg; the autopilot takes pitch setpoints, bounded here to 8-35 deg.
# Runs with: fmu-runner optimize scenarios/optimize-hgsm.yaml -o target/studies/optimize-hgsm
scenario: optimize-hgsm-cases.yaml
parameters:
  - {name: engine.dive_ballast, min: 2.9e-4, max: 6.0e-4, start: 4.5e-4}
  - {name: engine.climb_ballast, min: 3.9e-4, max: 7.0e-4, start: 5.5e-4}
  - {name: autopilot.dive_pitch, min: -0.61, max: -0.14, start: -0.2967}
  - {name: autopilot.climb_pitch, min: 0.14, max: 0.61, start: 0.2967}
objective: {metric: range_per_energy.final, goal: maximize}
constraints:
  - {metric: cycle.kind.final, min: 3, max: 3}   # the run ended on its measured yo-yo
  - {metric: stalled.max, max: 0}
method: {name: nelder-mead, max_evaluations: 400, x_tolerance: 0.002, initial_step: 0.15, starts: 4, restarts: 1}
