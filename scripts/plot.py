#!/usr/bin/python3
"""Plots of a torslip run (the HDF5 file written by `torslip run CONFIG`).

    scripts/plot.py RUN.h5 [RUN2.h5 ...] [--steps i,j,k] [--out DIR]
    scripts/plot.py --study STUDY.csv [--out DIR]

For every run file the following PNGs are written beside it (or into --out), named
<stem>_<plot>.png; a plot whose data is absent is skipped with a note on stderr.

  moment_twist        moment against twist, the points coloured by step       (+ Lubkin / Masing)
  centre              centre of rotation (xc, yc, and the per-step xc_step, yc_step) against the moment
  stickslip           stick/slip maps at the chosen steps                      (+ stick radius c)
  slip_order          the step at which each element first slipped            (+ stick radius c)
  traction            traction magnitude maps at the chosen steps (MPa)       (+ stick radius c)
  traction_direction  unit traction vectors at the chosen steps, coloured stick/slip
  traction_radius     circumferential traction against r/a at the last step   (+ Lubkin / Masing)
  dissipation         dissipation per cycle against the moment amplitude      (+ closed form)
  stick_fraction      stick area fraction against step, every region          (+ (c/a)^2)

References (thin black dashed lines) are drawn when the scene is a single circle with Hertz or uniform
pressure (contact.hertz, or one circular region): Hertz contact radius, Lubkin's virgin curve, Masing's
rule with memory erasure for any history of the control variable (moment or twist), the superposed
Lubkin tractions, and the closed-form dissipation per cycle W = 4 M* g* - 8 int_0^M* g_v dM. Twists are
the relative twist of the pair (G_pair = (1/G1 + 1/G2)^-1, a rigid body contributes nothing).

--steps takes step indices (the /series/step values; negative counts from the end). By default a few
steps spread over the run including the last, or the first turning points for a cyclic history.

--study STUDY.csv (columns solver, grid_n, elements, wall_time, twist_error_final) plots |twist error|
against wall time, log-log, one line per solver, into <stem>_error_vs_time.png.

Needs only numpy, h5py and matplotlib (Debian 12: python3-numpy, python3-h5py, python3-matplotlib);
PyYAML is used for the scene text when present, otherwise a small reader of the YAML subset scenes use.
"""

import argparse
import csv
import math
import os
import re
import sys
import textwrap

import numpy as np

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import LineCollection, PolyCollection  # noqa: E402
from matplotlib.colors import BoundaryNorm, ListedColormap  # noqa: E402
from matplotlib.layout_engine import ConstrainedLayoutEngine  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Circle, Patch  # noqa: E402
from matplotlib.ticker import FuncFormatter, MaxNLocator  # noqa: E402

DPI = 120
FIGSIZE = (6.0, 4.5)
STICK_COLOUR = "#4c72b0"
SLIP_COLOUR = "#dd8452"
NEVER_COLOUR = "#d9d9d9"
REF_STYLE = dict(color="black", lw=0.9, ls="--")


def note(msg):
    print(f"plot.py: {msg}", file=sys.stderr)


# ---------------------------------------------------------------------------------------------------
# Complete elliptic integrals by the arithmetic-geometric mean
# ---------------------------------------------------------------------------------------------------

def ellipke(k2, kp):
    """K(k), E(k) and K - E for modulus k, given k^2 and the complementary modulus k' = sqrt(1 - k^2).

    Both are passed so that neither end loses accuracy; K - E is formed as K * sum(2^(n-1) c_n^2),
    with c_{n+1} = c_n^2 / (4 a_{n+1}), free of cancellation for small k.
    """
    k2 = np.asarray(k2, dtype=float)
    kp = np.asarray(kp, dtype=float)
    a = np.ones(np.broadcast(k2, kp).shape)
    b = np.broadcast_to(kp, a.shape).astype(float)
    c2 = np.broadcast_to(k2, a.shape).astype(float)
    s = 0.5 * c2
    w = 0.5
    for _ in range(60):
        a_next = 0.5 * (a + b)
        b = np.sqrt(a * b)
        c = c2 / (4.0 * a_next)          # c_{n+1} = (a_n - b_n)/2, computed without subtraction
        a = a_next
        c2 = c * c
        w *= 2.0
        s = s + w * c2
        if np.all(c2 <= 1e-34 * np.maximum(s, 1e-300)):
            break
    K = np.pi / (2.0 * a)
    return K, K * (1.0 - s), K * s


# ---------------------------------------------------------------------------------------------------
# Scene text: PyYAML when installed, else a reader of the YAML subset scene files use
# ---------------------------------------------------------------------------------------------------

def _strip_comment(line):
    out, quote = [], None
    for i, ch in enumerate(line):
        if quote:
            if ch == quote:
                quote = None
        elif ch in "'\"":
            quote = ch
        elif ch == "#" and (i == 0 or line[i - 1] in " \t"):
            break
        out.append(ch)
    return "".join(out).rstrip()


def _scalar(tok):
    t = tok.strip()
    if len(t) >= 2 and t[0] == t[-1] and t[0] in "'\"":
        return t[1:-1]
    low = t.lower()
    if low in ("true", "yes", "on"):
        return True
    if low in ("false", "no", "off"):
        return False
    if low in ("null", "~", ""):
        return None
    try:
        return int(t)
    except ValueError:
        pass
    try:
        return float(t)
    except ValueError:
        return t


