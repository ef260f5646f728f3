"""Simulation.step with every channel: a number is the torsion channel, a map names channels, the
channels a step does not name hold their values, and what the scene cannot solve is refused."""

import numpy as np
import pytest
import torslip
from conftest import ROOT, small_sphere_scene


def tangential_scene():
    """The sphere pair on the 2D grid with an Fx preload then a moment ramp (a dict)."""
    d = small_sphere_scene(n=12)
    d["solver"] = {"method": "cone"}
    d["history"]["segments"] = [{"ramp": {"to": {"Fx": 300.0}, "steps": 2}}, {"ramp": {"to": {"M": 0.1}, "steps": 2}}]
    return d


def test_targets_carry_every_channel():
    sim = torslip.Simulation(tangential_scene())
    assert sim.channels == ["M", "Fx", "Fy", "P"]
    assert [t["Fx"] for t in sim.targets] == [150.0, 300.0, 300.0, 300.0]
    assert [t["M"] for t in sim.targets] == [0.0, 0.0, 0.05, 0.1]
    assert {t["P"] for t in sim.targets} == {9600.0} and [t["segment"] for t in sim.targets] == [0, 0, 1, 1]


def test_a_number_is_the_torsion_channel_and_the_others_hold():
    by_map, by_number = torslip.Simulation(tangential_scene()), torslip.Simulation(tangential_scene())
    assert by_map.step({"Fx": 300.0}).ok and by_number.step({"Fx": 300.0}).ok
    a, b = by_map.step({"M": 0.05, "Fx": 300.0}), by_number.step(0.05)  # Fx held at 300 N
    for name in a.series:
        if name != "wall_time":
            assert a.series[name] == b.series[name], name
    # The preload's slip: the tangential force is carried and body 1 has moved along it.
    assert abs(b.Fx - 300.0) <= 1e-9 * 300.0 and b.dx > 0.0 and b.P == 9600.0
    assert b.target == {"M": 0.05, "Fx": 300.0, "Fy": 0.0, "P": 9600.0, "segment": 0}


def test_what_a_step_cannot_solve_is_refused():
    sim = torslip.Simulation(tangential_scene())
    with pytest.raises(KeyError, match="channels are M, Fx, Fy, P"):
        sim.step({"twist": 0.001})
    with pytest.raises(ValueError, match="does not change the normal load"):
        sim.step({"P": 5000.0})  # the history holds P: the grid and bounds are those of 9600 N
    rings = torslip.Simulation(ROOT / "configs/lubkin_axisym.yaml")
    with pytest.raises(ValueError, match="rings"):
        rings.step({"M": 0.1, "Fx": 10.0})
    assert rings.step(0.1).ok and rings.step(0.1).step == 1


def test_a_load_channel_steps_with_its_load():
    sim = torslip.Simulation(ROOT / "configs/torsion_varying_load.yaml")
    report = sim.step({"twist": 1.0e-4, "P": sim.targets[0]["P"]})
    assert report.ok and report.P == sim.targets[0]["P"]
    half = sim.step({"P": 0.5 * sim.targets[0]["P"]})
    assert half.ok and half.P == 0.5 * sim.targets[0]["P"] and half.contact_radius < report.contact_radius


def test_a_wear_scene_driven_by_hand_jumps_after_each_stepped_cycle():
    # The wear scene's cycle segment driven from the caller's own loop: after each period of
    # stepped_cycle steps the cycles reached grow by the jump, as the series' cycle and jump say.
    d = torslip._scene.scene_dict(ROOT / "configs/wear_torsion_partial_slip.yaml")
    d["grid"], d["wear"]["cycles"] = {"n": 16}, 40
    d.pop("output")
    sim = torslip.Simulation(d)
    assert sim.cycle_segment == 0 and sim.stepped_cycle == 12 and sim.cycles_total == 40
    period = sim.targets[: sim.stepped_cycle]
    reports = [sim.step(t) for t in period]
    assert [r.jump for r in reports] == [0] * 11 + [1] and sim.cycles == reports[-1].cycle == 1
    reports = [sim.step(t) for t in period]
    assert reports[-1].jump >= 1 and sim.cycles == 1 + reports[-1].jump == reports[-1].cycle


def test_reset_returns_a_wear_scene_to_its_set_up():
    # After reset() the same steps give the same series, bit for bit: the normal problem is the
    # set-up's again (not re-solved from the worn state within its tolerance) and the default depth
    # step is a fraction of the unworn approach (it was taken from the worn one: the first step's
    # moment moved by 9e-11 relative, the jumps after it more).
    d = torslip._scene.scene_dict(ROOT / "configs/wear_torsion_partial_slip.yaml")
    d["grid"], d["wear"]["cycles"] = {"n": 16}, 300
    d.pop("output")
    sim = torslip.Simulation(d)

    def series():
        rows = [sim.step(t).series for t in sim.history()]
        return np.array([[v for k, v in row.items() if k != "wall_time"] for row in rows], float)

    first = series()
    sim.reset()
    assert np.array_equal(series(), first, equal_nan=True) and len(first) > sim.stepped_cycle
