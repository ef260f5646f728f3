"""The convergence study of `torslip study`: the error at the last step against wall time, one line per
solver, against the closed form or the Richardson limit of the finest grids."""

import csv
import math
import os

import numpy as np
import matplotlib.pyplot as plt

from .layout import DPI, FIGSIZE
from .run import note, number


def study_error_column(rows):
    """The error column of a study table, the y-axis label and what the errors are against:
    twist_error_final against the closed form of a scene under moment control, error_final with its
    quantity and reference (closed form or Richardson limit) otherwise."""
    if "twist_error_final" in rows[0]:
        return "twist_error_final", "|relative twist error| at the last step", ""
    if "error_final" not in rows[0]:
        return None, None, None
    quantity = " / ".join(sorted({r.get("quantity", "") for r in rows} - {""})) or "quantity"
    names = {"closed form": "the closed form", "richardson": "the Richardson limit"}
    refs = sorted({r.get("reference", "") for r in rows} - {"", "none"})
    against = " / ".join(names.get(x, x) for x in refs)
    return "error_final", f"|relative {quantity} error| at the last step", against


def plot_study(path, outdir):
    with open(path, newline="") as fh:
        rows = list(csv.DictReader(fh))
    column, ylabel, against = study_error_column(rows) if rows else (None, None, None)
    if not rows or column is None or any(k not in rows[0] for k in ("solver", "wall_time")):
        note(f"{path}: needs the columns solver, wall_time and twist_error_final or error_final")
        return None
    by = {}
    for r in rows:
        t, e = number(r["wall_time"]), number(r[column])
        if t is None or e is None or t <= 0 or e == 0 or not math.isfinite(e):
            continue
        by.setdefault(r["solver"], []).append((t, abs(e), r.get("grid_n", ""), r.get("elements", "")))
    if not by:
        note(f"{path}: no rows with positive wall time and non-zero error")
        return None
    fig, ax = plt.subplots(figsize=FIGSIZE)
    for solver, pts in sorted(by.items()):
        pts.sort()
        t, e = np.array([p[0] for p in pts]), np.array([p[1] for p in pts])
        ax.loglog(t, e, "o-", ms=4, label=solver)
        for ti, ei, n, _ in pts:
            if n:
                ax.annotate(f"n={n}", (ti, ei), xytext=(3, 3), textcoords="offset points", fontsize=6.5)
    ax.set_xlabel("wall time (s)")
    ax.set_ylabel(ylabel)
    ax.grid(True, which="both", color="0.9", lw=0.5)
    ax.legend(fontsize=8, title="solver", title_fontsize=8)
    labels = "grid n; axisym: rings" if "axisym" in by else "grid n"
    against = f", against {against}" if against else ""
    ax.set_title(f"error against wall time{against} (labels: {labels})", fontsize=10)
    stem = os.path.splitext(os.path.basename(path))[0]
    outdir = outdir or os.path.dirname(os.path.abspath(path))
    os.makedirs(outdir, exist_ok=True)
    out = os.path.join(outdir, f"{stem}_error_vs_time.png")
    fig.tight_layout()
    fig.savefig(out, dpi=DPI)
    plt.close(fig)
    print(out)
    return out
