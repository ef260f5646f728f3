#!/usr/bin/python3
"""Dissimilar bodies pressed together with friction: the stick ratio c/a of the normal loading stage
against the two references that hold for it (docs/VALIDATION.md, "Stick zones of dissimilar bodies"):

  1. Goodman's closed form |beta|/f = (c/a) K'(c/a) / artanh(c/a) (the pressure held Hertzian;
     docs/REFERENCE_DERIVATIONS.md, "Goodman's approximation"), for an elastic sphere (nu = 0.3,
     beta = 0.2857 against a rigid flat) at several beta/f: goodman on the prescribed Hertz pressure
     (the form's own assumptions) on three grids, the loading steps doubling with the elements
     across the contact, and goodman and full on the profile contact (a sphere on a flat, the normal
     problem solved), c/a at the loading stage's last step (/loading/stick_ratio);
  2. Spence's solution (the pressure the coupling changes) and CONTACT's figures, on CONTACT's Spence
     deck (configs/validation/spence35.yaml: 35 loads from a one-element contact) under full
     coupling on its lattice of 0.2 mm and one of 0.1 mm, and under goodman on 0.2 mm, against
     Goodman's form at the deck's beta/f: c/a = sqrt(stick_fraction) over the last ten loads, and
     the pressure at the centre over Hertz's at the last.

Writes the Markdown section to --out (default: print it). About 4 minutes on 2 cores.

usage: scripts/spence_table.py [--binary build/torslip] [--out docs/validation/spence.md]
"""
import argparse
import csv
import math
import os
import subprocess
import sys
import tempfile
import time

import h5py

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from torslip_plots.loading import goodman_stick_ratio  # noqa: E402  (the closed form, shared with the plot)

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
E, NU, R, P = 70e9, 0.3, 0.01, 100.0
BETA = (1 - 2 * NU) / (2 * (1 - NU))
RATIOS = [0.5, 0.75, 1.0, 1.4286, 2.0, 3.0]  # beta/f
HERTZ_LEVELS = [(48, 16), (96, 32), (192, 64)]  # elements across the contact's diameter, loading steps
PROFILE_LEVELS = [(24, 32), (48, 32)]  # elements across the Hertz radius, loading steps
PROFILE_STEPS = 32
DECK = os.path.join(ROOT, "configs/validation/spence35.yaml")
DECK_BETA, DECK_FRICTION, DECK_R, DECK_E_STAR = 0.5, 0.2986, 0.12148, 1.0e6
DECK_RUNS = [("full", 2e-4), ("full", 1e-4), ("goodman", 2e-4)]  # coupling, lattice cell side (m)
SPENCE, CONTACT_LAST, CONTACT_CENTRE = 0.5, 0.4943, 1.31  # c/a; CONTACT's c/a at load 35, p(0)/p0


def hertz_scene(across, steps, f):
    return (f"bodies:\n  - {{E: {E}, nu: {NU}}}\n  - rigid\nfriction: {f!r}\n"
            f"contact:\n  hertz: {{R1: {R}, P: {P}}}\ngrid: {{n: {across}}}\n"
            f"solver: {{method: cone, coupling: goodman, loading_steps: {steps}}}\n"
            "history:\n  control: twist\n  segments:\n    - hold: {steps: 1}\n")


def profile_scene(n, steps, f, coupling):
    a = (3 * P * R * (1 - NU * NU) / (4 * E)) ** (1 / 3)
    h = a / n
    cells = 2 * math.ceil(1.3 * n) + 1
    return (f"bodies:\n  - {{E: {E}, nu: {NU}}}\n  - rigid\nfriction: {f!r}\ncontact:\n  profile:\n"
            f"    body1: {{sphere: {{R: {R}}}}}\n    body2: {{flat: {{}}}}\n    P: {P}\n"
            f"    window: {{size: [{cells * h!r}, {cells * h!r}]}}\ngrid: {{h: {h!r}}}\n"
            f"solver: {{method: cone, operator: fft, coupling: {coupling}, loading_steps: {steps}}}\n"
            "history:\n  control: twist\n  segments:\n    - hold: {steps: 1}\n")