def _flow(text, i=0):
    """Parse a flow value starting at text[i]; returns (value, index after it)."""
    n = len(text)
    while i < n and text[i] == " ":
        i += 1
    if i < n and text[i] in "[{":
        close = "]" if text[i] == "[" else "}"
        is_map = text[i] == "{"
        i += 1
        items = {} if is_map else []
        while True:
            while i < n and text[i] in " ,":
                i += 1
            if i >= n:
                raise ValueError("unterminated flow collection")
            if text[i] == close:
                return items, i + 1
            if is_map:
                j = i
                while j < n and not (text[j] == ":" and (j + 1 >= n or text[j + 1] in " ,}")):
                    j += 1
                key = _scalar(text[i:j])
                val, i = _flow(text, j + 1)
                items[key] = val
            else:
                val, i = _flow(text, i)
                items.append(val)
    j, quote, depth = i, None, 0
    while j < n:
        ch = text[j]
        if quote:
            if ch == quote:
                quote = None
        elif ch in "'\"":
            quote = ch
        elif ch in ",]}" and depth == 0:
            break
        j += 1
    return _scalar(text[i:j]), j


def _value(text):
    text = text.strip()
    if text[:1] in "[{":
        return _flow(text)[0]
    return _scalar(text)


def _split_key(content):
    """'key: value' -> (key, value text); None when the line is not a mapping entry."""
    if content[:1] in "[{'\"":
        m = re.match(r"""^(['"])(.*?)\1\s*:(\s|$)(.*)$""", content)
        return (m.group(2), m.group(4)) if m else None
    m = re.match(r"^([^:\s][^:]*?)\s*:(\s+(.*))?$", content)
    return (m.group(1), m.group(3) or "") if m else None


def mini_yaml(text):
    """Block mappings and sequences, flow collections, plain and quoted scalars, comments."""
    lines = []
    for raw in text.splitlines():
        s = _strip_comment(raw)
        if s.strip() and s.strip() not in ("---", "..."):
            lines.append((len(s) - len(s.lstrip(" ")), s.strip()))

    def block(i, indent):
        if i >= len(lines):
            return None, i
        if lines[i][1].startswith("- ") or lines[i][1] == "-":
            seq = []
            while i < len(lines) and lines[i][0] == indent and (lines[i][1].startswith("- ") or lines[i][1] == "-"):
                rest = lines[i][1][1:].lstrip()
                if not rest:
                    if i + 1 < len(lines) and lines[i + 1][0] > indent:
                        val, i = block(i + 1, lines[i + 1][0])
                    else:
                        val, i = None, i + 1
                    seq.append(val)
                elif _split_key(rest) and rest[:1] not in "[{":
                    sub = indent + (len(lines[i][1]) - len(rest))
                    lines[i] = (sub, rest)
                    val, i = block(i, sub)
                    seq.append(val)
                else:
                    seq.append(_value(rest))
                    i += 1
            return seq, i
        mapping = {}
        while i < len(lines) and lines[i][0] == indent:
            kv = _split_key(lines[i][1])
            if kv is None:
                raise ValueError(f"cannot read line {lines[i][1]!r}")
            key, rest = kv
            if rest.strip() in ("|", ">", "|-", ">-"):
                j, parts = i + 1, []
                while j < len(lines) and lines[j][0] > indent:
                    parts.append(lines[j][1])
                    j += 1
                mapping[key] = (" " if rest.startswith(">") else "\n").join(parts)
                i = j
            elif rest.strip():
                mapping[key] = _value(rest)
                i += 1
            elif i + 1 < len(lines) and (lines[i + 1][0] > indent or
                                          (lines[i + 1][0] == indent and lines[i + 1][1].startswith("-"))):
                mapping[key], i = block(i + 1, lines[i + 1][0])
            else:
                mapping[key] = None
                i += 1
        return mapping, i

    if not lines:
        return {}
    return block(0, lines[0][0])[0]


def parse_scene(text):
    try:
        import yaml  # optional
        return yaml.safe_load(text)
    except ImportError:
        pass
    except Exception as exc:  # a scene PyYAML cannot read: try the small reader
        note(f"PyYAML could not read the scene text ({exc}); trying the built-in reader")
    try:
        return mini_yaml(text)
    except Exception as exc:
        note(f"cannot read the scene text ({exc}); no references drawn")
        return None


# ---------------------------------------------------------------------------------------------------
# Closed-form references for a single circular contact
# ---------------------------------------------------------------------------------------------------

_GL_X, _GL_W = np.polynomial.legendre.leggauss(64)


def gauss(f, lo, hi):
    """Gauss-Legendre integral of the vectorised f over [lo, hi] (lo, hi arrays of the same shape)."""
    lo = np.asarray(lo, dtype=float)[..., None]
    hi = np.asarray(hi, dtype=float)[..., None]
    half = 0.5 * (hi - lo)
    x = lo + half * (1.0 + _GL_X)
    return np.sum(f(x) * _GL_W, axis=-1) * half[..., 0]


def _num(v):
    try:
        return float(v)
    except (TypeError, ValueError):
        return None


