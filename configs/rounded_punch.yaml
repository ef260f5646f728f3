title: Flat punch with rounded edges on a steel flat under an oscillating moment (pressure from the profile)
bodies:
  - {E: 207.0e9, nu: 0.3}
  - {E: 207.0e9, nu: 0.3}
friction: 0.1
contact:
  profile:
    # A flat end of radius 0.5 mm whose edge is rounded with a 10 mm radius.
    body1: {punch: {radius: 0.0005, edge_radius: 0.01}}
    body2: {flat: {}}
    P: 3000.0
grid: {h: 2.5e-5}
history:
  control: moment
  segments:
    - cycle: {amplitude: 0.12, mean: 0.0, cycles: 2, steps_per_cycle: 20, shape: sine}
solver: {method: cone}
output:
  file: outputs/rounded_punch.h5
  csv: outputs/rounded_punch.csv
  fields: [traction, state, pressure]
