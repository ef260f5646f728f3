"""Plots of the series against each other: moment-twist, centre of rotation, dissipation per cycle
and stick fraction, each with its closed form from /reference where the file has one."""

import re
import textwrap

import numpy as np
import matplotlib.pyplot as plt
from matplotlib.ticker import FuncFormatter

from .layout import FIGSIZE, REF_STYLE, save, suptitle
from .run import note


def _final_difference(run, at_steps):
    """The title's comparison of the last step with the closed form, or None."""
    s = run.series
    last = at_steps[-1]
    key, unit, scale = ("twist", "mrad", 1e3) if run.control == "moment" else ("M", "N·m", 1.0)
    big = np.max(np.abs(at_steps[np.isfinite(at_steps)])) if np.isfinite(at_steps).any() else 0.0
    if not (np.isfinite(last) and big > 0):
        return None
    label = run.reference.label
    diff = (s[key][-1] - last) / (abs(last) if abs(last) > 0.5 * big else big) * 100
    return (f"final {key} {s[key][-1] * scale:.4g} {unit}, {label} {last * scale:.4g} {unit} "
            f"({diff:+.2f} %{'' if abs(last) > 0.5 * big else ' of the largest ' + key})")


def plot_moment_twist(run, outdir):
    s = run.series
    if "M" not in s or "twist" not in s or run.n == 0:
        return note(f"{run.stem}: no M/twist series, moment_twist skipped")
    M, tw = np.concatenate([[0.0], s["M"]]), np.concatenate([[0.0], s["twist"]]) * 1e3
    fig, ax = plt.subplots(figsize=FIGSIZE)
    ax.plot(tw, M, color="0.6", lw=0.8, zorder=1)
    sc = ax.scatter(tw[1:], M[1:], c=run.steps, cmap="viridis", s=12, zorder=2, label="torslip")
    cb = fig.colorbar(sc, ax=ax)
    cb.set_label("step")
    stopped = run.status not in ("", "done")
    if stopped:  # where the run stopped early, and why (the file's status attribute)
        ax.plot(tw[-1:], M[-1:], "X", color="tab:red", ms=10, zorder=3, label=f"stopped: {run.status}")
    text = []
    ref = run.reference
    if ref is not None:
        # the history from the unloaded state, each step cut in eight (/reference/curve)
        rx, ry = ref.curve["twist"] * 1e3, ref.curve["M"]
        ok = np.isfinite(rx) & np.isfinite(ry)
        ax.plot(rx[ok], ry[ok], label=ref.label, **REF_STYLE)
        line = _final_difference(run, ref.response(run.control))
        if line:
            text.append(line)
    Mmax, what = ((ref.M_max, "gross slip $M_{max}$ (closed form)") if ref is not None
                  else (run.max_moment, "largest moment of the grid"))
    if Mmax and np.max(np.abs(M)) > 0.8 * Mmax:
        for sgn in (1, -1) if np.min(M) < -0.8 * Mmax else (1,):
            ax.axhline(sgn * Mmax, color="0.4", lw=0.7, ls=":", label=what if sgn == 1 else None)
    ax.set_xlabel("twist (mrad)")
    ax.set_ylabel("M (N·m)")
    ax.axhline(0, color="0.85", lw=0.6, zorder=0)
    ax.axvline(0, color="0.85", lw=0.6, zorder=0)
    ax.legend(loc="lower right" if np.min(M) >= 0 else "best", fontsize=8)
    if text:
        ax.set_title("; ".join(text), fontsize=8)
    suptitle(fig, run, f"moment against twist ({run.control} control)" + (f", stopped: {run.status}" if stopped else ""))
    return save(fig, run, "moment_twist", outdir)


