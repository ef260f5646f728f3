title: Lubkin torsion of two steel spheres given by their profiles (the seed paper's first example)
bodies:
  - {E: 207.0e9, nu: 0.3}
  - {E: 207.0e9, nu: 0.3}
friction: 0.1
contact:
  profile:
    body1: {sphere: {R: 0.025}}
    body2: {sphere: {R: 0.025}}
    P: 9600.0
grid: {h: 7.70785e-05}
history:
  control: moment
  segments:
    - ramp: {to: 0.3, steps: 30}
solver: {method: auto, tolerance: 1.0e-10}
output:
  file: outputs/lubkin_profile.h5
  csv: outputs/lubkin_profile.csv
  fields: [traction, state, pressure]
