title: Torsional fretting wear while the normal load oscillates between 300 N and 700 N with the twist
bodies:
  - {E: 210.0e9, nu: 0.3}
  - {E: 210.0e9, nu: 0.3}
friction: 0.5
contact:
  profile:
    body1: {sphere: {R: 0.0127}}
    body2: {flat: {}}
    P: 500.0
    window: {size: [1.4e-3, 1.4e-3]}
grid: {n: 24}
history:
  control: twist
  segments:
    - cycle: {amplitude: {twist: 0.004, P: 200.0}, mean: {P: 500.0}, phase: {P: 1.5707963267948966}, cycles: 1, steps_per_cycle: 8}
wear: {law: energy, coefficient: 1.0e-12, cycles: 2000}
solver: {method: cone, tolerance: 1.0e-9}
