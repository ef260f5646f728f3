"""A coupled run's normal loading stage (/loading): the stick ratio at each load against Goodman's
closed form (the pressure held Hertzian), and the tractions the stage leaves (docs/THEORY.md, "The
normal loading stage")."""

import math

import numpy as np

from .layout import FIGSIZE, REF_STYLE, plt, save, suptitle
from .run import note


def goodman_beta_over_friction(c):
    """|β|/f for the stick ratio c = c/a on Hertz's pressure: c K(sqrt(1 − c²)) / artanh c, with
    K(sqrt(1 − c²)) = π / (2 AGM(1, c)) (docs/REFERENCE_DERIVATIONS.md, "Goodman's approximation")."""
    if c >= 1.0:
        return 0.0
    x, y = 1.0, c
    for _ in range(64):
        if x - y <= 4e-16 * x:
            break
        x, y = 0.5 * (x + y), math.sqrt(x * y)
    return c * math.pi / (2 * x) / math.atanh(c)


def goodman_stick_ratio(q):
    """The inverse: c/a for |β|/f = q ≥ 0 (bisection on log c; 4 exp(−q) beyond q = 600)."""
    if q <= 0.0:
        return 1.0
    if q > 600.0:
        return 4.0 * math.exp(-q)
    lo, hi = math.log(4.0) - q - 40.0, 0.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if goodman_beta_over_friction(math.exp(mid)) > q:
            lo = mid
        else:
            hi = mid
    return math.exp(0.5 * (lo + hi))


# The names these had when the form was called Spence's, kept as aliases.
spence_beta_over_friction = goodman_beta_over_friction
spence_stick_ratio = goodman_stick_ratio


def plot_loading(run, outdir):
    """Left: √(stick area / contact area) at each loading step against the load, with Goodman's c/a
    (the reference of goodman; full coupling sticks less) where the friction is one coefficient. Right, where step 0's traction was recorded: each loaded
    element's radial and circumferential force over f P_k against r/a at the first step (a hold
    step shows the loading's end state)."""
    if not run.loading:
        return note(f"{run.stem}: no /loading group (not a coupled run), loading skipped")
    P, c = run.loading["P"], run.loading["stick_ratio"]
    traction = run.fields.get("traction")
    two = traction is not None and traction.ndim == 3 and "P" in run.grid and run.h
    fig, axes = plt.subplots(1, 2 if two else 1, figsize=((2.0 if two else 1.0) * FIGSIZE[0], FIGSIZE[1]))
    ax = axes[0] if two else axes
    ax.plot(P, c, "o-", ms=3, label="computed")
    friction = run.grid.get("friction")
    if run.dundurs_beta is not None and friction is not None and np.ptp(friction[friction > 0]) == 0:
        q = abs(run.dundurs_beta) / float(friction[friction > 0][0])
        ax.axhline(goodman_stick_ratio(q), label=f"Goodman's form, Hertz pressure (|β|/f = {q:.3g})", **REF_STYLE)
    ax.set_xlabel("normal load P (N)")
    ax.set_ylabel("stick ratio c/a")
    ax.set_ylim(0.0, 1.05)
    ax.legend(fontsize=8)
    if two:
        bx = axes[1]
        x, y = run.grid["x"] - run.x0, run.grid["y"] - run.y0
        r = np.hypot(x, y)
        # Forces against bounds: the traction is per element square h², the pressure per area inside the contact.
        bound = friction * run.grid["P"]
        on = (bound > 0) & (r > 0)
        t = traction[0] * run.h ** 2
        radial = (t[:, 0] * x + t[:, 1] * y) / np.where(r > 0, r, 1.0)
        hoop = (t[:, 1] * x - t[:, 0] * y) / np.where(r > 0, r, 1.0)
        a = r[on].max() + 0.5 * run.h
        bx.plot(r[on] / a, radial[on] / bound[on], ".", ms=2, label="radial")
        bx.plot(r[on] / a, hoop[on] / bound[on], ".", ms=2, label="circumferential")
        bx.axhline(1.0, **REF_STYLE)
        bx.axhline(-1.0, **REF_STYLE)
        bx.set_xlabel("r / a (a: the outermost loaded element)")
        bx.set_ylabel("element force / (f P_k)")
        bx.legend(fontsize=8)
        bx.set_title(f"step {int(run.steps[0])}", fontsize=9)
    suptitle(fig, run, "the normal loading stage: stick ratio against load" + ("; tractions at step 0" if two else ""))
    return save(fig, run, "loading", outdir)
