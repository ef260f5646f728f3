title: CONTACT's torsion scene as a profile contact on CONTACT's own lattice (sphere R = 0.1 m on a steel flat)
bodies:
  - {E: 207.0e9, nu: 0.3}
  - {E: 207.0e9, nu: 0.3}
friction: 0.1
contact:
  profile:
    body1: {sphere: {R: 0.1}}
    body2: {flat: {}}
    P: 1516.4835
    window: {size: [0.0022, 0.0022]}
grid: {h: 5.0e-5}
history:
  control: twist
  segments:
    - ramp: {to: 1.5e-3, steps: 10}
    - ramp: {to: -1.5e-3, steps: 20}
solver: {method: cone}
output:
  file: outputs/contact_torsion_profile.h5
  csv: outputs/contact_torsion_profile.csv