class CircleContact:
    """Torsion of a circular contact of radius a, Hertz or uniform pressure (Lubkin, Masing, Deresiewicz).

    The virgin curve is parametrised by rho = c/a (1 unloaded, 0 gross slip). Twists are those of the
    pair, with the pair shear modulus G.
    """

    def __init__(self, kind, a, P, f, G, center=(0.0, 0.0)):
        self.kind, self.a, self.P, self.f, self.G = kind, a, P, f, G
        self.center = center
        self.p0 = 3.0 * P / (2.0 * np.pi * a * a) if kind == "hertz" else P / (np.pi * a * a)
        self.M_max = (3.0 * np.pi / 16.0 if kind == "hertz" else 2.0 / 3.0) * f * P * a
        one = 1.0 - np.geomspace(1e-12, 0.5, 1500)
        small = np.geomspace(0.5, 1e-5, 1500)[1:]
        rho = np.concatenate([[1.0], one, small])
        M, g = self.moment(rho), self.twist(rho)
        keep = np.concatenate([[True], (np.diff(M) > 0) & (np.diff(g) > 0)])
        self._rho, self._M, self._g = rho[keep], M[keep], g[keep]

    # virgin curve as functions of rho = c/a
    def moment(self, rho):
        rho = np.asarray(rho, dtype=float)
        f, a, p0 = self.f, self.a, self.p0
        if self.kind == "hertz":
            # M = (8/3) f p0 a^3 int_rho^1 s^2 E(k_s) ds, integrated in d = 1 - s (k_s^2 = d(2 - d))
            def integrand(d):
                s = 1.0 - d
                return s * s * ellipke(d * (2.0 - d), s)[1]
            return (8.0 / 3.0) * f * p0 * a ** 3 * gauss(integrand, np.zeros_like(rho), 1.0 - rho)
        return (4.0 * f * p0 * a ** 3 / 3.0) * (np.arccos(np.clip(rho, 0, 1)) + rho * np.sqrt(np.clip(1 - rho * rho, 0, None)))

    def twist(self, rho):
        rho = np.asarray(rho, dtype=float)
        if self.kind == "hertz":
            k2 = (1.0 - rho) * (1.0 + rho)
            return self.f * self.p0 / (2.0 * self.G) * ellipke(k2, rho)[2]
        with np.errstate(divide="ignore"):
            return self.f * self.p0 / (2.0 * self.G) * np.arccosh(1.0 / np.clip(rho, 1e-300, 1.0))

    def _dmoment(self, rho):
        """dM/drho (negative)."""
        if self.kind == "hertz":
            E = ellipke((1 - rho) * (1 + rho), rho)[1]
            return -(8.0 / 3.0) * self.f * self.p0 * self.a ** 3 * rho * rho * E
        return -(8.0 / 3.0) * self.f * self.p0 * self.a ** 3 * rho * rho / np.sqrt(np.clip(1 - rho * rho, 1e-300, None))

    def _dtwist(self, rho):
        """dtwist/drho (negative)."""
        rho = np.clip(rho, 1e-300, None)
        if self.kind == "hertz":
            E = ellipke((1 - rho) * (1 + rho), rho)[1]
            return -self.f * self.p0 / (2.0 * self.G) * E / rho
        return -self.f * self.p0 / (2.0 * self.G) / (rho * np.sqrt(np.clip(1 - rho * rho, 1e-300, None)))

    def _invert(self, value, table, func, deriv):
        """rho with func(rho) = |value|: interpolation in the dense table, then Newton steps."""
        v = np.abs(np.asarray(value, dtype=float))
        rho = np.interp(v, table, self._rho, right=0.0)
        inside = (v > 0) & (v < table[-1])
        if np.any(inside):
            r = rho[inside] if rho.ndim else rho
            target = v[inside] if v.ndim else v
            for _ in range(2):
                step = (func(r) - target) / deriv(r)
                r = np.clip(r - step, 1e-300, 1.0)
            if rho.ndim:
                rho = rho.copy()
                rho[inside] = r
            else:
                rho = float(r)
        return rho

    def rho_of_moment(self, M):
        M = np.asarray(M, dtype=float)
        return np.where(np.abs(M) >= self.M_max, 0.0, self._invert(M, self._M, self.moment, self._dmoment))

    def rho_of_twist(self, g):
        return self._invert(g, self._g, self.twist, self._dtwist)

    def twist_of_moment(self, M):
        M = np.asarray(M, dtype=float)
        with np.errstate(divide="ignore"):
            g = self.twist(np.clip(self.rho_of_moment(M), 1e-300, 1.0))
        return np.sign(M) * np.where(np.abs(M) >= self.M_max, np.inf, np.where(M == 0, 0.0, g))

    def moment_of_twist(self, g):
        g = np.asarray(g, dtype=float)
        rho = self.rho_of_twist(g)
        return np.sign(g) * np.where(np.abs(g) >= self._g[-1], self.M_max, self.moment(rho))

    def pressure(self, r):
        r = np.asarray(r, dtype=float)
        inside = r <= self.a
        if self.kind == "hertz":
            return np.where(inside, self.p0 * np.sqrt(np.clip(1 - (r / self.a) ** 2, 0, None)), 0.0)
        return np.where(inside, self.p0, 0.0)

    def traction(self, r, c):
        """Virgin (monotonic-loading) circumferential traction at radii r for stick radius c, M > 0."""
        r = np.asarray(r, dtype=float)
        a, f = self.a, self.f
        tau = f * self.pressure(r)
        stick = r < c
        if np.any(stick):
            rs = r[stick]
            if self.kind == "hertz":
                # (2 f p0 r / pi) int_c^a E(k_s) ds / (s sqrt(s^2 - r^2)), s = sqrt(r^2 + q^2)
                def integrand(q):
                    s2 = rs[:, None] ** 2 + q * q
                    kp = np.sqrt(s2) / a
                    return ellipke(np.clip(1 - s2 / a ** 2, 0, 1), np.clip(kp, 0, 1))[1] / s2
                val = gauss(integrand, np.sqrt(c * c - rs * rs), np.sqrt(a * a - rs * rs))
                tau[stick] = 2.0 * f * self.p0 * rs / np.pi * val
            else:
                tau[stick] = 2.0 * f * self.p0 / np.pi * np.arctan(
                    rs * np.sqrt(max(a * a - c * c, 0.0)) / (a * np.sqrt(c * c - rs * rs)))
        return tau

    def cycle_dissipation(self, rho_star):
        """Closed-form energy per cycle +-M* (M* = moment(rho*)): W = 4 M* g* - 8 int_0^M* g_v dM."""
        rho_star = np.asarray(rho_star, dtype=float)
        Ms, gs = self.moment(rho_star), self.twist(rho_star)
        f, a, p0 = self.f, self.a, self.p0
        if self.kind == "hertz":
            def integrand(rho):  # g(rho) * (-dM/drho)
                k2 = (1 - rho) * (1 + rho)
                K, E, KmE = ellipke(k2, rho)
                return f * p0 / (2 * self.G) * KmE * (8.0 / 3.0) * f * p0 * a ** 3 * rho * rho * E
            integral = gauss(integrand, rho_star, np.ones_like(rho_star))
        else:
            def integrand(phi):  # rho = cos(phi)
                return (f * p0 / (2 * self.G) * np.arctanh(np.clip(np.sin(phi), 0, 1 - 1e-16))
                        * (8.0 / 3.0) * f * p0 * a ** 3 * np.cos(phi) ** 2)
            integral = gauss(integrand, np.zeros_like(rho_star), np.arccos(np.clip(rho_star, 0, 1)))
        return Ms, 4.0 * Ms * gs - 8.0 * integral


