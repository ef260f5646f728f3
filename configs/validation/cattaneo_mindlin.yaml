title: Cattaneo-Mindlin ramp of a sphere on a flat (nu = 0, where the closed form is exact) to 0.8 f P, then back to -0.8 f P (Masing)
bodies:
  - {E: 210.0e9, nu: 0.0}
  - {E: 210.0e9, nu: 0.0}
friction: 0.5
contact:
  hertz: {R1: 0.01, P: 100.0}
grid: {n: 24}
history:
  control: {torsion: moment, x: force}
  segments:
    - ramp: {to: {Fx: 40.0}, steps: 10}
    - ramp: {to: {Fx: -40.0}, steps: 20}
solver: {method: cone, tolerance: 1.0e-10}
output:
  file: outputs/cattaneo_mindlin.h5
  csv: outputs/cattaneo_mindlin.csv
