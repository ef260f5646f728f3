"""Per-element maps at chosen steps (stick/slip, order of slip, traction and its direction) and the
traction against radius, with the closed-form stick radius and traction from /reference."""

import math

import numpy as np
import matplotlib.pyplot as plt
from matplotlib.collections import PolyCollection
from matplotlib.colors import BoundaryNorm, ListedColormap
from matplotlib.lines import Line2D
from matplotlib.patches import Circle, Patch
from matplotlib.ticker import MaxNLocator

from .layout import (FIGSIZE, NEVER_COLOUR, REF_STYLE, SLIP_COLOUR, STICK_COLOUR, c_ref, legend_columns, map_aspect,
                     map_axes, panels, save, squares, suptitle)
from .run import note


def plot_stickslip(run, rows, outdir):
    if not run.has_fields("state"):
        return note(f"{run.stem}: no state field, stickslip skipped")
    st = run.fields["state"]
    fig, axes = panels(run, rows, "stick (blue) and slip (orange)")
    cmap = ListedColormap([STICK_COLOUR, SLIP_COLOUR])
    handles = []
    for ax, row in zip(axes, rows):
        pc = PolyCollection(squares(run), array=st[row].astype(float), cmap=cmap, edgecolors="white",
                            linewidths=0.2)
        pc.set_clim(-0.5, 1.5)
        ax.add_collection(pc)
        c, lab = c_ref(run, row)
        handles = map_axes(ax, run, c, lab)
        frac = run.series.get("stick_fraction")
        ax.set_title(run.step_label(row).replace(": ", ":\n", 1) +
                     (f", stick {frac[row] * 100:.0f} %" if frac is not None else ""), fontsize=8)
    handles = [Patch(color=STICK_COLOUR, label="stick"), Patch(color=SLIP_COLOUR, label="slip")] + handles
    fig.legend(handles=handles, loc="lower center", bbox_to_anchor=(0.5, 0.0), ncol=legend_columns(fig, handles), fontsize=8)
    return save(fig, run, "stickslip", outdir, tight=False)


def _first_slip_colours(run, fig, ax, first, slipped):
    steps = run.steps
    vals = first[slipped]
    if not vals.size:
        return
    uniq = np.unique(vals)
    if uniq.size <= 12:
        bounds = np.concatenate([uniq - 0.5, [uniq[-1] + 0.5]])
        cmap = plt.get_cmap("viridis", uniq.size)
        ticks = uniq
        norm = BoundaryNorm(bounds, cmap.N)
        data = vals
    else:
        cmap, norm, ticks, data = plt.get_cmap("viridis"), None, None, vals
    pc = PolyCollection(squares(run, slipped), array=steps[data].astype(float) if norm is None else data,
                        cmap=cmap, norm=norm, edgecolors="white", linewidths=0.2)
    ax.add_collection(pc)
    cb = fig.colorbar(pc, ax=ax, ticks=ticks, shrink=0.9)
    if ticks is not None:
        cb.set_ticklabels([str(steps[t]) for t in ticks])
    else:
        cb.locator = MaxNLocator(integer=True)
        cb.update_ticks()
    cb.set_label("step of the first slip")


def _stick_edges_of_first_loading(run, ax, handles):
    """The closed-form stick edge at a few steps of the first loading, labelled with the step."""
    tp = run.turning_points()
    end = tp[0] if tp else run.n - 1
    marks = sorted(set(int(round(v)) for v in np.linspace(0, end, 5)[1:]))
    cs = run.reference.stick_radius()
    for k, r in enumerate(marks):
        if cs[r] > 0:
            ax.add_patch(Circle((run.x0 * 1e3, run.y0 * 1e3), cs[r] * 1e3, fill=False, **REF_STYLE))
            ang = np.deg2rad(20 + 22 * k)
            ax.text(run.x0 * 1e3 + cs[r] * 1e3 * np.cos(ang), run.y0 * 1e3 + cs[r] * 1e3 * np.sin(ang),
                    str(run.steps[r]), fontsize=7, ha="center", va="center",
                    bbox=dict(facecolor="white", edgecolor="none", pad=0.5, alpha=0.8))
    handles.append(Line2D([], [], label="Lubkin stick radius at the labelled step", **REF_STYLE))


