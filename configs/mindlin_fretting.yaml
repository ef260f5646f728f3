title: Mindlin fretting loop of a steel sphere on a flat under +-Q* (Q* = 0.6 f P)
bodies:
  - {E: 210.0e9, nu: 0.3}
  - {E: 210.0e9, nu: 0.3}
friction: 0.5
contact:
  hertz: {R1: 0.01, P: 100.0}
grid: {n: 24}
history:
  control: {torsion: moment, x: force}
  segments:
    - ramp: {to: {Fx: 30.0}, steps: 10}
    - cycle: {amplitude: {Fx: 30.0}, phase: {Fx: 1.5707963267948966}, cycles: 3, steps_per_cycle: 40, shape: triangle}
solver: {method: cone, tolerance: 1.0e-10}
output:
  file: outputs/mindlin_fretting.h5
  csv: outputs/mindlin_fretting.csv
  fields: [traction, state, slip, slip_accumulated, dissipation_density]
