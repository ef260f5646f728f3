title: The sphere pair on the finest grid the scene format accepts (n = 4096, 13 million elements)
# Far beyond the dense limit; whether the FFT operator's buffers fit depends on the machine:
# where they do not, torslip must refuse the grid before allocating, with the estimate
# (tests/test_extreme.cpp runs it under a 4 GB address-space cap).
bodies:
  - {E: 207.0e9, nu: 0.3}
  - {E: 207.0e9, nu: 0.3}
friction: 0.1
contact:
  hertz: {R1: 0.025, R2: 0.025, P: 9600.0}
grid: {n: 4096}
history:
  control: moment
  segments:
    - ramp: {to: 0.1, steps: 1}
output: {file: outputs/extreme/largest_grid.h5, csv: outputs/extreme/largest_grid.csv}
# The 2D grid is what this scene tests: without the pin, method auto would solve the circle in rings.
solver: {method: cone}
