title: Lubkin torsion of two steel spheres, solved in rings (the axisymmetric path)
# The physics of configs/lubkin.yaml. With no per-element field asked for, `method: auto` solves the
# circle in rings (solver.rings, default 100) instead of square elements; `grid` is still required
# but not used.
bodies:
  - {E: 207.0e9, nu: 0.3}
  - {E: 207.0e9, nu: 0.3}
friction: 0.1
contact:
  hertz: {R1: 0.025, R2: 0.025, P: 9600.0}
grid: {n: 24}
history:
  control: moment
  segments:
    - ramp: {to: 0.3, steps: 30}
solver: {method: auto, tolerance: 1.0e-10}
output:
  file: outputs/lubkin_axisym.h5
  csv: outputs/lubkin_axisym.csv
  fields: []
