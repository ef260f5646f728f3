# A fretting map of the steel sphere pair: partial slip or gross slip, and the energy dissipated
# in two twist cycles, over the twist amplitude and the normal load (48 runs).
#   python3 -m torslip sweep configs/sweeps/fretting_map.yaml [--scheduler ADDRESS]
scene: fretting_base.yaml          # relative to this file
mode: product                      # every amplitude with every load
parameters:
  history.segments[0].cycle.amplitude: [0.001, 0.0018, 0.0032, 0.0058, 0.0104, 0.0187, 0.0335, 0.06]
  contact.hertz.P: [2000.0, 3000.0, 5000.0, 8000.0, 13000.0, 20000.0]
out: outputs/fretting_map          # one HDF5 file per run; a second sweep runs only what is missing
table: outputs/fretting_map.csv    # relative to the current folder, as the scenes' outputs are
plot:
  file: outputs/fretting_map.png
  x: history.segments[0].cycle.amplitude
  y: contact.hertz.P
