"""torslip.fatigue_index, critical_plane and ruiz_parameter: the C++ criteria on stress histories
given as numpy arrays (..., steps, 6), the components xx, yy, zz, yz, xz, xy."""

import numpy as np
import pytest

import torslip

SIGMA_W, TAU_W = 4.0e8, 2.6e8
STEPS = 64
T = 2.0 * np.pi * np.arange(STEPS) / STEPS


def sinusoid(component, amplitude, phase=0.0):
    sigma = np.zeros((STEPS, 6))
    sigma[:, component] = amplitude * np.sin(T + phase)
    return sigma


@pytest.mark.parametrize("criterion", ["crossland", "dang_van", "findley", "swt"])
def test_one_at_the_tension_limit_and_scaled_by_the_load(criterion):
    assert torslip.fatigue_index(sinusoid(0, SIGMA_W), criterion, sigma_w=SIGMA_W, tau_w=TAU_W) == pytest.approx(1.0, abs=1e-8)
    assert torslip.fatigue_index(sinusoid(2, 0.5 * SIGMA_W), criterion, sigma_w=SIGMA_W, tau_w=TAU_W) == pytest.approx(0.5, abs=1e-8)


@pytest.mark.parametrize("criterion", ["crossland", "dang_van", "findley"])
def test_one_at_the_torsion_limit(criterion):
    assert torslip.fatigue_index(sinusoid(5, TAU_W), criterion, sigma_w=SIGMA_W, tau_w=TAU_W) == pytest.approx(1.0, abs=1e-8)


def test_swt_in_torsion_is_tau_over_sigma_w():
    # SWT is a criterion of sigma_w alone: in torsion the principal stress is tau on the 45-degree plane.
    assert torslip.fatigue_index(sinusoid(5, TAU_W), "swt", sigma_w=SIGMA_W) == pytest.approx(TAU_W / SIGMA_W, abs=1e-8)


def test_leading_shape_is_kept_and_each_history_judged_alone():
    amplitudes = np.array([[1.0, 2.0, 3.0], [0.5, 1.5, 2.5]]) * 1e8
    sigma = amplitudes[..., None, None] * sinusoid(0, 1.0)  # (2, 3, steps, 6)
    index = torslip.fatigue_index(sigma, "crossland", sigma_w=SIGMA_W, tau_w=TAU_W)
    assert index.shape == (2, 3)
    np.testing.assert_allclose(index, amplitudes / SIGMA_W, rtol=1e-9)
    assert isinstance(torslip.fatigue_index(sigma[0, 0], "crossland", sigma_w=SIGMA_W, tau_w=TAU_W), float)


def test_out_of_phase_tension_torsion_uses_the_circumscribed_circle():
    # sigma_xx = s sin, sigma_xy = t cos: an ellipse of semi-axes s/sqrt(3), t in the deviatoric space.
    s, t = 3.0e8, 2.5e8
    sigma = sinusoid(0, s) + sinusoid(5, t, 0.5 * np.pi)
    alpha = 3.0 * TAU_W / SIGMA_W - np.sqrt(3.0)
    expected = (max(s / np.sqrt(3.0), t) + alpha * s / 3.0) / TAU_W
    assert torslip.fatigue_index(sigma, "crossland", sigma_w=SIGMA_W, tau_w=TAU_W) == pytest.approx(expected, rel=1e-9)


def test_critical_plane_of_a_uniaxial_history():
    k = (2 * TAU_W - SIGMA_W) / (2 * np.sqrt(TAU_W * (SIGMA_W - TAU_W)))
    plane = torslip.critical_plane(sinusoid(0, 3.0e8), "findley", sigma_w=SIGMA_W, tau_w=TAU_W)
    assert np.arccos(abs(plane["normal"][0])) == pytest.approx(0.5 * np.arctan(1 / k), abs=1e-4)
    assert plane["index"] == pytest.approx(0.75, abs=1e-8)
    assert plane["planes"] > 0


def test_ruiz_parameter():
    kappa = torslip.ruiz_parameter([3e8, -1e8], [1e8, 1e8], [2e-6, 2e-6], reference=1e10)
    np.testing.assert_allclose(kappa, [3e8 * 1e8 * 2e-6 / 1e10, 0.0])