def reference_from_scene(scene):
    """A CircleContact for a Hertz scene or a single circular region, else None (with the reason)."""
    if not isinstance(scene, dict):
        return None, "no readable scene"
    bodies = scene.get("bodies")
    if not isinstance(bodies, list) or len(bodies) != 2:
        return None, "bodies not given as two entries"
    G_inv, E_inv = 0.0, 0.0
    for b in bodies:
        if isinstance(b, str) and b.strip().lower() == "rigid":
            continue
        if not isinstance(b, dict) or _num(b.get("E")) is None or _num(b.get("nu")) is None:
            return None, "a body without E and nu"
        E, nu = _num(b["E"]), _num(b["nu"])
        G_inv += 2.0 * (1.0 + nu) / E
        E_inv += (1.0 - nu * nu) / E
    if G_inv == 0.0:
        return None, "two rigid bodies"
    G = 1.0 / G_inv
    f = _num(scene.get("friction"))
    contact = scene.get("contact") or {}
    if isinstance(contact.get("hertz"), dict):
        h = contact["hertz"]
        R1, R2, P = _num(h.get("R1")), _num(h.get("R2")), _num(h.get("P"))
        if R1 is None or P is None or f is None:
            return None, "contact.hertz without R1 or P, or no friction"
        inv_R = 1.0 / R1 + (1.0 / R2 if R2 else 0.0)
        a = (3.0 * P / (4.0 * inv_R / E_inv)) ** (1.0 / 3.0)
        return CircleContact("hertz", a, P, f, G), None
    regions = contact.get("regions")
    if isinstance(regions, list) and len(regions) == 1 and isinstance(regions[0], dict):
        r = regions[0]
        if r.get("shape") != "circle":
            return None, "the single region is not a circle"
        a = _num(r.get("radius"))
        center = r.get("center") or [0.0, 0.0]
        f = _num(r.get("friction")) if r.get("friction") is not None else f
        pr = r.get("pressure") or {}
        if a is None or f is None or not isinstance(pr, dict):
            return None, "circle without radius, friction or pressure"
        if _num(pr.get("uniform")) is not None:
            p = _num(pr["uniform"])
            return CircleContact("uniform", a, p * np.pi * a * a, f, G, tuple(map(float, center))), None
        if isinstance(pr.get("hertz"), dict) and _num(pr["hertz"].get("p0")) is not None:
            p0 = _num(pr["hertz"]["p0"])
            return CircleContact("hertz", a, 2.0 * np.pi * a * a * p0 / 3.0, f, G, tuple(map(float, center))), None
        return None, "unknown pressure of the circular region"
    return None, "not a single circular contact"


# ---------------------------------------------------------------------------------------------------
# Masing's rule with memory, for any sequence of the control variable
# ---------------------------------------------------------------------------------------------------

