# Seed 000 Table 3: the two sea-trial groups (Table 2 settings) at 0.75 W, with the paper's
# bookkeeping (m_b1 through the valve, m_b2 through the pump, 3.08 kJ attitude per cycle,
# 1.244 kJ per surfacing). The figures are those of the first CGSM cycle.
fmu: glider.fmu
stop_time: 30000.0
step: 5.0
output_interval: 20.0
timeout_s: 120
outputs: [depth, position.x, attitude.pitch]
parameters:
  vehicle.preset: 0
  autopilot.mode: 1
  autopilot.max_cycles: 2          # the FMU ends the run at the 2nd surfacing; cycle.* then hold cycle 1
  energy.sensor_power: 0.75
  energy.booking: 1                 # paper
  energy.attitude: 1                # a fixed charge per cycle
  energy.attitude_per_cycle: 3080.0
  energy.communication_energy: 1244.0
matrix:
  cases:
    - name: group1
      set: {engine.dive_ballast: 7.8e-4, engine.climb_ballast: 1.06e-3, autopilot.dive_pitch: -0.29670597, autopilot.climb_pitch: 0.29670597}
    - name: group2
      set: {engine.dive_ballast: 6.9e-4, engine.climb_ballast: 9.8e-4, autopilot.dive_pitch: -0.26179939, autopilot.climb_pitch: 0.26179939}
metrics:
  cycle.time: [final]
  cycle.range: [final]
  cycle.energy: [final]
  range_per_energy: [final]
  cycle.count: [final]
  attitude.pitch: [min, max]
