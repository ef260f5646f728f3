"""Plots of a fretting-wear run (a scene with `wear`): the scar's depth map and its profile through
the centre, the pressure profile through the centre at several cycle counts, and the worn volume
against the dissipated energy (with alpha * dissipation for the energy law)."""

import numpy as np
import matplotlib.pyplot as plt
from matplotlib.collections import PolyCollection

from .layout import FIGSIZE, map_axes, save, squares, suptitle
from .run import note


def _cycle_ends(run):
    """Rows that end a stepped cycle (the jump applied there), or every row where none is marked."""
    jump = run.series.get("jump")
    rows = np.nonzero(jump > 0)[0] if jump is not None else np.arange(run.n)
    return rows if rows.size else np.arange(run.n)


def _centre_line(run):
    """The elements of the lattice row through the centre (y nearest 0), sorted by x."""
    y = run.grid["y"]
    row = np.isclose(y, y[np.argmin(np.abs(y))], atol=0.25 * run.h)
    idx = np.nonzero(row)[0]
    return idx[np.argsort(run.grid["x"][idx])]


def plot_wear_scar(run, outdir):
    if not run.has_fields("wear_depth") or "cycle" not in run.series:
        return note(f"{run.stem}: no wear_depth field, wear_scar skipped")
    d = run.fields["wear_depth"][-1] * 1e6
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(2.0 * FIGSIZE[0], FIGSIZE[1]))
    pc = PolyCollection(squares(run), array=d, cmap="magma", edgecolors="none")
    pc.set_clim(0, max(float(np.nanmax(d)), 1e-30))
    ax.add_collection(pc)
    map_axes(ax, run)
    fig.colorbar(pc, ax=ax, shrink=0.85).set_label("worn depth, both bodies (µm)")
    line = _centre_line(run)
    ends = _cycle_ends(run)
    picks = np.unique(ends[np.linspace(0, len(ends) - 1, min(5, len(ends))).astype(int)])
    for r in picks:
        bx.plot(run.grid["x"][line] * 1e3, run.fields["wear_depth"][r][line] * 1e6, "-o", ms=2.5,
                label=f"cycle {int(run.series['cycle'][r])}")
    bx.invert_yaxis()
    bx.set_xlabel("x through the centre (mm)")
    bx.set_ylabel("worn depth (µm, downwards)")
    bx.legend(fontsize=8)
    suptitle(fig, run, f"wear scar after {int(run.series['cycle'][-1])} cycles: depth map and profile")
    return save(fig, run, "wear_scar", outdir)


def plot_wear_pressure(run, outdir):
    p = run.fields.get("pressure")
    if p is None or p.ndim != 2 or "cycle" not in run.series:
        return note(f"{run.stem}: no pressure field per step, wear_pressure skipped")
    line = _centre_line(run)
    ends = _cycle_ends(run)
    picks = [0] + list(np.unique(ends[np.geomspace(1, len(ends), min(5, len(ends))).astype(int) - 1]))
    fig, ax = plt.subplots(figsize=FIGSIZE)
    for r in dict.fromkeys(picks):
        label = "first step" if r == 0 else f"cycle {int(run.series['cycle'][r])}"
        ax.plot(run.grid["x"][line] * 1e3, p[r][line] * 1e-6, "-o", ms=2.5, label=label)
    ax.set_xlabel("x through the centre (mm)")
    ax.set_ylabel("pressure (MPa)")
    ax.legend(fontsize=8)
    suptitle(fig, run, "pressure through the centre as the scar grows")
    return save(fig, run, "wear_pressure", outdir)


def plot_wear_volume(run, outdir):
    s = run.series
    if "wear_volume" not in s:
        return note(f"{run.stem}: no wear_volume series, wear_volume skipped")
    ends = _cycle_ends(run)
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(2.0 * FIGSIZE[0], FIGSIZE[1]))
    ax.plot(s["dissipation"][ends], s["wear_volume"][ends] * 1e18, "o-", ms=3, label="computed")
    if run.wear_law == "energy" and run.wear_coefficient:
        D = np.array([0.0, float(s["dissipation"][-1])])
        ax.plot(D, run.wear_coefficient * D * 1e18, "k--", lw=0.8, label="alpha x dissipation")
    ax.set_xlabel("dissipated energy (J)")
    ax.set_ylabel("worn volume, both bodies (µm³)")
    ax.legend(fontsize=8)
    bx.semilogx(s["cycle"][ends], s["wear_depth_max"][ends] * 1e6, "o-", ms=3)
    bx.set_xlabel("cycles")
    bx.set_ylabel("largest worn depth (µm)")
    suptitle(fig, run, "worn volume against dissipated energy; largest depth against cycles")
    return save(fig, run, "wear_volume", outdir)
