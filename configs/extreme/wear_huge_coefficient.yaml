title: Wear so fast that one cycle would wear 400 times deeper than the elastic approach (Archard k = 1e-8 1/Pa)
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
    - cycle: {amplitude: 0.006, cycles: 1, steps_per_cycle: 4}
wear: {law: archard, coefficient: 1.0e-8, cycles: 3}
solver: {method: cone, tolerance: 1.0e-9, max_bisections: 8}