def masing_terms(xs):
    """For each control value (starting from the unloaded state 0) the superposition terms (coef, u):

    response = sum coef * virgin(u). The virgin loading is [(sign x, |x|)]; each turning point T_i adds
    a branch (2 d_i, |x_{i+1} - x_i| / 2). A branch reaching the previous turning point closes the inner
    loop and both points are forgotten; the first branch rejoins the virgin curve at -T_1.
    The stick radius is that of the newest term.
    """
    stack, prev, direction, out = [], 0.0, 0, []
    for x in xs:
        d = int(np.sign(x - prev))
        if d != 0:
            if direction != 0 and d != direction:
                stack.append(prev)
            direction = d
            while True:
                if len(stack) >= 2 and d * (x - stack[-2]) >= 0:
                    del stack[-2:]
                elif len(stack) == 1 and d * (x + stack[0]) >= 0:
                    stack.pop()
                else:
                    break
        prev = x
        pts = stack + [x]
        terms = [(float(np.sign(pts[0])), abs(pts[0]))]
        for p, q in zip(pts[:-1], pts[1:]):
            terms.append((2.0 * np.sign(q - p), abs(q - p) / 2.0))
        out.append(terms)
    return out


class Reference:
    """The closed-form response of a run's history: twist or moment, stick radius, traction per step."""

    def __init__(self, contact, control, xs):
        self.contact, self.control = contact, control
        self.terms = masing_terms(xs)
        self.cyclic = any(len(t) > 1 for t in self.terms)
        self.label = "Masing" if self.cyclic else "Lubkin"

    def _virgin(self, u):
        c = self.contact
        return c.twist_of_moment(u) if self.control == "moment" else c.moment_of_twist(u)

    def _rho(self, u):
        c = self.contact
        return c.rho_of_moment(u) if self.control == "moment" else c.rho_of_twist(u)

    def response(self):
        """Twist (moment control) or moment (twist control) at every control value."""
        idx = np.array([i for i, t in enumerate(self.terms) for _ in t])
        coef = np.array([k for t in self.terms for k, _ in t])
        u = np.array([v for t in self.terms for _, v in t])
        val = np.zeros_like(u)
        pos = u > 0
        val[pos] = coef[pos] * self._virgin(u[pos])
        return np.bincount(idx, weights=val, minlength=len(self.terms))

    def stick_radius(self, i=None):
        if i is None:
            return self.contact.a * self._rho(np.array([t[-1][1] for t in self.terms]))
        return self.contact.a * float(self._rho(self.terms[i][-1][1]))

    def traction(self, i, r):
        c = self.contact
        return sum(k * c.traction(r, c.a * float(self._rho(u))) for k, u in self.terms[i] if u > 0)


# ---------------------------------------------------------------------------------------------------
# Reading a run
# ---------------------------------------------------------------------------------------------------

def _attr(attrs, key, default=None):
    v = attrs.get(key, default)
    if isinstance(v, bytes):
        v = v.decode("utf-8", "replace")
    if isinstance(v, np.ndarray) and v.shape == ():
        v = v[()]
        if isinstance(v, bytes):
            v = v.decode("utf-8", "replace")
    return v


