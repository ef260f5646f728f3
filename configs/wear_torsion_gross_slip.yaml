title: Torsional fretting wear of a steel ball on a steel flat in gross slip
bodies:
  - {E: 210.0e9, nu: 0.3}
  - {E: 210.0e9, nu: 0.3}
friction: 0.5
contact:
  profile:
    body1: {sphere: {R: 0.0127}}
    body2: {flat: {}}
    P: 500.0
    # The scar widens the contact: the window leaves it room (the contact at 500 N is 0.69 mm across).
    window: {size: [1.6e-3, 1.6e-3]}
grid: {n: 48}
history:
  control: twist
  segments:
    # Twist amplitude 0.03 rad: every element slips (the contact starts to slip through at ~0.004 rad).
    - cycle: {amplitude: 0.03, cycles: 1, steps_per_cycle: 8, shape: triangle}
wear: {law: energy, coefficient: 5.0e-14, share: [0.5, 0.5], cycles: 10000}
solver: {method: cone, tolerance: 1.0e-9}
output:
  file: outputs/wear_torsion_gross_slip.h5
  csv: outputs/wear_torsion_gross_slip.csv
  fields: [state, wear_depth, pressure]