def _centre_limits(run, ax, vals):
    """Axis limits around the median centre; returns how many values fall outside them."""
    if run.reference is not None:
        extent = run.reference.a
    elif run.grid:
        extent = float(np.max(np.hypot(run.grid["x"], run.grid["y"])))
    else:
        extent = 1e-3
    floor = 0.05 * extent * 1e3
    if not vals.size:
        return 0
    centre = float(np.median(vals))
    q1, q99 = np.percentile(vals, [1, 99]) if vals.size > 10 else (vals.min(), vals.max())
    spread = q99 - q1
    lo, hi = min(q1 - 0.1 * spread, centre - floor), max(q99 + 0.1 * spread, centre + floor)
    ax.set_ylim(lo, hi)
    return int(np.sum((vals < lo) | (vals > hi)))


def plot_centre(run, outdir):
    s = run.series
    if not all(k in s for k in ("M", "xc", "yc")):
        return note(f"{run.stem}: no xc/yc series, centre skipped")
    M = s["M"]
    cyclic = len(run.turning_points()) > 0
    fig, ax = plt.subplots(figsize=FIGSIZE)
    style = {"xc": dict(color="tab:blue", marker="o", ms=5, mfc="none"),
             "yc": dict(color="tab:red", marker="s", ms=2.5)}
    for key in ("xc", "yc"):
        st = style[key]
        if key + "_step" in s:
            ax.plot(M, s[key + "_step"] * 1e3, ls="none", alpha=0.3, label=f"{key}_step (this step's increment)",
                    **{**st, "marker": "+" if key == "xc" else "x", "ms": 5})
        ax.plot(M, s[key] * 1e3, ls="none" if cyclic else "-", lw=0.8, label=f"{key} (accumulated)", **st)
    vals = np.concatenate([s[k] for k in ("xc", "yc", "xc_step", "yc_step") if k in s]) * 1e3
    out = _centre_limits(run, ax, vals[np.isfinite(vals)])
    if run.reference is not None:
        ax.axhline(run.x0 * 1e3, label="closed form (circle centre)", **REF_STYLE)
        if run.y0 != run.x0:
            ax.axhline(run.y0 * 1e3, **REF_STYLE)
    ax.set_xlabel("M (N·m)")
    ax.set_ylabel("centre of rotation (mm)")
    ax.legend(fontsize=7.5, loc="upper right")
    info = []
    for key in ("xc", "yc"):
        v = s[key][np.isfinite(s[key])]
        if v.size:
            info.append(f"max |{key} − {'x0' if key == 'xc' else 'y0'}| = "
                        f"{np.max(np.abs(v - (run.x0 if key == 'xc' else run.y0))) * 1e3:.2g} mm")
    n_nan = int(np.isnan(s["xc"]).sum())
    if n_nan:
        info.append(f"{n_nan} step(s) undefined (zero twist)")
    if out:
        info.append(f"{out} per-step value(s) beyond the axes")
    ax.text(0.01, 0.01, "; ".join(info), transform=ax.transAxes, fontsize=7, color="0.3")
    suptitle(fig, run, "centre of rotation against moment")
    return save(fig, run, "centre", outdir)


def cycles(run):
    """(start row, end row) from one positive peak of the control variable to the next."""
    x = run.control_values()
    tp = run.turning_points()
    peaks = [i for i in tp if x[i] > 0 and (i + 1 >= run.n or x[i + 1] < x[i])]
    # a history that ends rising at (about) the previous peak completes its last cycle there
    if peaks and run.n >= 2 and x[-1] > x[-2] and x[-1] >= 0.98 * x[peaks[-1]] and peaks[-1] != run.n - 1:
        peaks.append(run.n - 1)
    return list(zip(peaks[:-1], peaks[1:]))