def last_stick_ratio(binary, text, tmp):
    path = os.path.join(tmp, "spence.yaml")
    with open(path, "w") as out:
        out.write(text)
    h5 = os.path.join(tmp, "s.h5")
    subprocess.run([binary, "run", path, "-o", h5, "--csv", os.path.join(tmp, "s.csv"), "--quiet"],
                   capture_output=True, text=True, check=True)
    with h5py.File(h5, "r") as f:
        return float(f["loading/stick_ratio"][-1])


def deck_run(binary, coupling, h, tmp):
    """The deck under `coupling` on cells of side h: c/a after each load, the centre pressure over
    Hertz's p0 at the last load, and the run's wall time (s)."""
    text = open(DECK).read().replace("coupling: full", f"coupling: {coupling}").replace("h: 0.0002", f"h: {h!r}")
    path, h5, table = (os.path.join(tmp, name) for name in ("deck.yaml", "deck.h5", "deck.csv"))
    with open(path, "w") as out:
        out.write(text)
    start = time.time()
    subprocess.run([binary, "run", path, "-o", h5, "--csv", table, "--quiet"], capture_output=True, text=True,
                   check=True)
    seconds = time.time() - start
    with open(table) as rows:
        series = list(csv.DictReader(rows))
    with h5py.File(h5, "r") as f:
        ratios = [float(f["loading/stick_ratio"][-1])] + [math.sqrt(float(r["stick_fraction"])) for r in series]
        x, y, p = f["grid/x"][:], f["grid/y"][:], f["fields/pressure"][:]
    last = p[-1] if p.ndim == 2 else p
    centre = [last[k] for k in range(len(x)) if abs(x[k]) < 0.6 * h and abs(y[k]) < 0.6 * h]
    P = float(series[-1]["P"])
    a = (3 * P * DECK_R / (4 * DECK_E_STAR)) ** (1 / 3)
    return ratios, sum(centre) / len(centre) / (1.5 * P / (math.pi * a * a)), seconds


