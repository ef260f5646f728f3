# CONTACT's Spence deck (user guide, example spence35; Kalker 1990, section 5.3.1): an elastic
# sphere (E = 1 MPa, nu = 0, so Dundurs' beta = 0.5 against a rigid flat) of R = 121.48 mm pressed on
# a rigid flat with f = 0.2986 (beta/f = 1.674), in 35 loads P_k = (k/45)^3 N, k = 1 ... 35, each from
# the last one's state; a = k/10 mm (Hertz), so the first load's contact is one element of the
# 45 x 45 lattice of 0.2 mm cells. Full coupling: the pressure responds to the tractions, as in
# Spence's solution, c/a = 0.5 (CONTACT: 0.494 at the 35th load). The first load is the loading
# stage (one step from zero), the other 34 the history's P channel at twist 0.
# tests/test_coupling_spence.cpp (Spence.CONTACTDeckFromItsFirstLoad) runs it on two lattices;
# docs/VALIDATION.md, "Stick zones of dissimilar bodies".
title: CONTACT's Spence deck, an elastic sphere pressed on a rigid flat in 35 loads
bodies:
  - {E: 1.0e6, nu: 0.0}
  - rigid
friction: 0.2986
contact:
  profile:
    body1: {sphere: {R: 0.12148}}
    body2: {flat: {}}
    P: 1.0973936899862828e-05
    window: {size: [0.009, 0.009]}
grid: {h: 0.0002}
solver: {method: cone, operator: fft, coupling: full, loading_steps: 1}
history:
  control: twist
  segments:
    - table:
        values:
          - {P: 8.7791495198902622e-05}   # k = 2
          - {P: 0.00029629629629629629}   # k = 3
          - {P: 0.00070233196159122098}   # k = 4
          - {P: 0.0013717421124828529}   # k = 5
          - {P: 0.0023703703703703703}   # k = 6
          - {P: 0.0037640603566529494}   # k = 7
          - {P: 0.0056186556927297678}   # k = 8
          - {P: 0.0080000000000000019}   # k = 9
          - {P: 0.010973936899862823}   # k = 10
          - {P: 0.01460631001371742}   # k = 11
          - {P: 0.018962962962962963}   # k = 12
          - {P: 0.024109739368998621}   # k = 13
          - {P: 0.030112482853223595}   # k = 14
          - {P: 0.037037037037037028}   # k = 15
          - {P: 0.044949245541838143}   # k = 16
          - {P: 0.053914951989026058}   # k = 17
          - {P: 0.064000000000000015}   # k = 18
          - {P: 0.075270233196159123}   # k = 19
          - {P: 0.087791495198902586}   # k = 20
          - {P: 0.10162962962962964}   # k = 21
          - {P: 0.11685048010973936}   # k = 22
          - {P: 0.13351989026063096}   # k = 23
          - {P: 0.1517037037037037}   # k = 24
          - {P: 0.17146776406035669}   # k = 25
          - {P: 0.19287791495198897}   # k = 26
          - {P: 0.21599999999999997}   # k = 27
          - {P: 0.24089986282578876}   # k = 28
          - {P: 0.26764334705075449}   # k = 29
          - {P: 0.29629629629629622}   # k = 30
          - {P: 0.32692455418381344}   # k = 31
          - {P: 0.35959396433470514}   # k = 32
          - {P: 0.39437037037037026}   # k = 33
          - {P: 0.43131961591220846}   # k = 34
          - {P: 0.4705075445816187}   # k = 35
output:
  file: outputs/spence35.h5
  csv: outputs/spence35.csv
  fields: [traction, state, pressure]
