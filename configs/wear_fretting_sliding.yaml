title: Fretting wear of a flat steel punch sliding on a steel flat (gross slip, tangential cycle)
bodies:
  - {E: 210.0e9, nu: 0.3}
  - {E: 210.0e9, nu: 0.3}
friction: 0.6
contact:
  profile:
    body1: {punch: {radius: 0.5e-3}}
    body2: {flat: {}}
    P: 100.0
    window: {size: [1.2e-3, 1.2e-3]}
grid: {n: 36}
history:
  control: {torsion: moment, x: displacement}
  segments:
    # dx amplitude 50 um: gross slip (the punch slides through at a few um).
    - cycle: {amplitude: {dx: 5.0e-5}, cycles: 1, steps_per_cycle: 8, shape: triangle}
wear: {law: archard, coefficient: 1.0e-14, share: [0.5, 0.5], cycles: 20000}
solver: {method: cone, tolerance: 1.0e-9}
output:
  file: outputs/wear_fretting_sliding.h5
  csv: outputs/wear_fretting_sliding.csv
  fields: [state, wear_depth, pressure]