class Run:
    def __init__(self, path):
        import h5py
        self.path = path
        self.stem = os.path.splitext(os.path.basename(path))[0]
        with h5py.File(path, "r") as h:
            self.series = {k: np.asarray(v[()]) for k, v in h["series"].items()} if "series" in h else {}
            self.grid = {k: np.asarray(v[()]) for k, v in h["grid"].items()} if "grid" in h else {}
            self.fields = {}
            if "fields" in h:
                for k, v in h["fields"].items():
                    self.fields[k] = np.asarray(v[()])
            attrs = dict(h.attrs)
        self.config = _attr(attrs, "config", "") or ""
        self.control = (_attr(attrs, "control") or "").strip().lower() or self._control_from_config()
        self.solver = _attr(attrs, "solver", "")
        self.max_moment = _num(_attr(attrs, "max_moment"))
        self.status = _attr(attrs, "status", "") or ""    # how the run ended; "" in older files
        self.rings = "r_inner" in self.grid                # the ring path: no 2D map to draw
        self.scene = parse_scene(self.config) if self.config else None
        title = _attr(attrs, "title") or (self.scene.get("title") if isinstance(self.scene, dict) else None)
        self.title = str(title) if title else self.stem
        self.n = len(self.series.get("M", []))
        self.steps = self.series.get("step", np.arange(self.n)).astype(int)
        self.contact, why = reference_from_scene(self.scene)
        if self.contact is None:
            note(f"{self.stem}: no closed-form reference ({why})")
        self.reference = None
        self.x0, self.y0 = (self.contact.center if self.contact else (0.0, 0.0))
        if self.contact is not None and self.n:
            self.reference = Reference(self.contact, self.control, self.control_values())
        if "x" in self.grid and "y" in self.grid:
            ux = np.unique(self.grid["x"])
            uy = np.unique(self.grid["y"])
            d = np.concatenate([np.diff(ux), np.diff(uy)])
            d = d[d > 1e-12 * max(np.ptp(self.grid["x"]), 1e-30)]
            self.h = float(d.min()) if d.size else None
        else:
            self.h = None

    def _control_from_config(self):
        m = re.search(r"control:\s*(moment|twist)", self.config)
        return m.group(1) if m else "moment"

    def control_values(self):
        return self.series["twist"] if self.control == "twist" else self.series["M"]

    def has_fields(self, name):
        f = self.fields.get(name)
        return f is not None and f.ndim >= 2 and f.shape[0] == self.n and self.grid and self.h

    def turning_points(self):
        """Row indices where the control variable reverses (from the unloaded state 0)."""
        x = np.concatenate([[0.0], self.control_values()])
        d = np.sign(np.diff(x))
        idx, last = [], 0
        for i, s in enumerate(d):
            if s == 0:
                continue
            if last != 0 and s != last:
                idx.append(i - 1)      # x[i] is the turning value, series row i - 1
            last = s
        return idx

    def row_of_step(self, s):
        if s < 0:
            s = int(self.steps[-1]) + 1 + s
        hits = np.nonzero(self.steps == s)[0]
        return int(hits[0]) if hits.size else None

    def default_rows(self):
        tp = self.turning_points()
        if len(tp) >= 2:
            rows = [tp[0], (tp[0] + tp[1]) // 2, tp[1], self.n - 1]
        elif len(tp) == 1:
            rows = [tp[0] // 2, tp[0], (tp[0] + self.n - 1) // 2, self.n - 1]
        else:
            rows = [int(round(v)) - 1 for v in np.linspace(self.n / 4.0, self.n, 4)]
        out = []
        for r in rows:
            r = min(max(r, 0), self.n - 1)
            if r not in out:
                out.append(r)
        return out

    def step_label(self, row):
        M = self.series["M"][row]
        tw = self.series["twist"][row] * 1e3
        if abs(M) < 1e-9 * max(np.max(np.abs(self.series["M"])), 1e-300):
            M = 0.0
        if abs(tw) < 1e-9 * max(np.max(np.abs(self.series["twist"])) * 1e3, 1e-300):
            tw = 0.0
        return f"step {self.steps[row]}: M = {M:.3g} N·m, twist = {tw:.3g} mrad"


# ---------------------------------------------------------------------------------------------------
# Figure helpers
# ---------------------------------------------------------------------------------------------------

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
    if run.contact is not None:
        c0 = (run.x0 * 1e3, run.y0 * 1e3)
        ax.add_patch(Circle(c0, run.contact.a * 1e3, fill=False, color="0.35", lw=0.8, ls=":"))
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


# ---------------------------------------------------------------------------------------------------
# The plots
# ---------------------------------------------------------------------------------------------------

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
    if run.reference is not None:
        ctrl = run.control_values()
        fine = np.concatenate([[0.0], ctrl])
        sub = 8
        t = np.linspace(0, 1, sub, endpoint=False)
        fine = np.concatenate([(fine[:-1, None] + (fine[1:] - fine[:-1])[:, None] * t).ravel(), fine[-1:]])
        ref = Reference(run.contact, run.control, fine)
        resp = ref.response()
        if run.control == "moment":
            rx, ry = resp * 1e3, fine
        else:
            rx, ry = fine * 1e3, resp
        ok = np.isfinite(rx) & np.isfinite(ry)
        ax.plot(rx[ok], ry[ok], label=ref.label, **REF_STYLE)
        at_steps = run.reference.response()
        last = at_steps[-1]
        key, unit, scale = ("twist", "mrad", 1e3) if run.control == "moment" else ("M", "N·m", 1.0)
        big = np.max(np.abs(at_steps[np.isfinite(at_steps)])) if np.isfinite(at_steps).any() else 0.0
        if np.isfinite(last) and big > 0:
            diff = (s[key][-1] - last) / (abs(last) if abs(last) > 0.5 * big else big) * 100
            text.append(f"final {key} {s[key][-1] * scale:.4g} {unit}, {ref.label} {last * scale:.4g} {unit} "
                        f"({diff:+.2f} %{'' if abs(last) > 0.5 * big else ' of the largest ' + key})")
    Mmax, what = ((run.contact.M_max, "gross slip $M_{max}$ (closed form)") if run.contact is not None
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
    vals = vals[np.isfinite(vals)]
    if run.contact is not None:
        extent = run.contact.a
    elif run.grid:
        extent = float(np.max(np.hypot(run.grid["x"], run.grid["y"])))
    else:
        extent = 1e-3
    floor = 0.05 * extent * 1e3
    if vals.size:
        centre = float(np.median(vals))
        q1, q99 = np.percentile(vals, [1, 99]) if vals.size > 10 else (vals.min(), vals.max())
        spread = q99 - q1
        lo, hi = min(q1 - 0.1 * spread, centre - floor), max(q99 + 0.1 * spread, centre + floor)
        ax.set_ylim(lo, hi)
        out = int(np.sum((vals < lo) | (vals > hi)))
    else:
        out = 0
    if run.contact is not None:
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


def plot_slip_order(run, outdir):
    if not run.has_fields("state"):
        return note(f"{run.stem}: no state field, slip_order skipped")
    st = run.fields["state"]
    slipped = st.any(axis=0)
    first = np.where(slipped, np.argmax(st == 1, axis=0), -1)
    aspect = map_aspect(run)
    fig, ax = plt.subplots(figsize=(6.4, min(max(4.4 * aspect, 2.2), 7.0) + 1.3))
    steps = run.steps
    vals = first[slipped]
    if vals.size:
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
    if (~slipped).any():
        ax.add_collection(PolyCollection(squares(run, ~slipped), facecolors=NEVER_COLOUR, edgecolors="white",
                                         linewidths=0.2))
    handles = map_axes(ax, run)
    handles = [Patch(color=NEVER_COLOUR, label="never slipped")] + handles
    # where the closed form has the stick edge at a few steps of the first loading
    if run.reference is not None:
        tp = run.turning_points()
        end = tp[0] if tp else run.n - 1
        marks = sorted(set(int(round(v)) for v in np.linspace(0, end, 5)[1:]))
        cs = run.reference.stick_radius()
        for k, r in enumerate(marks):
            if cs[r] > 0:
                ax.add_patch(Circle((run.x0 * 1e3, run.y0 * 1e3), cs[r] * 1e3, fill=False, **REF_STYLE))
                ang = np.deg2rad(20 + 22 * k)
                ax.text(run.x0 * 1e3 + cs[r] * 1e3 * np.cos(ang), run.y0 * 1e3 + cs[r] * 1e3 * np.sin(ang),
                        str(steps[r]), fontsize=7, ha="center", va="center",
                        bbox=dict(facecolor="white", edgecolor="none", pad=0.5, alpha=0.8))
        handles.append(Line2D([], [], label="Lubkin stick radius at the labelled step", **REF_STYLE))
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
    if run.contact is None:
        return note(f"{run.stem}: not a single circular contact, traction_radius skipped")
    row = run.n - 1
    a = run.contact.a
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
    rr = np.linspace(0, a, 600)
    ref = run.reference.traction(row, rr) * 1e-6
    ax.plot(rr / a, ref, label=run.reference.label, **REF_STYLE)
    fp = run.contact.f * run.contact.pressure(rr) * 1e-6
    ax.plot(rr / a, fp, color="0.5", lw=0.7, ls=":", label="± f p(r)" if (np.min(tth) < -0.05 * np.max(np.abs(tth)) or np.min(ref) < 0) else "f p(r)")
    if np.min(tth) < -0.05 * np.max(np.abs(tth)) or np.min(ref) < 0:
        ax.plot(rr / a, -fp, color="0.5", lw=0.7, ls=":")
    ax.set_xlim(0, max(1.05, (r.max() / a) * 1.02))
    ax.set_xlabel("r / a")
    ax.set_ylabel("traction (MPa)")
    ax.axhline(0, color="0.85", lw=0.6, zorder=0)
    ax.legend(fontsize=7.5, loc="best")
    suptitle(fig, run, "circumferential traction against radius at the last step\n" + run.step_label(row))
    return save(fig, run, "traction_radius", outdir)


def cycles(run):
    """(start row, end row) from one positive peak of the control variable to the next."""
    x = run.control_values()
    tp = run.turning_points()
    peaks = [i for i in tp if x[i] > 0 and (i + 1 >= run.n or x[i + 1] < x[i])]
    # a history that ends rising at (about) the previous peak completes its last cycle there
    if peaks and run.n >= 2 and x[-1] > x[-2] and x[-1] >= 0.98 * x[peaks[-1]] and peaks[-1] != run.n - 1:
        peaks.append(run.n - 1)
    return list(zip(peaks[:-1], peaks[1:]))


def plot_dissipation(run, outdir):
    s = run.series
    if "dissipation" not in s:
        return note(f"{run.stem}: no dissipation series, dissipation skipped")
    cyc = cycles(run)
    if not cyc:
        return note(f"{run.stem}: no complete cycle (positive peak to positive peak), dissipation skipped")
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
    amp, W, loop, closed = map(np.asarray, (amp, W, loop, closed))
    fig, ax = plt.subplots(figsize=FIGSIZE)
    if closed.any():
        ax.plot(amp[closed], W[closed], "o", color="tab:blue", ms=6, label="dissipation per closed ±M* cycle")
        ax.plot(amp[closed], loop[closed], "D", mfc="none", color="tab:red", ms=8, label="loop area ∮ M d(twist)")
    if (~closed).any():
        ax.plot(amp[~closed], W[~closed], "o", mfc="none", color="0.5", ms=5,
                label="dissipation, other peak-to-peak cycles")
    groups = []                        # cycles that fall on the same point share one label
    for k in range(len(cyc)):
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
    positive = W > 0
    logscale = positive.any() and amp[positive].max() > 1.5 * amp[positive].min()
    text = []
    top = 1.15 * amp.max()
    if run.contact is not None:
        top = min(0.995 * run.contact.M_max, top)
        rho = np.concatenate([1.0 - np.geomspace(1e-6, 0.5, 200), np.linspace(0.5, 0.0, 200)[1:]])
        Ms, Wc = run.contact.cycle_dissipation(rho)
        keep = Ms <= top
        ax.plot(Ms[keep], Wc[keep], label="closed form", **REF_STYLE)
        if closed.any():
            parts = []
            for A_ in np.unique(np.round(amp[closed], 12)):
                sel = closed & np.isclose(amp, A_, rtol=1e-6)
                exact = run.contact.cycle_dissipation(np.atleast_1d(run.contact.rho_of_moment(A_)))[1][0]
                ratio = W[sel].mean() / exact - 1
                parts.append(f"{A_:.3g} N·m: {ratio * 100:+.1f} %")
            if len(parts) > 4:
                r = [float(p.split(":")[1].strip(" %")) for p in parts]
                parts = [f"{min(r):+.1f} % to {max(r):+.1f} %"]
            text.append("closed cycles against the closed form: " + ", ".join(parts))
    if logscale:
        ax.set_xscale("log")
        ax.set_yscale("log")
        plain = FuncFormatter(lambda v, _: f"{v:g}")
        ax.xaxis.set_major_formatter(plain)
        ax.xaxis.set_minor_formatter(FuncFormatter(lambda v, _: f"{v:g}" if f"{v:g}"[-1] in "25" else ""))
        lo = amp[positive].min() / 1.3
        ax.set_xlim(lo, top * 1.05)
        ymin = W[positive].min() / 3
        ax.set_ylim(ymin, max(W.max(), loop.max()) * 3)
    else:
        ax.set_xlim(0, top * 1.02)
        ref_max = Wc[keep].max() if run.contact is not None else 0.0
        ax.set_ylim(0, 1.15 * max(W.max(), loop.max(), ref_max))
    ax.set_xlabel("amplitude M* = half peak-to-peak of M (N·m)")
    ax.set_ylabel("energy per cycle (J)")
    ax.legend(fontsize=8, loc="upper left")
    if text:
        ax.set_title("\n".join(textwrap.wrap("; ".join(text), 80)), fontsize=8)
    suptitle(fig, run, "dissipation per cycle (positive peak to positive peak of the "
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
        ax.plot(steps, (c / run.contact.a) ** 2, label=f"{run.reference.label} (c/a)²", **REF_STYLE)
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


def plot_run(path, steps, outdir):
    run = Run(path)
    if run.n == 0:
        note(f"{path}: no recorded steps")
        return []
    outdir = outdir or os.path.dirname(os.path.abspath(path))
    os.makedirs(outdir, exist_ok=True)
    if steps:
        rows = []
        for st in steps:
            r = run.row_of_step(st)
            if r is None:
                note(f"{run.stem}: step {st} not recorded, ignored")
            elif r not in rows:
                rows.append(r)
        if not rows:
            rows = run.default_rows()
    else:
        rows = run.default_rows()
    written = [plot_moment_twist(run, outdir), plot_centre(run, outdir)]
    if not run.rings:
        written += [plot_stickslip(run, rows, outdir), plot_slip_order(run, outdir), plot_traction(run, rows, outdir),
                    plot_traction_direction(run, rows, outdir)]
    elif run.fields:
        note(f"{run.stem}: rings, no stick/slip or traction maps (traction_radius draws the rings' fields)")
    written += [plot_traction_radius(run, outdir), plot_dissipation(run, outdir), plot_stick_fraction(run, outdir)]
    return [w for w in written if w]


# ---------------------------------------------------------------------------------------------------
# Convergence study
# ---------------------------------------------------------------------------------------------------

def plot_study(path, outdir):
    with open(path, newline="") as fh:
        rows = list(csv.DictReader(fh))
    need = ("solver", "wall_time", "twist_error_final")
    if not rows or any(k not in rows[0] for k in need):
        note(f"{path}: needs the columns {', '.join(need)}")
        return None
    by = {}
    for r in rows:
        t, e = _num(r["wall_time"]), _num(r["twist_error_final"])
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
    ax.set_ylabel("|relative twist error| at the last step")
    ax.grid(True, which="both", color="0.9", lw=0.5)
    ax.legend(fontsize=8, title="solver", title_fontsize=8)
    labels = "grid n; axisym: rings" if "axisym" in by else "grid n"
    ax.set_title(f"error against wall time (labels: {labels})", fontsize=10)
    stem = os.path.splitext(os.path.basename(path))[0]
    outdir = outdir or os.path.dirname(os.path.abspath(path))
    os.makedirs(outdir, exist_ok=True)
    out = os.path.join(outdir, f"{stem}_error_vs_time.png")
    fig.tight_layout()
    fig.savefig(out, dpi=DPI)
    plt.close(fig)
    print(out)
    return out


def parse_steps(text):
    try:
        return [int(v) for v in text.replace(" ", "").split(",") if v]
    except ValueError:
        raise argparse.ArgumentTypeError(f"--steps takes comma-separated integers, not {text!r}")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 epilog="\n\n".join(__doc__.split("\n\n")[1:]),
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="*", metavar="RUN.h5", help="output file(s) of torslip run")
    ap.add_argument("--steps", type=parse_steps, default=None, metavar="i,j,k",
                    help="step indices for the maps (negative: from the end)")
    ap.add_argument("--out", default=None, metavar="DIR", help="directory for the PNGs (default: beside the input)")
    ap.add_argument("--study", default=None, metavar="FILE.csv", help="plot a convergence study instead")
    args = ap.parse_args(argv)
    if not args.runs and not args.study:
        ap.error("give RUN.h5 or --study FILE.csv")
    status = 0
    if args.study:
        if plot_study(args.study, args.out) is None:
            status = 1
    for path in args.runs:
        try:
            if not plot_run(path, args.steps, args.out):
                status = 1
        except (OSError, KeyError) as exc:
            note(f"{path}: {exc}")
            status = 1
    return status


if __name__ == "__main__":
    sys.exit(main())
