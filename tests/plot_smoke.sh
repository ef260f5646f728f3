#!/usr/bin/env bash
# Smoke test of scripts/plot.py: plots RUN.h5 into a temporary directory and checks that the expected
# PNGs exist, are non-empty and are PNG files.
#   tests/plot_smoke.sh [--no-reference] RUN.h5 [PLOT ...]
# PLOT names (e.g. moment_twist stickslip) list the plots to expect; without them the expected set
# follows from the file: moment_twist, centre and stick_fraction always, stickslip and slip_order with
# /fields/state, traction and traction_direction with /fields/traction (and traction_radius with
# /reference/traction too).
# The file must hold a /reference group (docs/OUTPUT.md) with its closed-form attributes as numbers and
# one entry per step, and plot.py must draw from it; --no-reference is for a contact without a closed
# form. Either way the plot script must not import yaml: every reference comes from the file.
# PYTHON selects the interpreter (default /usr/bin/python3, Debian's, where it exists).
set -euo pipefail

reference=1
if [ "${1:-}" = "--no-reference" ]; then
  reference=0
  shift
fi
if [ $# -lt 1 ]; then
  echo "usage: $0 [--no-reference] RUN.h5 [PLOT ...]" >&2
  exit 2
fi
run="$1"
shift
here="$(cd "$(dirname "$0")" && pwd)"
plot="$here/../scripts/plot.py"
if [ -z "${PYTHON:-}" ]; then
  if [ -x /usr/bin/python3 ]; then PYTHON=/usr/bin/python3; else PYTHON=python3; fi
fi
if [ ! -f "$run" ]; then
  echo "plot_smoke: no such file: $run" >&2
  exit 1
fi

# No scene reader and no closed form in the plot script: no yaml import anywhere in it.
if grep -nE '^\s*(import|from)\s+yaml\b|\byaml\.' "$plot" "$here"/../scripts/torslip_plots/*.py >&2; then
  echo "plot_smoke: the plot script imports yaml (its references must come from /reference)" >&2
  exit 1
fi

out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT

# The /reference group: closed-form attributes as numbers, per-step datasets as long as the series.
if [ $reference -eq 1 ] && ! "$PYTHON" - "$run" <<'PY'
import sys
import h5py
import numpy as np
with h5py.File(sys.argv[1], "r") as h:
    if "reference" not in h:
        sys.exit("plot_smoke: no /reference group in " + sys.argv[1])
    g, n = h["reference"], len(h["series/step"])
    for k in ("a", "p0", "E_star", "G_pair", "f", "P", "max_moment"):
        v = g.attrs.get(k)
        if not isinstance(v, (float, np.floating)) or not np.isfinite(v) or v <= 0:
            sys.exit(f"plot_smoke: /reference attribute {k} is {v!r}, not a positive number")
    for k in ("M", "twist", "stick_radius"):
        if g[k].shape != (n,):
            sys.exit(f"plot_smoke: /reference/{k} has shape {g[k].shape}, not ({n},)")
    k = min(max(8000 // n, 1), 8)  # points per step of the moment-twist curve
    if g["curve/M"].shape != (k * n + 1,):
        sys.exit(f"plot_smoke: /reference/curve/M has shape {g['curve/M'].shape}, not ({k * n + 1},)")
PY
then
  exit 1
fi

if [ $# -gt 0 ]; then
  expected=("$@")
else
  mapfile -t expected < <("$PYTHON" - "$run" <<'PY'
import sys
import h5py
with h5py.File(sys.argv[1], "r") as h:
    names = ["moment_twist", "centre", "stick_fraction"]
    if "fields/state" in h:
        names += ["stickslip", "slip_order"]
    if "fields/traction" in h:
        names += ["traction", "traction_direction"]
        if "reference/traction" in h:
            names += ["traction_radius"]
print("\n".join(names))
PY
  )
fi

if ! "$PYTHON" "$plot" "$run" --out "$out" >"$out/stdout.txt" 2>"$out/stderr.txt"; then
  echo "plot_smoke: plot.py failed on $run" >&2
  cat "$out/stderr.txt" >&2
  exit 1
fi
if [ $reference -eq 1 ] && grep -q "no closed-form reference" "$out/stderr.txt"; then
  echo "plot_smoke: plot.py drew no reference from $run" >&2
  cat "$out/stderr.txt" >&2
  exit 1
fi

stem="$(basename "$run")"
stem="${stem%.*}"
status=0
for name in "${expected[@]}"; do
  png="$out/${stem}_${name}.png"
  if [ ! -s "$png" ]; then
    echo "plot_smoke: missing or empty: ${stem}_${name}.png" >&2
    status=1
  elif [ "$(head -c 8 "$png" | od -An -tx1 | tr -d ' \n')" != "89504e470d0a1a0a" ]; then
    echo "plot_smoke: not a PNG: ${stem}_${name}.png" >&2
    status=1
  fi
done
# every path plot.py printed must exist
while IFS= read -r path; do
  [ -n "$path" ] || continue
  if [ ! -s "$path" ]; then
    echo "plot_smoke: printed but not written: $path" >&2
    status=1
  fi
done <"$out/stdout.txt"

if [ $status -eq 0 ]; then
  echo "plot_smoke: $(wc -l <"$out/stdout.txt") plots of $run, the ${#expected[@]} expected ones present," \
    "$([ $reference -eq 1 ] && echo "drawn from /reference" || echo "no /reference required")"
else
  cat "$out/stderr.txt" >&2
fi
exit $status
