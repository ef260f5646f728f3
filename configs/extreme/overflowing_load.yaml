title: A normal load of 1e300 N (the contact radius is 1e95 m; sums of g|x| overflow)
# The largest moment Σ g_k |x_k - c| overflows to a non-finite value. torslip must stop (exit 1 or
# 2) without printing or storing a NaN (tests/test_extreme.cpp).
bodies:
  - {E: 207.0e9, nu: 0.3}
  - {E: 207.0e9, nu: 0.3}
friction: 0.1
contact:
  hertz: {R1: 0.025, R2: 0.025, P: 1.0e300}
grid: {n: 6}
history:
  control: twist
  segments:
    - table: {values: [1.0e-3]}
output: {file: outputs/extreme/overflowing_load.h5, csv: outputs/extreme/overflowing_load.csv}
# The 2D grid is what this scene tests: without the pin, method auto would solve the circle in rings.
solver: {method: cone}
