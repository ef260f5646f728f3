"""Multiaxial fatigue indices of stress histories given from Python (docs/PYTHON.md, "Fatigue").

The same C++ code as the program's `stress.fatigue`: Crossland, Dang Van, Findley and
Smith-Watson-Topper, each 1 on the fatigue limit (docs/THEORY.md, "Fatigue criteria").
"""

import numpy as np

from . import _core

CRITERIA = ("crossland", "dang_van", "findley", "swt", "ruiz")


def fatigue_index(sigma, criterion, sigma_w=None, tau_w=None):
    """The index of each stress history in `sigma`, an array of shape (..., steps, 6).

    The last axis holds the components xx, yy, zz, yz, xz, xy (Pa, tension positive), the one before
    it the steps of the cycle judged; the result has the leading shape (a float for one history).
    sigma_w and tau_w are the fully reversed tension and torsion fatigue limits, Pa (swt needs
    sigma_w only). Ruiz's parameter needs slip and traction: use ruiz_parameter.
    """
    if criterion not in CRITERIA:
        raise ValueError(f"fatigue criterion {criterion!r} is not one of {', '.join(CRITERIA)}")
    if criterion == "ruiz":
        raise ValueError("ruiz: Ruiz's parameter needs the surface traction and slip amplitude, "
                         "not a stress history: use torslip.ruiz_parameter")
    if sigma_w is None:
        raise ValueError(f"{criterion}: sigma_w (Pa) is needed")
    if tau_w is None and criterion != "swt":
        raise ValueError(f"{criterion}: tau_w (Pa) is needed")
    array = np.asarray(sigma, dtype=float)
    if array.ndim < 2 or array.shape[-1] != 6 or array.shape[-2] < 1:
        raise ValueError(f"sigma must have the shape (..., steps, 6), not {array.shape}")
    lead = array.shape[:-2]
    flat = np.ascontiguousarray(array.reshape((-1,) + array.shape[-2:]))
    index = _core.fatigue_index(flat, criterion, float(sigma_w), float(tau_w or 0.0)).reshape(lead)
    return float(index) if index.ndim == 0 else index


def critical_plane(sigma, criterion, sigma_w=None, tau_w=None, coarse_step=5.0, refine=True):
    """The critical plane of one stress history `sigma` (steps, 6) by "findley" or "swt".

    Returns a dict: index, normal (unit, either sign), shear_amplitude, normal_max and
    normal_amplitude on that plane (Pa), and planes (how many normals the search evaluated).
    coarse_step: the hemisphere grid's spacing in degrees; refine=False stops at the grid's best.
    """
    if criterion not in ("findley", "swt"):
        raise ValueError(f"critical_plane: the criterion must be findley or swt, not {criterion!r}")
    if sigma_w is None or (tau_w is None and criterion == "findley"):
        raise ValueError(f"{criterion}: sigma_w (and for findley tau_w), Pa, are needed")
    array = np.ascontiguousarray(np.asarray(sigma, dtype=float))
    return _core.critical_plane(array, criterion, float(sigma_w), float(tau_w or 0.0), float(coarse_step), bool(refine))


def ruiz_parameter(tangential_stress, traction, slip_amplitude, reference=1.0):
    """Ruiz's fretting damage parameter max(sigma_t, 0) * |q| * delta / reference at each point.

    tangential_stress: the largest tangential surface stress over the cycle (Pa); traction: the
    traction magnitude (Pa); slip_amplitude: the slip amplitude (m); arrays of one shape, the
    result of the same shape, in Pa^2 m divided by reference (Pa^2 m).
    """
    s, q, d = (np.asarray(a, dtype=float) for a in (tangential_stress, traction, slip_amplitude))
    if not (s.shape == q.shape == d.shape):
        raise ValueError(f"ruiz: the shapes differ: {s.shape}, {q.shape}, {d.shape}")
    out = _core.ruiz_parameter(s.ravel(), q.ravel(), d.ravel(), float(reference))
    return out.reshape(s.shape)
