#!/usr/bin/python3
"""Writes the "The seed paper" section of docs/VALIDATION.md from the runs scripts/validate.sh makes.

    scripts/paper_table.py RUN_DIR OUT.md
"""
import csv
import os
import sys


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def main():
    d, out = sys.argv[1], sys.argv[2]
    t = ["## The seed paper\n\n",
         "Its two examples on the same grid with its linearised procedure (`paper-lp`), its nonlinear "
         "program (`paper-nlp`) and the exact incremental solver (`cone`); made by `scripts/validate.sh` "
         "from configs/paper/. The paper's numbers are as printed (HARRIS 800); ours are wall times "
         "on a 2-core machine, one run each.\n\n"]
    # Spheres
    sp = {m: rows(os.path.join(d, f"paper_spheres_{m}.csv"))[-1] for m in ("lp", "nlp", "cone")}
    exact_pair = 2.53424e-3
    t.append("### Two steel spheres, M = 0.3 N·m, f = 0.1 (configs/paper/hertz_spheres.yaml, n = 10: 88 elements)\n\n")
    t.append("| | paper | paper-lp | paper-nlp | cone | exact (Lubkin) |\n|---|---|---|---|---|---|\n")
    one = {m: float(sp[m]["twist"]) / 2 for m in sp}
    t.append("| rigid rotation of one body (rad) | 1.0641e-3 (its \"Lubkin\": 1.1119e-3) | "
             + " | ".join(f"{one[m]:.5e}" for m in ("lp", "nlp", "cone")) + f" | {exact_pair / 2:.5e} |\n")
    t.append("| difference from exact | −16.0 % | " + " | ".join(
        f"{100 * (one[m] / (exact_pair / 2) - 1):+.2f} %" for m in ("lp", "nlp", "cone")) + " | |\n")
    t.append("| stick fraction | | " + " | ".join(f"{float(sp[m]['stick_fraction']):.3f}" for m in ("lp", "nlp", "cone"))
             + " | 0.601 ((c/a)², c/a = 0.77545) |\n")
    t.append("| iterations | | " + " | ".join(sp[m]["iterations"] for m in ("lp", "nlp", "cone")) + " | |\n")
    t.append("| wall time (s) | | " + " | ".join(f"{float(sp[m]['wall_time']):.3g}" for m in ("lp", "nlp", "cone")) + " | |\n")
    t.append("| residual of the exact problem | | " + " | ".join(f"{float(sp[m]['residual']):.1e}" for m in ("lp", "nlp", "cone")) + " | |\n\n")
    t.append(
        "The paper's \"Lubkin\" value 1.1119e-3 rad lies within 0.64 % of the first-order small-slip "
        "series γ_Mindlin(1 + 3x/4), x = M/(fPa), not of Lubkin's exact solution 1.26712e-3 rad (one body; "
        "docs/REFERENCE_DERIVATIONS.md); its own numerical value is 16 % below the exact one. On the same "
        "grid of 88 elements, paper-lp, paper-nlp and cone agree with each other to the solver "
        "tolerance and lie 3 % below the exact twist: that 3 % is the discretisation error of a grid "
        "10 elements across (it falls to 0.2 % at 48 across, see the Lubkin ramp above). paper-lp "
        "reaches the exact discrete solution because its direction loop (docs/THEORY.md) iterates "
        "the force directions to the fixed point where each element's displacement is circumferential "
        "and its slip parallel to its force. The paper does not print enough to say where its −16 % "
        "comes from; a single pass of fixed circumferential directions, which leaves the stick "
        "elements' radial displacement unresolved, is one candidate, and the coarse grid (about 80 "
        "elements, about −3 % here) accounts for a part. Fig. 3–10 of the paper are drawn by "
        "`scripts/plot.py` on the runs of these scenes (`traction_radius`, `traction`, "
        "`traction_direction`, `centre`, `slip_order`, `moment_twist`).\n\n")
    # Two squares
    sq = {m: rows(os.path.join(d, f"paper_squares_{m}.csv")) for m in ("lp", "nlp", "cone")}
    t.append("### Two 15 mm squares, 140 and 70 MPa, f = 0.12 (configs/paper/two_squares.yaml, 200 elements)\n\n")
    t.append("| M (N·m) | twist paper-lp (rad) | paper-nlp | cone | x_c paper-lp (mm) | x_c cone (mm) | "
             "centre iterations paper-lp | time paper-lp (s) | time paper-nlp (s) | time cone (s) |\n"
             "|---|---|---|---|---|---|---|---|---|---|\n")
    for i, r in enumerate(sq["lp"]):
        n, c = sq["nlp"][i], sq["cone"][i]
        t.append(f"| {float(r['M']):.0f} | {float(r['twist']):.5e} | {float(n['twist']):.5e} | {float(c['twist']):.5e} | "
                 f"{1e3 * float(r['xc']):.3f} | {1e3 * float(c['xc']):.3f} | {r['iterations']} | "
                 f"{float(r['wall_time']):.3g} | {float(n['wall_time']):.3g} | {float(c['wall_time']):.3g} |\n")
    tot = {m: sum(float(r["wall_time"]) for r in sq[m]) for m in sq}
    t.append(f"\nWhole history: paper-lp {tot['lp']:.3g} s, paper-nlp {tot['nlp']:.3g} s, cone {tot['cone']:.3g} s "
             "(the paper: 3 centre iterations, 2 min 59 s for its procedure and 8 min 56 s for its nonlinear "
             "program). The centre of rotation moves toward the 140 MPa square (at x = −22.5 mm) as the "
             "moment grows. The squares' centres are at ±22.5 mm (a 30 mm gap between their inner edges), "
             "a value the paper does not give; with it the largest moment is 103 N·m, above the paper's 87 N·m. "
             "paper-lp counts every centre it solves, the three starting ones included.\n")
    with open(out, "w") as f:
        f.write("".join(t))


if __name__ == "__main__":
    main()