def plot_slip_order(run, outdir):
    if not run.has_fields("state"):
        return note(f"{run.stem}: no state field, slip_order skipped")
    st = run.fields["state"]
    slipped = st.any(axis=0)
    first = np.where(slipped, np.argmax(st == 1, axis=0), -1)
    aspect = map_aspect(run)
    fig, ax = plt.subplots(figsize=(6.4, min(max(4.4 * aspect, 2.2), 7.0) + 1.3))
    _first_slip_colours(run, fig, ax, first, slipped)
    if (~slipped).any():
        ax.add_collection(PolyCollection(squares(run, ~slipped), facecolors=NEVER_COLOUR, edgecolors="white",
                                         linewidths=0.2))
    handles = map_axes(ax, run)
    handles = [Patch(color=NEVER_COLOUR, label="never slipped")] + handles
    if run.reference is not None:
        _stick_edges_of_first_loading(run, ax, handles)
    fig.legend(handles=handles, fontsize=7, loc="lower center", ncol=2, frameon=False)
    suptitle(fig, run, "order of slip: step at which each element first slipped")
    return save(fig, run, "slip_order", outdir, rect=(0, 0.45 / fig.get_figheight(), 1, 1))


def plot_traction(run, rows, outdir):
    if not run.has_fields("traction"):
        return note(f"{run.stem}: no traction field, traction skipped")
    t = run.fields["traction"]
    mag = np.hypot(t[..., 0], t[..., 1]) * 1e-6
    vmax = max(float(mag[rows].max()), 1e-30)
    fig, axes = panels(run, rows, "traction magnitude (element force / h²)")
    handles = []
    for ax, row in zip(axes, rows):
        pc = PolyCollection(squares(run), array=mag[row], cmap="magma", edgecolors="none")
        pc.set_clim(0, vmax)
        ax.add_collection(pc)
        c, lab = c_ref(run, row)
        handles = map_axes(ax, run, c, lab)
        ax.set_title(run.step_label(row).replace(": ", ":\n", 1), fontsize=8)
    cb = fig.colorbar(pc, ax=list(axes), shrink=0.85)
    cb.set_label("|traction| (MPa)")
    if handles:
        fig.legend(handles=handles, loc="lower center", bbox_to_anchor=(0.5, 0.0), ncol=legend_columns(fig, handles), fontsize=8)
    return save(fig, run, "traction", outdir, tight=False)


def plot_traction_direction(run, rows, outdir):
    if not run.has_fields("traction"):
        return note(f"{run.stem}: no traction field, traction_direction skipped")
    t = run.fields["traction"]
    x, y, h = run.grid["x"] * 1e3, run.grid["y"] * 1e3, run.h * 1e3
    i = np.round((x - x.min()) / h).astype(int)
    j = np.round((y - y.min()) / h).astype(int)
    stride = max(1, int(math.ceil(max(i.max(), j.max()) / 40.0)), int(math.ceil(math.sqrt(x.size / 800.0))))
    pick = (i % stride == 0) & (j % stride == 0)
    state = run.fields["state"] if run.has_fields("state") else None
    fig, axes = panels(run, rows, "traction direction (unit vectors)" +
                       (f", one arrow per {stride}×{stride} elements" if stride > 1 else ""))
    handles = []
    for ax, row in zip(axes, rows):
        tx, ty = t[row, :, 0], t[row, :, 1]
        m = np.hypot(tx, ty)
        ok = pick & (m > 0)
        ux, uy = tx[ok] / m[ok], ty[ok] / m[ok]
        colours = (np.where(state[row][ok] == 1, SLIP_COLOUR, STICK_COLOUR) if state is not None else "black")
        ax.quiver(x[ok], y[ok], ux, uy, color=colours, angles="xy", scale_units="xy",
                  scale=1.0 / (0.85 * h * stride), width=0.0055, headwidth=4.5, headlength=5, headaxislength=4.5,
                  pivot="mid")
        c, lab = c_ref(run, row)
        handles = map_axes(ax, run, c, lab)
        ax.set_title(run.step_label(row).replace(": ", ":\n", 1), fontsize=8)
    if state is not None:
        handles = [Line2D([], [], color=STICK_COLOUR, lw=2, label="stick"),
                   Line2D([], [], color=SLIP_COLOUR, lw=2, label="slip")] + handles
    if handles:
        fig.legend(handles=handles, loc="lower center", bbox_to_anchor=(0.5, 0.0), ncol=legend_columns(fig, handles), fontsize=8)
    return save(fig, run, "traction_direction", outdir, tight=False)


