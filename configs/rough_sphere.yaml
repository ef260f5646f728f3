title: A rough steel sphere on a smooth steel sphere under torsion (self-affine roughness, H = 0.8)
bodies:
  - {E: 207.0e9, nu: 0.3}
  - {E: 207.0e9, nu: 0.3}
friction: 0.1
contact:
  profile:
    body1:
      sphere: {R: 0.025}
      rough: {rms: 1.0e-6, hurst: 0.8, long_wavelength: 5.0e-4, short_wavelength: 1.0e-4, seed: 29}
    body2: {sphere: {R: 0.025}}
    P: 9600.0
grid: {h: 2.5e-05}
history:
  control: moment
  segments:
    - ramp: {to: 0.2, steps: 4}
solver: {method: auto, tolerance: 1.0e-10}
output:
  file: outputs/rough_sphere.h5
  csv: outputs/rough_sphere.csv
  fields: [traction, state, pressure]
