# An elastic sphere pressed on a rigid flat with friction: the normal loading stage of a coupled
# run (solver.coupling goodman on Hertz's pressure) leaves a central stick disc and an
# annulus slipped inwards at the friction limit, c/a = 0.733 by Goodman's closed form at beta/f = 1.43
# (docs/THEORY.md, "The normal loading stage"). The hold step records the stage's end state;
# scripts/plot.py draws <stem>_loading.png from /loading and the step's traction.
title: elastic sphere pressed on a rigid flat with friction (the stick zone of Goodman's approximation)
bodies:
  - {E: 70.0e9, nu: 0.3}     # beta = (1 - 2 nu) / (2 (1 - nu)) = 0.2857 against a rigid body
  - rigid
friction: 0.2
contact:
  hertz: {R1: 0.01, P: 100.0}
grid: {n: 64}
solver: {method: cone, coupling: goodman, loading_steps: 32}
history:
  control: twist
  segments:
    - hold: {steps: 1}
output:
  file: outputs/spence_loading.h5
  csv: outputs/spence_loading.csv
  fields: [traction, state]