def test_bad_input_is_refused_with_the_reason():
    sigma = sinusoid(0, 1e8)
    with pytest.raises(ValueError, match="not one of crossland, dang_van, findley, swt, ruiz"):
        torslip.fatigue_index(sigma, "crosland", sigma_w=SIGMA_W, tau_w=TAU_W)
    with pytest.raises(ValueError, match="ruiz_parameter"):
        torslip.fatigue_index(sigma, "ruiz", sigma_w=SIGMA_W, tau_w=TAU_W)
    with pytest.raises(ValueError, match=r"\(\.\.\., steps, 6\)"):
        torslip.fatigue_index(np.zeros((4, 5)), "crossland", sigma_w=SIGMA_W, tau_w=TAU_W)
    with pytest.raises(ValueError, match="tau_w"):
        torslip.fatigue_index(sigma, "findley", sigma_w=SIGMA_W)
    with pytest.raises(ValueError, match="0.5 < tau_w/sigma_w < 1"):
        torslip.fatigue_index(sigma, "findley", sigma_w=SIGMA_W, tau_w=1.9e8)
    with pytest.raises(ValueError, match="differ"):
        torslip.ruiz_parameter([1.0], [1.0, 2.0], [1.0])


def smallest_ball_radius(points):
    """An independent smallest enclosing ball: min r^2 over (c, r^2) with |p - c|^2 <= r^2, by SciPy's SLSQP."""
    optimize = pytest.importorskip("scipy.optimize")
    scale = np.abs(points).max()
    p = points / scale
    start = np.append(p.mean(axis=0), ((p - p.mean(axis=0)) ** 2).sum(axis=1).max())
    cons = {"type": "ineq", "fun": lambda x: x[-1] - ((p - x[:-1]) ** 2).sum(axis=1)}
    res = optimize.minimize(lambda x: x[-1], start, constraints=[cons], method="SLSQP", options={"ftol": 1e-14, "maxiter": 500})
    assert res.success, res.message
    return np.sqrt(res.x[-1]) * scale


def random_histories(count=5, steps=24, seed=3):
    rng = np.random.default_rng(seed)
    t = 2 * np.pi * np.arange(steps) / steps
    amp, phase, mean = rng.uniform(0, 2e8, (count, 1, 6)), rng.uniform(0, 2 * np.pi, (count, 1, 6)), rng.uniform(-1e8, 1e8, (count, 1, 6))
    return mean + amp * np.sin(t[None, :, None] + phase)


def test_crossland_amplitude_matches_an_independent_smallest_ball():
    # Crossland's sqrt(J2) amplitude, recovered from its index, against SciPy's solve of the same ball.
    alpha = 3.0 * TAU_W / SIGMA_W - np.sqrt(3.0)
    for h in random_histories():
        path = np.column_stack([(2 * h[:, 0] - h[:, 1] - h[:, 2]) / (2 * np.sqrt(3)), (h[:, 1] - h[:, 2]) / 2, h[:, 3], h[:, 4], h[:, 5]])
        amplitude = torslip.fatigue_index(h, "crossland", sigma_w=SIGMA_W, tau_w=TAU_W) * TAU_W - alpha * h[:, :3].sum(axis=1).max() / 3
        assert amplitude == pytest.approx(smallest_ball_radius(path), rel=1e-6)


def test_findley_plane_stresses_match_an_independent_computation():
    # On the plane the search returns, numpy's traction and SciPy's shear circle give the same index.
    k = (2 * TAU_W - SIGMA_W) / (2 * np.sqrt(TAU_W * (SIGMA_W - TAU_W)))
    for h in random_histories():
        plane = torslip.critical_plane(h, "findley", sigma_w=SIGMA_W, tau_w=TAU_W)
        n = plane["normal"]
        tensors = np.array([[[s[0], s[5], s[4]], [s[5], s[1], s[3]], [s[4], s[3], s[2]]] for s in h])
        traction = tensors @ n
        normal = traction @ n
        shear = traction - normal[:, None] * n
        e1 = np.cross(n, np.eye(3)[np.argmin(abs(n))])
        e1 /= np.linalg.norm(e1)
        e2 = np.cross(n, e1)
        tau_a = smallest_ball_radius(np.column_stack([shear @ e1, shear @ e2]))
        expected = (tau_a + k * normal.max()) / (TAU_W * np.sqrt(1 + k * k))
        assert plane["index"] == pytest.approx(expected, rel=1e-6)
