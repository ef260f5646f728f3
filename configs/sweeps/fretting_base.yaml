title: Fretting of the steel sphere pair, twist cycles of one amplitude (the fretting map's scene)
# The base scene of fretting_map.yaml, which sets the twist amplitude and the normal load of each
# run. With no per-element field asked for, method auto solves the circle in rings.
bodies:
  - {E: 207.0e9, nu: 0.3}
  - {E: 207.0e9, nu: 0.3}
friction: 0.1
contact:
  hertz: {R1: 0.025, R2: 0.025, P: 9600.0}
grid: {n: 24}
history:
  control: twist
  segments:
    - cycle: {amplitude: 0.01, mean: 0.0, cycles: 2, steps_per_cycle: 40, shape: triangle}
solver: {method: auto, rings: 60, tolerance: 1.0e-10}
output:
  fields: []
