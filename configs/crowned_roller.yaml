title: Crowned steel roller on a steel flat under an oscillating moment (pressure from the profile)
bodies:
  - {E: 207.0e9, nu: 0.3}
  - {E: 207.0e9, nu: 0.3}
friction: 0.1
contact:
  profile:
    # A roller of radius 5 mm along x: 6 mm straight, its ends crowned with a 50 mm radius.
    body1: {cylinder: {R: 0.005, length: 0.006, crown_radius: 0.05}}
    body2: {flat: {}}
    P: 3000.0
grid: {h: 4.0e-5}
history:
  control: moment
  segments:
    - cycle: {amplitude: 0.3, mean: 0.0, cycles: 2, steps_per_cycle: 20, shape: sine}
solver: {method: cone}
output:
  file: outputs/crowned_roller.h5
  csv: outputs/crowned_roller.csv
  fields: [traction, state, pressure]
