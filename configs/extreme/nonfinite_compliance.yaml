title: Moduli so small that the compliance overflows (E = 1e-308 Pa, G below the smallest normal double)
# 1/G = 2.6e308 is beyond the largest double: the influence coefficients are infinite and the
# first step cannot produce a finite state. torslip must stop with exit 2 at step 0 and write
# no non-finite number (tests/test_extreme.cpp).
bodies:
  - {E: 1.0e-308, nu: 0.3}
  - {E: 1.0e-308, nu: 0.3}
friction: 0.1
contact:
  regions:
    - {shape: circle, radius: 1.0e-3, pressure: {hertz: {p0: 1.0e9}}}
grid: {n: 6}
history:
  control: moment
  segments:
    - table: {values: [0.01, 0.02]}
output: {file: outputs/extreme/nonfinite_compliance.h5, csv: outputs/extreme/nonfinite_compliance.csv}
# The 2D grid is what this scene tests: without the pin, method auto would solve the circle in rings.
solver: {method: cone}
