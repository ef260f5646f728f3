title: Twist control far into gross slip (1e200 rad)
# In gross slip the moment is the largest the contact carries, M_max = 0.5336 N*m on this grid,
# and the step dissipates M_max times the twist increment; or the run stops with exit 2. A
# converged step with M = 0 is a silent wrong number (tests/test_extreme.cpp).
bodies:
  - {E: 207.0e9, nu: 0.3}
  - {E: 207.0e9, nu: 0.3}
friction: 0.1
contact:
  hertz: {R1: 0.025, R2: 0.025, P: 9600.0}
grid: {n: 6}
history:
  control: twist
  segments:
    - table: {values: [1.0e-3, 1.0e100, 1.0e200]}
output: {file: outputs/extreme/huge_twist.h5, csv: outputs/extreme/huge_twist.csv}
# The 2D grid is what this scene tests: without the pin, method auto would solve the circle in rings.
solver: {method: cone}
