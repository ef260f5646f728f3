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
grid: {n: 40}
history:
  control: moment
  segments:
    # M_max = 3 pi f P a / 16 = 0.0508 N*m (a = 0.345 mm): the amplitude 0.035 N*m keeps a stick zone.
    - cycle: {amplitude: 0.035, cycles: 1, steps_per_cycle: 12}
wear: {law: archard, coefficient: 1.0e-13, share: [0.5, 0.5], cycles: 10000}
solver: {method: cone, tolerance: 1.0e-9}
output:
  file: outputs/wear_torsion_partial_slip.h5
  csv: outputs/wear_torsion_partial_slip.csv
  fields: [state, wear_depth, pressure]
