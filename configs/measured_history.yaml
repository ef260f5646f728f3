title: The sphere pair driven by a measured moment record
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
    - file: {path: histories/measured.csv, column: value, time: time}   # relative to this scene file's folder
solver: {method: cone, tolerance: 1.0e-10}
output:
  file: outputs/measured_history.h5
  csv: outputs/measured_history.csv
  fields: [state]
