#!/usr/bin/python3
"""Writes docs/VALIDATION.md from the study tables that scripts/validate.sh makes.

    scripts/validation_report.py STUDY_DIR OUT.md

Every number in the page is read from the CSV files in STUDY_DIR; the prose around them is fixed.
"""
import csv
import math
import os
import sys


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def num(v):
    return float(v) if v not in ("", None) else None


def fmt(v, kind="e"):
    if v is None:
        return ""
    if kind == "pct":
        return f"{100 * v:.3g} %"
    if kind == "i":
        return f"{int(round(v))}"
    if kind == "t":
        return f"{v:.3g}"
    if kind == "f":
        return f"{v:.2f}"
    return f"{v:.3g}"


def table(rows, columns):
    head = "| " + " | ".join(c[1] for c in columns) + " |\n"
    head += "|" + "|".join("---" for _ in columns) + "|\n"
    for r in rows:
        head += "| " + " | ".join(fmt(num(r[c[0]]) if c[2] != "s" else None, c[2]) if c[2] != "s" else r[c[0]]
                                 for c in columns) + " |\n"
    return head


def budget(rows, seconds, solver="cone"):
    """Smallest final twist error of `solver` among the runs that took at most `seconds`."""
    best = None
    for r in rows:
        if r["solver"] != solver or r.get("failure"):
            continue
        t, e = num(r["wall_time"]), num(r.get("twist_error_final", r.get("error_final")))
        if t is not None and e is not None and t <= seconds:
            if best is None or e < best[0]:
                best = (e, r)
    return best


def order_summary(rows, solver="cone"):
    orders = [num(r["observed_order"]) for r in rows if r["solver"] == solver and num(r["observed_order"]) is not None]
    if not orders:
        return "not available"
    return (f"between {min(orders):.2f} and {max(orders):.2f} from one grid to the next, "
            f"{sum(orders) / len(orders):.2f} on average")