def plot_traction_radius(run, outdir):
    if not run.has_fields("traction"):
        return note(f"{run.stem}: no traction field, traction_radius skipped")
    if run.reference is None:
        return note(f"{run.stem}: not a single circular contact, traction_radius skipped")
    if run.reference.traction is None:
        return note(f"{run.stem}: no /reference/traction, traction_radius skipped")
    row = run.n - 1
    a = run.reference.a
    x, y = run.grid["x"] - run.x0, run.grid["y"] - run.y0
    r = np.hypot(x, y)
    tx, ty = run.fields["traction"][row, :, 0], run.fields["traction"][row, :, 1]
    with np.errstate(invalid="ignore", divide="ignore"):
        tth = np.where(r > 0, (-y * tx + x * ty) / r, 0.0) * 1e-6
        trr = np.where(r > 0, (x * tx + y * ty) / r, 0.0) * 1e-6
    full = run.grid["area"] >= 0.999 * run.h ** 2 if "area" in run.grid else np.ones_like(r, bool)
    fig, ax = plt.subplots(figsize=FIGSIZE)
    ax.plot(r[full] / a, tth[full], "o", ms=3.5, color="tab:blue", label="τ_θ, torslip")
    if (~full).any():
        ax.plot(r[~full] / a, tth[~full], "o", ms=3.5, mfc="none", color="tab:blue",
                label="τ_θ, elements cut by the contact edge")
    ax.plot(r / a, trr, "x", ms=3, color="0.55", label="τ_r, torslip")
    closed = run.reference.traction
    rr, ref, fp = closed["r"], closed["tau"] * 1e-6, closed["friction_bound"] * 1e-6
    ax.plot(rr / a, ref, label=run.reference.label, **REF_STYLE)
    both_signs = np.min(tth) < -0.05 * np.max(np.abs(tth)) or np.min(ref) < 0
    ax.plot(rr / a, fp, color="0.5", lw=0.7, ls=":", label="± f p(r)" if both_signs else "f p(r)")
    if both_signs:
        ax.plot(rr / a, -fp, color="0.5", lw=0.7, ls=":")
    ax.set_xlim(0, max(1.05, (r.max() / a) * 1.02))
    ax.set_xlabel("r / a")
    ax.set_ylabel("traction (MPa)")
    ax.axhline(0, color="0.85", lw=0.6, zorder=0)
    ax.legend(fontsize=7.5, loc="best")
    suptitle(fig, run, "circumferential traction against radius at the last step\n" + run.step_label(row))
    return save(fig, run, "traction_radius", outdir)


def plot_pressure(run, outdir):
    """The normal pressure of every element with the contact's outline: drawn for a profile contact (whose
    pressure the normal solve found) or where the file has /fields/pressure."""
    if run.rings or not run.h or ("pressure" not in run.fields and "approach" not in run.series):
        return None
    p = np.asarray(run.fields.get("pressure", run.grid["pressure"])) * 1e-6
    p = p[-1] if p.ndim == 2 else p  # a pressure that changes: the last step's
    fig, ax = plt.subplots(figsize=(FIGSIZE[0], FIGSIZE[0] * min(max(map_aspect(run), 0.25), 1.2) + 1.2))
    pc = PolyCollection(squares(run), array=p, cmap="viridis", edgecolors="none")
    pc.set_clim(0, max(float(p.max()), 1e-30))
    ax.add_collection(pc)
    map_axes(ax, run)
    what = "normal pressure and the contact's outline"
    if "approach" in run.series and "contact_area" in run.series:
        what += (f" (approach {run.series['approach'][0] * 1e6:.3g} um, "
                 f"contact area {run.series['contact_area'][0] * 1e6:.3g} mm²)")
    suptitle(fig, run, what)
    cb = fig.colorbar(pc, ax=ax, shrink=0.85)
    cb.set_label("pressure (MPa)")
    return save(fig, run, "pressure", outdir)
