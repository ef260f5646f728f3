#!/usr/bin/python3
"""Spence's stick zone: an elastic sphere (nu = 0.3, beta = 0.2857) pressed on a rigid flat with
friction under full coupling, c/a at the end of the normal loading stage (the last of its steps,
from the log) for several beta/f on several grids, as Markdown (docs/THEORY.md, "The normal
loading stage").

usage: scripts/spence_table.py [torslip binary]
"""
import math
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BINARY = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build/torslip")
E, NU, R, P = 70e9, 0.3, 0.01, 100.0
BETA = (1 - 2 * NU) / (2 * (1 - NU))
RATIOS = [0.5, 1.0, 1.5, 2.0, 3.0]  # beta/f
GRIDS = [8, 16, 24]  # elements across the Hertz radius
STEPS = 16


def scene(n, f):
    a = (3 * P * R * (1 - NU * NU) / (4 * E)) ** (1 / 3)
    h = a / n
    cells = 2 * math.ceil(1.3 * n) + 1
    return (f"bodies:\n  - {{E: {E}, nu: {NU}}}\n  - rigid\nfriction: {f!r}\ncontact:\n  profile:\n"
            f"    body1: {{sphere: {{R: {R}}}}}\n    body2: {{flat: {{}}}}\n    P: {P}\n"
            f"    window: {{size: [{cells * h!r}, {cells * h!r}]}}\ngrid: {{h: {h!r}}}\n"
            f"solver: {{method: cone, operator: dense, coupling: full, loading_steps: {STEPS}}}\n"
            "history:\n  control: twist\n  segments:\n    - hold: {steps: 1}\n")


def stick_ratio(n, f, tmp):
    path = os.path.join(tmp, "spence.yaml")
    open(path, "w").write(scene(n, f))
    out = subprocess.run([BINARY, "run", path, "-o", os.path.join(tmp, "s.h5"), "--csv", os.path.join(tmp, "s.csv")],
                         capture_output=True, text=True, check=True).stdout
    return float(re.findall(r"stick ratio (\S+),", out)[-1])


def main():
    with tempfile.TemporaryDirectory() as tmp:
        table = {(n, q): stick_ratio(n, BETA / q, tmp) for n in GRIDS for q in RATIOS}
    print("| beta/f | " + " | ".join(f"c/a, {n} across a" for n in GRIDS) + " | |c/a(8) − c/a(24)| | |c/a(16) − c/a(24)| |")
    print("| --- |" + " --- |" * (len(GRIDS) + 2))
    for q in RATIOS:
        c = [table[(n, q)] for n in GRIDS]
        print(f"| {q:g} | " + " | ".join(f"{v:.4f}" for v in c) + f" | {abs(c[0] - c[2]):.4f} | {abs(c[1] - c[2]):.4f} |")


if __name__ == "__main__":
    main()
