"""Plots of the tangential channels: the fretting loop (tangential force against displacement) and
the maps of the accumulated slip and the dissipation density after the last step."""

import numpy as np
import matplotlib.pyplot as plt
from matplotlib.collections import PolyCollection

from .layout import FIGSIZE, map_axes, save, squares, suptitle
from .run import note


def plot_fretting_loop(run, outdir):
    s = run.series
    if "Fx" not in s or not np.any(np.abs(s["Fx"]) > 0) or not np.any(np.abs(s["dx"]) > 0):
        return note(f"{run.stem}: no tangential force along x, fretting_loop skipped")
    fig, ax = plt.subplots(figsize=FIGSIZE)
    dx, Fx = np.concatenate([[0.0], s["dx"]]) * 1e6, np.concatenate([[0.0], s["Fx"]])
    ax.plot(dx, Fx, "-", color="0.6", lw=0.8, zorder=1)
    sc = ax.scatter(dx[1:], Fx[1:], c=run.steps, s=8, cmap="viridis", zorder=2)
    fig.colorbar(sc, ax=ax).set_label("step")
    ax.axhline(0, color="0.85", lw=0.6, zorder=0)
    ax.axvline(0, color="0.85", lw=0.6, zorder=0)
    ax.set_xlabel("dx, body 1 against body 2 (µm)")
    ax.set_ylabel("Fx (N)")
    suptitle(fig, run, "fretting loop: tangential force against displacement")
    return save(fig, run, "fretting_loop", outdir)


def plot_slip_maps(run, outdir):
    names = [n for n in ("slip_accumulated", "dissipation_density") if run.has_fields(n)]
    if not names:
        return note(f"{run.stem}: no slip_accumulated or dissipation_density field, slip_maps skipped")
    fig, axes = plt.subplots(1, len(names), figsize=(5.2 * len(names), 4.6), squeeze=False)
    units = {"slip_accumulated": ("accumulated slip (µm)", 1e6), "dissipation_density": ("dissipation (J/m²)", 1.0)}
    for ax, name in zip(axes[0], names):
        label, scale = units[name]
        v = run.fields[name][-1] * scale
        pc = PolyCollection(squares(run), array=v, cmap="magma", edgecolors="none")
        pc.set_clim(0, max(float(np.nanmax(v)), 1e-30))
        ax.add_collection(pc)
        map_axes(ax, run)
        fig.colorbar(pc, ax=ax, shrink=0.85).set_label(label)
    suptitle(fig, run, f"after the last step ({run.step_label(run.n - 1)})")
    return save(fig, run, "slip_maps", outdir)