def deck_lines(binary, tmp):
    """Part 2: the deck's table."""
    goodman = goodman_stick_ratio(DECK_BETA / DECK_FRICTION)
    lines = [
        "",
        "### Spence's solution: CONTACT's Spence deck",
        "",
        "CONTACT's Spence deck (configs/validation/spence35.yaml; its user guide's example `spence35`, Kalker",
        "1990 §5.3.1): an elastic sphere (E = 1 MPa, ν = 0, R = 121.48 mm; Dundurs' β = 0.5) pressed on a rigid",
        f"flat with f = {DECK_FRICTION} (β/f = {DECK_BETA / DECK_FRICTION:.3f}) in 35 loads (k/45)³ N, each from the last",
        "one's state; a = k/10 mm, so the first load's contact is one element of the 0.2 mm lattice. Spence's",
        f"solution, with the pressure that the coupling changes, keeps c/a = {SPENCE} while the load grows; CONTACT",
        f"gives {CONTACT_LAST} at the 35th load and {CONTACT_CENTRE} times Hertz's pressure at the centre. Goodman's form,",
        f"the pressure held Hertzian, gives {goodman:.4f} at this β/f: the reference of `goodman`, not of `full`.",
        "c/a = √(stick_fraction) after each load (the first: `/loading/stick_ratio`); the centre pressure is",
        "`/fields/pressure` at the last load (the element at the origin, or the mean of the four round it) over",
        "Hertz's p0 = 3P/(2πa²).",
        "",
        "| coupling | cell side (mm) | c/a loads 26–35, min | max | mean | load 35 | reference | p(0)/p0 | run (s) |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    for coupling, h in DECK_RUNS:
        ratios, centre, seconds = deck_run(binary, coupling, h, tmp)
        last = ratios[25:35]
        ref = (f"Spence {SPENCE}, CONTACT {CONTACT_LAST}" if coupling == "full" else f"Goodman {goodman:.4f}")
        lines.append(f"| {coupling} | {h * 1e3:g} | {min(last):.4f} | {max(last):.4f} | {sum(last) / len(last):.4f} | "
                     f"{ratios[-1]:.4f} | {ref} | {centre:.3f} | {seconds:.1f} |")
    return lines


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--binary", default=os.path.join(ROOT, "build/torslip"))
    parser.add_argument("--out", help="write the section here instead of printing it")
    args = parser.parse_args()
    start = time.time()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for q in RATIOS:
            f = BETA / q
            hertz = [last_stick_ratio(args.binary, hertz_scene(n, s, f), tmp) for n, s in HERTZ_LEVELS]
            goodman = last_stick_ratio(args.binary, profile_scene(*PROFILE_LEVELS[0], f, "goodman"), tmp)
            full = [last_stick_ratio(args.binary, profile_scene(n, s, f, "full"), tmp) for n, s in PROFILE_LEVELS]
            rows.append((q, goodman_stick_ratio(q), hertz, goodman, full))
        deck = deck_lines(args.binary, tmp)
    minutes = (time.time() - start) / 60
    lines = [
        "## Stick zones of dissimilar bodies pressed together with friction",
        "",
        "Two references hold for the stick ratio c/a = √(stick area / contact area) that a coupled normal",
        "loading leaves: Goodman's closed form |β|/f = (c/a) K'(c/a) / artanh(c/a), which holds the pressure",
        "Hertzian (docs/REFERENCE_DERIVATIONS.md, \"Goodman's approximation\"), the assumptions of `goodman`;",
        "and Spence's solution (1975), whose pressure the tractions change, as under `full`, checked with",
        "CONTACT's own run of his case (below). Printed by",
        "",
        "```",
        "cmake --build build --target torslip && /usr/bin/python3 scripts/spence_table.py --out docs/validation/spence.md",
        "```",
        "",
        f"({minutes:.1f} minutes here; scripts/validate.sh appends the section to this page.)",
        "",
        "### Goodman's closed form",
        "",
        f"An elastic sphere (E = 70 GPa, ν = 0.3, R = 10 mm) pressed on a rigid flat to P = 100 N (a = 0.214 mm,",
        f"Dundurs' β = {BETA:.4f}), f = β / (β/f): c/a at the last step of the normal loading stage",
        "(`/loading/stick_ratio`). *goodman, Hertz*: the prescribed Hertz pressure, n elements across the",
        "contact's diameter and N loading steps, against the closed form (*error*);",
        f"*profile*: the sphere on the flat as profiles, the normal problem solved, {PROFILE_LEVELS[0][0]} or "
        f"{PROFILE_LEVELS[1][0]} elements across the",
        f"radius, {PROFILE_STEPS} loading steps, FFT operator. Under `full` the pressure responds to the",
        "tractions, which the closed form leaves out: its c/a is below the form's, and the form is not its reference.",
        "",
        "| β/f | Goodman's form | " + " | ".join(f"goodman, Hertz, n = {n}, N = {s}" for n, s in HERTZ_LEVELS)
        + " | " + " | ".join(f"error n = {n}" for n, _ in HERTZ_LEVELS)
        + f" | goodman, profile, {PROFILE_LEVELS[0][0]} | "
        + " | ".join(f"full, profile, {n}" for n, _ in PROFILE_LEVELS) + " |",
        "| --- |" + " --- |" * (2 * len(HERTZ_LEVELS) + 2 + len(PROFILE_LEVELS)),
    ]
    for q, exact, hertz, goodman, full in rows:
        lines.append(f"| {q:g} | {exact:.4f} | " + " | ".join(f"{c:.4f}" for c in hertz) + " | "
                     + " | ".join(f"{c - exact:+.4f}" for c in hertz) + f" | {goodman:.4f} | "
                     + " | ".join(f"{c:.4f}" for c in full) + " |")
    mean = [sum(abs(r[2][i] - r[1]) for r in rows) / len(rows) for i in range(len(HERTZ_LEVELS))]
    lines += ["", "Mean |error| of goodman on the Hertz pressure over the ratios: "
              + ", ".join(f"{m:.4f} (n = {n})" for m, (n, _) in zip(mean, HERTZ_LEVELS)) + "."]
    lines += deck
    text = "\n".join(lines) + "\n"
    if args.out:
        with open(args.out, "w") as out:
            out.write(text)
    else:
        print(text, end="")


if __name__ == "__main__":
    main()