def _cycle_energies(run, cyc):
    """Amplitude, dissipation, loop area and closedness (±M* about zero) of each cycle."""
    s = run.series
    M, tw, D = s["M"], s["twist"], s["dissipation"]
    amp, W, loop, closed = [], [], [], []
    for i, j in cyc:
        seg_M, seg_t = M[i:j + 1], tw[i:j + 1]
        A = 0.5 * (seg_M.max() - seg_M.min())
        amp.append(A)
        W.append(D[j] - D[i])
        loop.append(float(np.sum(0.5 * (seg_M[1:] + seg_M[:-1]) * np.diff(seg_t))))
        # a closed loop between +-M*: ends where it began, symmetric about zero
        closed.append(abs(M[j] - M[i]) <= 0.02 * A and abs(seg_M.max() + seg_M.min()) <= 0.04 * A)
    return map(np.asarray, (amp, W, loop, closed))


def _rainflow_energies(run):
    """Amplitude (half the moment range) and energy of each full rainflow cycle of /cycles, or None."""
    c = run.cycles
    if not c or "count" not in c:
        return None
    full = c["count"] == 1.0
    if "channel" in c:  # the torsion channel's counted loops, not the cycles a wear jump stood for
        full &= (c["channel"] == 0) & (c["jumped"] == 0)
    if not full.any():
        return None
    return 0.5 * c["moment_range"][full], c["energy"][full]


def _label_cycles(ax, amp, W):
    groups = []                        # cycles that fall on the same point share one label
    for k in range(len(amp)):
        for g in groups:
            if np.isclose(amp[k], amp[g[0]], rtol=1e-3) and np.isclose(W[k], W[g[0]], rtol=1e-2):
                g.append(k)
                break
        else:
            groups.append([k])
    if len(groups) <= 8:
        for n, g in enumerate(groups):
            names = (f"cycle {g[0] + 1}" if len(g) == 1 else
                     f"cycles {g[0] + 1}–{g[-1] + 1}" if g == list(range(g[0], g[-1] + 1)) else
                     "cycles " + ", ".join(str(k + 1) for k in g))
            ax.annotate(names, (amp[g[0]], W[g[0]]), xytext=(6, -10 - 8 * (n % 3)), textcoords="offset points",
                        fontsize=7)


def _closed_form_dissipation(run, ax, amp, W, closed, top):
    """Draws /reference/cycle up to `top`; returns the title's comparison and the curve's largest value."""
    ref = run.reference
    Ms, Wc = ref.cycle["amplitude"], ref.cycle["dissipation"]
    keep = Ms <= top
    ax.plot(Ms[keep], Wc[keep], label="closed form", **REF_STYLE)
    text = []
    if closed.any():
        parts = []
        for A_ in np.unique(np.round(amp[closed], 12)):
            sel = closed & np.isclose(amp, A_, rtol=1e-6)
            ratio = W[sel].mean() / ref.cycle_dissipation_at(A_) - 1
            parts.append(f"{A_:.3g} N·m: {ratio * 100:+.1f} %")
        if len(parts) > 4:
            r = [float(p.split(":")[1].strip(" %")) for p in parts]
            parts = [f"{min(r):+.1f} % to {max(r):+.1f} %"]
        text.append("closed cycles against the closed form: " + ", ".join(parts))
    return text, Wc[keep].max()