def main():
    d, out = sys.argv[1], sys.argv[2]
    studies = [
        ("lubkin", "The Lubkin ramp", "configs/lubkin.yaml",
         "The sphere pair of the seed paper (E = 207 GPa, ν = 0.3, R1 = R2 = 25 mm, P = 9600 N, f = 0.1) "
         "loaded monotonically to M = 0.3 N·m in 30 steps; the reference is Lubkin's exact solution."),
        ("deresiewicz_loop", "The Deresiewicz loop", "configs/validation/deresiewicz_loop.yaml",
         "The same pair under two triangle cycles of ±0.6 M_max, 40 steps a cycle; the reference is "
         "Masing's rule with memory on Lubkin's virgin curve, and the dissipation of the last cycle is "
         "compared with W = 4M*γ* − 8∫γ_v dM."),
        ("uniform_circle", "The uniformly loaded circle", "configs/validation/uniform_circle.yaml",
         "A circle of radius 1 mm under 1 GPa uniform pressure, f = 0.1, loaded to 0.6 of 2fPa/3 in 12 "
         "steps; the reference is the uniform-pressure partial-slip solution."),
        ("lubkin_axisym", "The Lubkin ramp in rings (the axisymmetric path)", "configs/lubkin_axisym.yaml",
         "The scene of the Lubkin ramp above solved on the axisymmetric path (`solver.method: axisym`, which "
         "`auto` picks for one circle without fields; docs/THEORY.md): the grid value is the number of rings "
         "across the radius, and one ring at the stick radius is about a/n wide. A ring sticks or slips "
         "whole, so the final error depends on where the stick boundary falls in its ring and is not a "
         "smooth function of n: the observed orders and the Richardson column are noisy here, and the "
         "largest error over the ramp is the steadier measure. The plot sets these runs beside the "
         "square elements' runs of the same ramp above."),
        ("deresiewicz_loop_axisym", "The Deresiewicz loop in rings", "configs/validation/deresiewicz_loop.yaml",
         "The Deresiewicz loop above on the axisymmetric path (`--solvers axisym`)."),
        ("uniform_circle_axisym", "The uniformly loaded circle in rings", "configs/validation/uniform_circle.yaml",
         "The uniformly loaded circle above on the axisymmetric path (`--solvers axisym`)."),
        ("cattaneo_mindlin", "The Cattaneo–Mindlin ramp and its reversal", "configs/validation/cattaneo_mindlin.yaml",
         "A sphere (R = 10 mm, E = 210 GPa) on a flat of the same material, P = 100 N, f = 0.5, ν = 0, "
         "where Cattaneo and Mindlin's solution is exact (with ν > 0 the tangential traction has a "
         "transverse part that the closed form neglects): the tangential force ramps to 0.8 fP in 10 steps "
         "and back to −0.8 fP in 20 (`control: {x: force}`). The study measures the displacement dx against "
         "δ = (3fPS/16a)(1 − (1 − Q/fP)^(2/3)), S = Σ(2 − ν_i)/G_i, with Masing's rule on the reversal "
         "(the column `quantity` is `dx`; errors relative to the largest exact displacement so far)."),
    ]
    plots = {"lubkin_axisym": ("lubkin_cone_axisym_study",
                               "error against run time of the Lubkin ramp, square elements (cone) and rings (axisym)")}
    cols = [("grid_n", "n across", "i"), ("elements", "elements", "i"), ("wall_time", "wall time (s)", "t"),
            ("iterations", "Newton iterations", "i"), ("twist_error_final", "twist error, final", "pct"),
            ("twist_error_max", "twist error, max over steps", "pct"),
            ("stick_radius_error", "stick radius error (a)", "e"),
            ("traction_rms_error", "traction RMS error (f p0)", "e"),
            ("dissipation_error", "dissipation per cycle error", "pct"),
            ("observed_order", "observed order", "f"),
            ("twist_error_richardson", "Richardson twist error", "pct"),
            ("error_final", "error, final", "pct"), ("error_max", "error, max over steps", "pct")]
    text = ["# Validation: error against run time\n",
            "Generated by `scripts/validate.sh` (which runs `torslip study` on each scene below and then "
            "`scripts/validation_report.py`); every number on this page comes from the CSV files in "
            "docs/validation/, measured in one run on a 2-core machine. Errors are against the closed-form "
            "solutions of the reference module (docs/REFERENCE_DERIVATIONS.md):\n",
            "- **twist error**: |β − β_exact| relative to the largest exact twist reached so far (for a "
            "monotonic history, relative at each step); *final* is at the last step, *max* the largest over "
            "the recorded steps;\n"
            "- **stick radius error**: |√(A_stick/π) − c_exact| / a over the first (monotonic) loading, "
            "A_stick the area of the elements in stick; one element is h/a = 2/n (rings: a ring at radius r "
            "is (3/2)(1 − u)^{1/2} a/n wide, 1 − u = (1 − r/a)^{2/3});\n"
            "- **traction RMS error**: the area-weighted RMS of the element's mean traction (force over "
            "its area inside the contact) minus the closed-form circumferential traction at its centre, "
            "over f p0, at the last step of a monotonic history;\n"
            "- **observed order**: log(e_prev/e)/log(h_prev/h) of the final twist error between "
            "consecutive grids; **Richardson**: the final twist extrapolated from three consecutive grids "
            "with the order they show, and its error.\n",
            "\nThe scenes on this page have a closed form under moment control. On any other scene `torslip "
            "study` measures the response to the control, the twist under moment control or the moment under "
            "twist control, and its table says what against: the column `reference` is `closed form` for a "
            "Hertz contact or one circle with Hertz or uniform pressure under twist control (the moment by "
            "Masing's rule with memory on the twist history, the virgin moment being the inverse of the "
            "virgin twist), and `richardson` otherwise, the limit of each solver's three finest grids: the "
            "final value extrapolated with the order p they show (`reference_order`; the grids' ratios need "
            "not be equal), every step from the two finest with the same p, and the dissipation over the last"
            " full cycle with the order of its own three values (`dissipation_order`). `reference_value` is "
            "the reference's final value beside the row's `final_value` (rad or N·m); `error_final` and "
            "`error_max` are relative to the largest reference value so far, as for the twist error above; "
            "`dissipation`, `dissipation_reference` (J) and `dissipation_error` are given where the history "
            "has a full cycle. The three finest grids lie on the fitted L + C h^p, so their errors are the "
            "extrapolation's estimate of their own and the observed order between them is p; only the coarser"
            " rows test the convergence. Where the three final values do not converge monotonically with an "
            "order in [0.1, 8] the column says `none` and the errors are left empty. docs/USAGE.md (\"Error "
            "against run time\") gives the seed paper's two squares as an example.\n"]
    for key, title, scene, what in studies:
        path = os.path.join(d, f"{key}_study.csv")
        if not os.path.exists(path):
            continue
        rows = read(path)
        solver = rows[0]["solver"]
        rings = solver == "axisym"
        shown = cols
        if rings:
            # On rings the grid value is the ring count, which is also the number of elements.
            shown = [("grid_n", "rings", "i")] + [c for c in cols if c[0] not in ("grid_n", "elements")]
        present = [c for c in shown if c[0] in rows[0] and any(r[c[0]] not in ("", None) for r in rows)]
        text.append(f"\n## {title}\n\n{what}\n\n```\nbuild/torslip study {scene} ...   # see scripts/validate.sh\n```\n\n")
        text.append(table(rows, present))
        q = "twist" if "twist_error_final" in rows[0] else rows[0].get("quantity", "")
        text.append(f"\nObserved order of the final {q} error: {order_summary(rows, solver)}.\n")
        png = f"validation/{key}_study_error_vs_time.png"
        if os.path.exists(os.path.join(os.path.dirname(out), png)):
            text.append(f"\n![error against run time, {title}]({png})\n")
        if key in plots:
            png = f"validation/{plots[key][0]}_error_vs_time.png"
            if os.path.exists(os.path.join(os.path.dirname(out), png)):
                text.append(f"\n![{plots[key][1]}]({png})\n")
        lines = []
        for s in (0.1, 1.0, 10.0):
            b = budget(rows, s, solver)
            if b is None:
                lines.append(f"| {s:g} s | no run that short |")
            else:
                e, r = b
                size = f"{r['grid_n']} rings" if rings else f"n = {r['grid_n']}, {r['elements']} elements"
                lines.append(f"| {s:g} s | {fmt(e, 'pct')} ({size}, {float(r['wall_time']):.3g} s) |")
        text.append(f"\nAccuracy for a run-time budget (the smallest final {q} error among the runs that "
                    f"took at most that long, whole run including set-up):\n\n| budget | final {q} error |\n|---|---|\n"
                    + "\n".join(lines) + "\n")
    extra = os.path.join(d, "extra.md")
    if os.path.exists(extra):
        text.append("\n" + open(extra).read())
    with open(out, "w") as f:
        f.write("".join(text))


if __name__ == "__main__":
    main()
