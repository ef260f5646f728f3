title: Torsion of the steel sphere pair under a tangential preload Fx = 0.5 f P
bodies:
  - {E: 207.0e9, nu: 0.3}
  - {E: 207.0e9, nu: 0.3}
friction: 0.1
contact:
  hertz: {R1: 0.025, R2: 0.025, P: 9600.0}
grid: {n: 24}
history:
  control: {torsion: moment, x: force, y: force}
  segments:
    - ramp: {to: {Fx: 480.0}, steps: 10}
    - ramp: {to: {M: 0.2}, steps: 20}
    - cycle: {amplitude: {M: 0.2}, phase: {M: 1.5707963267948966}, cycles: 2, steps_per_cycle: 40, shape: triangle}
solver: {method: cone, tolerance: 1.0e-10}
output:
  file: outputs/torsion_tangential_preload.h5
  csv: outputs/torsion_tangential_preload.csv
  fields: [traction, state, slip_accumulated, dissipation_density]
