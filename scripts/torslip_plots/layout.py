"""Figure helpers shared by the plots: style, titles, saving, element squares and map panels."""

import math
import os
import textwrap

import numpy as np

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402
from matplotlib.layout_engine import ConstrainedLayoutEngine  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402

DPI = 120
FIGSIZE = (6.0, 4.5)
STICK_COLOUR = "#4c72b0"
SLIP_COLOUR = "#dd8452"
NEVER_COLOUR = "#d9d9d9"
REF_STYLE = dict(color="black", lw=0.9, ls="--")


def suptitle(fig, run, what):
    fig.suptitle("\n".join(textwrap.wrap(run.title, 80)) + f"\n{what}", fontsize=10)


def save(fig, run, name, outdir, tight=True, rect=None):
    path = os.path.join(outdir, f"{run.stem}_{name}.png")
    if tight:
        fig.tight_layout(rect=rect)
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    print(path)
    return path


def squares(run, rows=None):
    x, y, h = run.grid["x"], run.grid["y"], run.h
    if rows is not None:
        x, y = x[rows], y[rows]
    xm, ym, hm = x * 1e3, y * 1e3, h * 1e3 / 2
    return np.stack([np.stack([xm - hm, ym - hm], -1), np.stack([xm + hm, ym - hm], -1),
                     np.stack([xm + hm, ym + hm], -1), np.stack([xm - hm, ym + hm], -1)], 1)


def outline_segments(run):
    """Boundary of the union of the element squares (mm)."""
    x, y, h = run.grid["x"], run.grid["y"], run.h
    i = np.round((x - x.min()) / h).astype(int)
    j = np.round((y - y.min()) / h).astype(int)
    cells = set(zip(i.tolist(), j.tolist()))
    x0, y0 = x.min() - h / 2, y.min() - h / 2
    segs = []
    for (a, b) in cells:
        X0, Y0 = x0 + a * h, y0 + b * h
        if (a - 1, b) not in cells:
            segs.append([(X0, Y0), (X0, Y0 + h)])
        if (a + 1, b) not in cells:
            segs.append([(X0 + h, Y0), (X0 + h, Y0 + h)])
        if (a, b - 1) not in cells:
            segs.append([(X0, Y0), (X0 + h, Y0)])
        if (a, b + 1) not in cells:
            segs.append([(X0, Y0 + h), (X0 + h, Y0 + h)])
    return np.array(segs) * 1e3


def map_axes(ax, run, show_c=None, c_label=None):
    ax.add_collection(LineCollection(outline_segments(run), colors="black", linewidths=0.8))
    x, y, h = run.grid["x"] * 1e3, run.grid["y"] * 1e3, run.h * 1e3
    pad = 1.0 * h
    ax.set_xlim(x.min() - pad, x.max() + pad)
    ax.set_ylim(y.min() - pad, y.max() + pad)
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    handles = []
    if run.reference is not None:
        c0 = (run.x0 * 1e3, run.y0 * 1e3)
        ax.add_patch(Circle(c0, run.reference.a * 1e3, fill=False, color="0.35", lw=0.8, ls=":"))
        handles.append(Line2D([], [], color="0.35", lw=0.8, ls=":", label="contact radius a"))
        if show_c is not None and show_c > 0:
            ax.add_patch(Circle(c0, show_c * 1e3, fill=False, **REF_STYLE))
            handles.append(Line2D([], [], label=c_label, **REF_STYLE))
    return handles


def legend_columns(fig, handles):
    chars = sum(len(h.get_label()) + 6 for h in handles)
    return len(handles) if chars * 0.075 < fig.get_figwidth() else int(math.ceil(len(handles) / 2))


def map_aspect(run):
    """Height over width of the element layout (with the map margin)."""
    x, y, h = run.grid["x"], run.grid["y"], run.h
    return (np.ptp(y) + 3 * h) / (np.ptp(x) + 3 * h)


def panel_grid(n, aspect=1.0):
    if aspect < 0.5:                      # wide contacts: one column
        ncol = 1
    elif aspect > 2.0:                    # tall contacts: one row
        ncol = min(n, 4)
    else:
        ncol = 1 if n == 1 else (2 if n <= 4 else 3)
    nrow = int(math.ceil(n / ncol))
    return nrow, ncol


def panels(run, rows, what):
    aspect = map_aspect(run)
    nrow, ncol = panel_grid(len(rows), aspect)
    if ncol == 1 and len(rows) > 1:
        width = 6.5
        height = nrow * (min(max(5.4 * aspect, 1.2), 4.0) + 0.9) + 1.3
    elif ncol == 1:
        width, height = 6.0, min(max(5.0 * aspect, 1.5), 6.0) + 1.6
    else:
        pw = 3.6 if aspect <= 2.0 else 2.2
        width = max(pw * ncol + 0.8, 6.0)
        height = nrow * (min(pw * aspect, 6.0) + 0.9) + 1.3
    fig, axes = plt.subplots(nrow, ncol, figsize=(width, height), squeeze=False)
    fig.set_layout_engine(ConstrainedLayoutEngine(rect=(0, 0.6 / height, 1, 1 - 0.6 / height)))
    for ax in axes.ravel()[len(rows):]:
        ax.set_visible(False)
    suptitle(fig, run, what)
    return fig, axes.ravel()[:len(rows)]


def c_ref(run, row):
    if run.reference is None:
        return None, None
    lab = "Lubkin stick radius c" if run.reference.label == "Lubkin" else "Masing stick radius c′"
    return run.reference.stick_radius(row), lab
