"""Plots of the tangential channels: the fretting loop (tangential force against displacement), the
path of the centre of rotation in the contact plane, and the maps of the accumulated slip and the
dissipation density after a chosen step or between two."""

import numpy as np
import matplotlib.pyplot as plt
from matplotlib.collections import PolyCollection

from matplotlib.collections import LineCollection

from .layout import FIGSIZE, map_axes, outline_segments, save, squares, suptitle
from .run import note


def _half_width(run):
    x, y = run.grid["x"], run.grid["y"]
    return 0.5 * max(x.max() - x.min(), y.max() - y.min()) + run.h


def _moves(run, keys, scale):
    """Whether any of the series `keys` moves beyond rounding against `scale` (its natural size
    from the moment or twist; any non-zero value counts where the moment channel is idle)."""
    s = run.series
    return any(k in s and np.nanmax(np.abs(s[k])) > 1e-8 * scale for k in keys if len(s[k]))


def tangential(run, force_only=False):
    """A run whose x or y channel carries load: its force against the moment over the contact's
    half-width, its displacement against the twist times it (rounding leaves ~1e-13 of either)."""
    s, r = run.series, _half_width(run)
    M = float(np.nanmax(np.abs(s["M"]))) if "M" in s and len(s["M"]) else 0.0
    twist = float(np.nanmax(np.abs(s["twist"]))) if "twist" in s and len(s["twist"]) else 0.0
    forces = _moves(run, ("Fx", "Fy"), M / r)
    return forces if force_only else forces or _moves(run, ("dx", "dy"), twist * r)


def plot_fretting_loop(run, outdir):
    s = run.series
    if "Fx" not in s or not tangential(run, force_only=True) or not np.any(np.abs(s["dx"]) > 0):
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


def plot_centre_path(run, outdir):
    """The centre of rotation in the contact plane, step by step: of each step's increment
    (xc_step, yc_step: where the stick zone turns about, which a tangential force beside the moment
    moves off the contact's centre) and of the accumulated rigid motion (xc, yc), over the grid's
    outline."""
    s = run.series
    if not tangential(run) or not all(k in s for k in ("xc", "yc", "xc_step", "yc_step")):
        return note(f"{run.stem}: no tangential channel or no centre series, centre_path skipped")
    fig, ax = plt.subplots(figsize=FIGSIZE)
    ax.add_collection(LineCollection(outline_segments(run), colors="0.6", linewidths=0.8))
    # A small twist beside a finite shift puts a centre far away (yc = −dx/twist): show three
    # contact half-widths about the contact and count the points beyond.
    x, y = run.grid["x"] * 1e3, run.grid["y"] * 1e3
    half = 0.5 * max(x.max() - x.min(), y.max() - y.min()) + run.h * 1e3
    mx, my = 0.5 * (x.max() + x.min()), 0.5 * (y.max() + y.min())
    beyond, shown = 0, False
    for kx, ky, style in (("xc", "yc", dict(marker="x", s=12, color="0.55", label="accumulated motion")),
                          ("xc_step", "yc_step", dict(marker="o", s=12, label="step increment"))):
        cx, cy = s[kx] * 1e3, s[ky] * 1e3
        ok = np.isfinite(cx) & np.isfinite(cy)
        inside = ok & (np.abs(cx - mx) <= 3 * half) & (np.abs(cy - my) <= 3 * half)
        beyond += int(np.sum(ok & ~inside))
        if not np.any(inside):
            continue
        shown = True
        if kx == "xc_step":
            ax.plot(cx[inside], cy[inside], "-", color="0.75", lw=0.7, zorder=1)
            sc = ax.scatter(cx[inside], cy[inside], c=run.steps[inside], cmap="viridis", zorder=3, **style)
            fig.colorbar(sc, ax=ax).set_label("step")
        else:
            ax.scatter(cx[inside], cy[inside], zorder=2, **style)
    if not shown:
        plt.close(fig)
        return note(f"{run.stem}: no centre of rotation near the contact, centre_path skipped")
    ax.set_xlim(mx - 3 * half, mx + 3 * half)
    ax.set_ylim(my - 3 * half, my + 3 * half)
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.legend(loc="upper right", fontsize=8)
    suptitle(fig, run, "centre of rotation" + (f" ({beyond} points beyond the frame)" if beyond else ""))
    return save(fig, run, "centre_path", outdir)


def plot_slip_maps(run, outdir, rows=None):
    """After the last step, after the one chosen step, or between the first and last of the chosen
    steps (the slip path and the work of that stretch, e.g. one cycle: a cycle's slip path is four
    times its slip amplitude where the slip runs back and forth along one line)."""
    names = [n for n in ("slip_accumulated", "dissipation_density") if run.has_fields(n)]
    if not names:
        return note(f"{run.stem}: no slip_accumulated or dissipation_density field, slip_maps skipped")
    rows = sorted(rows or [])
    first, last = (rows[0], rows[-1]) if len(rows) >= 2 else (None, rows[0] if rows else run.n - 1)
    fig, axes = plt.subplots(1, len(names), figsize=(5.2 * len(names), 4.6), squeeze=False)
    units = {"slip_accumulated": ("accumulated slip (µm)", 1e6), "dissipation_density": ("dissipation (J/m²)", 1.0)}
    for ax, name in zip(axes[0], names):
        label, scale = units[name]
        v = run.fields[name][last] * scale
        if first is not None:
            v = v - run.fields[name][first] * scale
        pc = PolyCollection(squares(run), array=v, cmap="magma", edgecolors="none")
        pc.set_clim(0, max(float(np.nanmax(v)), 1e-30))
        ax.add_collection(pc)
        map_axes(ax, run)
        fig.colorbar(pc, ax=ax, shrink=0.85).set_label(label)
    when = (f"from {run.step_label(first)} to {run.step_label(last)}" if first is not None
            else f"after {run.step_label(last)}")
    suptitle(fig, run, when)
    return save(fig, run, "slip_maps", outdir)
