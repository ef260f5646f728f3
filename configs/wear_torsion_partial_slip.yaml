title: Torsional fretting wear of a steel ball on a steel flat in partial slip (10^4 cycles)
bodies:
  - {E: 210.0e9, nu: 0.3}
  - {E: 210.0e9, nu: 0.3}
friction: 0.5
contact:
  profile:
    body1: {sphere: {R: 0.0127}}
    body2: {flat: {}}
    P: 500.0
    # 4a: the contact (a = 0.346 mm) grows a little as the worn annulus raises the approach.
    window: {size: [1.4e-3, 1.4e-3]}
grid: {n: 48}
history:
  control: twist
  segments:
    # A twist amplitude of 0.006 rad: the moment reaches 0.034 N*m of the 0.0508 N*m the contact
    # carries (M_max = 3 pi f P a / 16), leaving a stick zone of about 0.7 a.
    - cycle: {amplitude: 0.006, cycles: 1, steps_per_cycle: 12}
wear: {law: archard, coefficient: 1.0e-13, share: [0.5, 0.5], cycles: 10000}
solver: {method: cone, tolerance: 1.0e-9}
output:
  file: outputs/wear_torsion_partial_slip.h5
  csv: outputs/wear_torsion_partial_slip.csv
  fields: [state, wear_depth, pressure]
