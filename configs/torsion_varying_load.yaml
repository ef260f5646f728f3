title: Torsion of the steel sphere pair while the normal load rises and falls (P from 9600 N to 19200 N and back to 4800 N)
bodies:
  - {E: 207.0e9, nu: 0.3}
  - {E: 207.0e9, nu: 0.3}
friction: 0.1
contact:
  hertz: {R1: 0.025, R2: 0.025, P: 9600.0}
grid: {n: 24}
history:
  control: {torsion: twist}
  segments:
    - ramp: {to: {twist: 1.5e-3}, steps: 15}
    - ramp: {to: {P: 19200.0}, steps: 15}
    - ramp: {to: {P: 4800.0}, steps: 30}
    - ramp: {to: {twist: 0.0}, steps: 15}
solver: {method: cone, tolerance: 1.0e-10}
output:
  file: outputs/torsion_varying_load.h5
  csv: outputs/torsion_varying_load.csv
  fields: [traction, state, slip_accumulated, dissipation_density]
