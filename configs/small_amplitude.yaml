title: Lubkin torsion at 0.067 M_max on 16 across (the slip annulus under one element; the run warns)
bodies:
  - {E: 207.0e9, nu: 0.3}
  - {E: 207.0e9, nu: 0.3}
friction: 0.1
contact:
  hertz: {R1: 0.025, R2: 0.025, P: 9600.0}
grid: {n: 16}
history:
  control: moment
  segments:
    - ramp: {to: 0.0351, steps: 4}
solver: {method: cone, tolerance: 1.0e-10}
output:
  file: outputs/small_amplitude.h5
  csv: outputs/small_amplitude.csv