def plot_dissipation(run, outdir):
    s = run.series
    if "dissipation" not in s:
        return note(f"{run.stem}: no dissipation series, dissipation skipped")
    rainflow = _rainflow_energies(run)
    if rainflow is not None:
        # Rainflow's full cycles close on themselves: a noisy record's small loops inside large ones
        # count as cycles of their own, each with the energy of its own closed loop.
        amp, W = rainflow
        closed = np.ones(len(amp), dtype=bool)
        loop = np.full(len(amp), np.nan)
    else:
        cyc = cycles(run)
        if not cyc:
            return note(f"{run.stem}: no complete cycle (positive peak to positive peak), dissipation skipped")
        amp, W, loop, closed = _cycle_energies(run, cyc)
    fig, ax = plt.subplots(figsize=FIGSIZE)
    if rainflow is not None:
        ax.plot(amp, W, "o", color="tab:blue", ms=6, label="dissipation per full rainflow cycle (/cycles)")
    elif closed.any():
        ax.plot(amp[closed], W[closed], "o", color="tab:blue", ms=6, label="dissipation per closed ±M* cycle")
        ax.plot(amp[closed], loop[closed], "D", mfc="none", color="tab:red", ms=8, label="loop area ∮ M d(twist)")
    if (~closed).any():
        ax.plot(amp[~closed], W[~closed], "o", mfc="none", color="0.5", ms=5,
                label="dissipation, other peak-to-peak cycles")
    if rainflow is None:
        _label_cycles(ax, amp, W)
    positive = W > 0
    logscale = positive.any() and amp[positive].max() > 1.5 * amp[positive].min()
    text, ref_max = [], 0.0
    top = 1.15 * amp.max()
    if run.reference is not None and run.reference.cycle is not None:
        top = min(0.995 * run.reference.M_max, top)
        text, ref_max = _closed_form_dissipation(run, ax, amp, W, closed, top)
    if logscale:
        ax.set_xscale("log")
        ax.set_yscale("log")
        plain = FuncFormatter(lambda v, _: f"{v:g}")
        ax.xaxis.set_major_formatter(plain)
        ax.xaxis.set_minor_formatter(FuncFormatter(lambda v, _: f"{v:g}" if f"{v:g}"[-1] in "25" else ""))
        lo = amp[positive].min() / 1.3
        ax.set_xlim(lo, top * 1.05)
        ymin = W[positive].min() / 3
        ax.set_ylim(ymin, np.nanmax(np.concatenate([W, loop])) * 3)
    else:
        ax.set_xlim(0, top * 1.02)
        ax.set_ylim(0, 1.15 * max(np.nanmax(np.concatenate([W, loop])), ref_max))
    ax.set_xlabel("amplitude M* = half peak-to-peak of M (N·m)")
    ax.set_ylabel("energy per cycle (J)")
    ax.legend(fontsize=8, loc="upper left")
    if text:
        ax.set_title("\n".join(textwrap.wrap("; ".join(text), 80)), fontsize=8)
    how = "rainflow cycles" if rainflow is not None else "positive peak to positive peak"
    suptitle(fig, run, f"dissipation per cycle ({how} of the "
             + ("twist" if run.control == "twist" else "moment") + ")")
    return save(fig, run, "dissipation", outdir)


def plot_stick_fraction(run, outdir):
    s = run.series
    regions = sorted((k for k in s if re.fullmatch(r"stick_fraction_\d+", k)), key=lambda k: int(k.rsplit("_", 1)[1]))
    if "stick_fraction" not in s and not regions:
        return note(f"{run.stem}: no stick fraction series, stick_fraction skipped")
    fig, ax = plt.subplots(figsize=FIGSIZE)
    steps = run.steps
    if "stick_fraction" in s:
        lab = "whole contact" + (" (= region 0)" if len(regions) == 1 else "")
        ax.plot(steps, s["stick_fraction"], "-", color="black", lw=1.6, label=lab)
    if len(regions) > 1:
        for k in regions:
            ax.plot(steps, s[k], "-", lw=1.0, label="region " + k.rsplit("_", 1)[1])
    if run.reference is not None:
        c = run.reference.stick_radius()
        ax.plot(steps, (c / run.reference.a) ** 2, label=f"{run.reference.label} (c/a)²", **REF_STYLE)
    if "segment" in s:
        for b in np.nonzero(np.diff(s["segment"]))[0]:
            ax.axvline(steps[b] + 0.5, color="0.8", lw=0.7, zorder=0)
    ax.set_ylim(-0.02, 1.02)
    ax.set_xlabel("step")
    ax.set_ylabel("stick area fraction")
    ax.legend(fontsize=8, loc="best")
    suptitle(fig, run, "stick fraction against step" + (" (grey lines: segment boundaries)"
                                                        if "segment" in s and np.any(np.diff(s["segment"])) else ""))
    return save(fig, run, "stick_fraction", outdir)
