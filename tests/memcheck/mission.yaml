# One whole glider mission for the memory check (scripts/test.d/35-memcheck.sh): the default
# Petrel-L CGSM mission, one 1000 m cycle from the surface back to the surface (the FMU ends the
# run when the cycle is done), every output logged to MCAP.
fmu: ../../target/fmu/Glider.fmu
stop_time: 30000.0
step: 1.0
output_interval: 10.0
parameters:
  autopilot.max_cycles: 1
metrics:
  depth: [max]
  cycle.range: [final]
  cycle.time: [final]
