"""torslip.run, Simulation.step and read against the program's own files."""

import os
import signal
import threading
import time

import numpy as np
import pytest
import torslip
from conftest import ROOT, assert_close, read_csv, run_program

# A moment cycle with reversals on the 2D grid, the rings' path, and two regions loaded, unloaded
# past zero and reloaded.
CONFIGS = ["configs/deresiewicz.yaml", "configs/lubkin_axisym.yaml", "tests/fixtures/two_regions.yaml"]


@pytest.mark.parametrize("config", CONFIGS)
def test_run_gives_the_programs_series(config, tmp):
    # The same library solves both, so the series agree to rounding (17-digit CSV: exactly).
    assert run_program(config, tmp).returncode == 0
    expected = read_csv(tmp / "p.csv")
    result = torslip.run(ROOT / config)
    assert result.status == "done"
    assert list(result.series) == list(expected)  # the CSV's columns, in its order
    for name, values in expected.items():
        if name != "wall_time":  # a time, not a result
            assert_close(result.series[name], values, what=f"{config}: {name}")
    assert result.path is None  # no file asked for, none kept


def test_result_holds_grid_fields_and_reference(tmp):
    result = torslip.run(ROOT / "configs/deresiewicz.yaml", output=tmp / "r.h5")
    n = len(result.grid["x"])
    assert result.fields["traction"].shape == (result.steps, n, 2)
    assert result.fields["state"].shape == (result.steps, n)
    # Moment control: the closed form's M is each step's target, which the computed M meets to
    # the solver's tolerance (1e-10 of the moment scale, here below the largest moment).
    miss = np.abs(result.series["M"] - result.reference["M"])
    assert miss.max() <= 1e-9 * result.max_moment
    assert result.series["step"].dtype == np.int64
    frame = result.to_pandas()
    assert list(frame.columns) == list(result.series) and len(frame) == result.steps
    assert (tmp / "r.h5").exists() and result.path == str(tmp / "r.h5")


def test_result_holds_the_loading_stage_of_a_coupled_run(tmp):
    # goodman on a Hertz pressure: the loads j P / N, and a stick ratio below 1 that the closed form
    # puts at 0.733 for beta/f = 1.43 (docs/REFERENCE_DERIVATIONS.md, "Goodman's approximation"), to the
    # grid's element.
    scene = {
        "bodies": [{"E": 70.0e9, "nu": 0.3}, "rigid"], "friction": 0.2,
        "contact": {"hertz": {"R1": 0.01, "P": 100.0}}, "grid": {"n": 24},
        "solver": {"method": "cone", "coupling": "goodman", "loading_steps": 8},
        "history": {"control": "twist", "segments": [{"hold": {"steps": 1}}]},
    }
    result = torslip.run(scene)
    assert result.status == "done"
    assert np.allclose(result.loading["P"], 100.0 * np.arange(1, 9) / 8, rtol=1e-12)
    assert abs(result.loading["stick_ratio"][-1] - 0.733) < 2.0 / 24 + 1.0 / 24
    assert torslip.run(ROOT / "configs/deresiewicz.yaml").loading == {}


def test_read_gives_the_same_result_as_run(tmp):
    result = torslip.run(ROOT / "configs/lubkin_axisym.yaml", output=tmp / "r.h5")
    again = torslip.read(tmp / "r.h5")
    assert list(again.series) == list(result.series)
    for name in result.series:
        assert np.array_equal(again.series[name], result.series[name], equal_nan=True), name
    assert again.status == "done" and again.attributes["config"] == result.attributes["config"]
    assert np.array_equal(again.grid["r_inner"], result.grid["r_inner"])


def test_read_of_the_programs_file(tmp):
    assert run_program("configs/deresiewicz.yaml", tmp).returncode == 0
    result = torslip.read(tmp / "p.h5")
    for name, values in read_csv(tmp / "p.csv").items():
        assert_close(result.series[name], values, rtol=0.0, what=name)
    with pytest.raises(OSError, match="cannot open"):
        torslip.read(tmp / "absent.h5")


def test_simulation_step_reproduces_the_history(tmp):
    # Driven target by target from Python, the steps are those of the program's run.
    config = "configs/deresiewicz.yaml"
    assert run_program(config, tmp).returncode == 0
    expected = read_csv(tmp / "p.csv")
    sim = torslip.Simulation(ROOT / config)
    reports = [sim.step(t, s) for t, s in zip(sim.targets, sim.segments)]
    assert all(r.ok for r in reports)
    for name in ("M", "twist", "dx", "dy", "stick_fraction", "dissipation", "iterations", "residual"):
        assert_close([getattr(r, name) for r in reports], expected[name], what=name)
    # The state after the last step, consistent with its series: the moment of the forces.
    F, x, y = sim.forces, sim.grid["x"], sim.grid["y"]
    M = np.sum(x * F[:, 1] - y * F[:, 0])
    assert abs(M - reports[-1].M) <= 1e-9 * np.max(np.abs(expected["M"]))
    assert sim.slip.dtype == bool and sim.traction.shape == F.shape


def test_simulation_beyond_the_largest_moment_is_gross_slip():
    sim = torslip.Simulation(ROOT / "tests/fixtures/spheres.yaml")
    assert sim.step(0.5 * sim.max_moment).ok
    report = sim.step(1.01 * sim.max_moment)
    assert report.status == "gross_slip" and "beyond the largest moment" in report.message
    assert sim.step(0.6 * sim.max_moment).step == 1  # the failed step left the state as it was


def test_progress_and_an_interrupt_between_steps(tmp):
    calls = []

    def progress(done, total):
        calls.append(done)
        if done == 5:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        torslip.run(ROOT / "configs/deresiewicz.yaml", output=tmp / "r.h5", progress=progress)
    kept = torslip.read(tmp / "r.h5")
    assert calls == [0, 1, 2, 3, 4, 5]
    assert kept.status == "interrupted" and kept.steps == 5


def test_sigint_stops_a_run_between_steps(tmp):
    # As Ctrl-C does: the signal arrives while the solver holds no GIL, the run stops at the next
    # step boundary with its finished steps in the file.
    started = threading.Event()
    timer = threading.Thread(target=lambda: (started.wait(), os.kill(os.getpid(), signal.SIGINT)))
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        torslip.run(ROOT / "configs/deresiewicz.yaml", output=tmp / "r.h5", progress=lambda d, t: d == 3 and started.set())
    timer.join()
    kept = torslip.read(tmp / "r.h5")
    assert kept.status == "interrupted" and 3 <= kept.steps < 240


def test_a_step_releases_the_gil():
    # A Python thread keeps running while one long step is solved: with the GIL held it could
    # not run at all inside the call (the switch interval is 5 ms; the step, on some 51 000
    # elements, takes far longer: 24 ms on 12 800 elements was too close to the 30 ms asked).
    scene = torslip._scene.scene_dict(ROOT / "configs/deresiewicz.yaml")
    scene["grid"] = {"n": 256}
    sim = torslip.Simulation(scene)
    ticks, stop = [], threading.Event()

    def count():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    thread = threading.Thread(target=count)
    thread.start()
    start = time.perf_counter()
    report = sim.step(0.9 * sim.max_moment)
    end = time.perf_counter()
    stop.set()
    thread.join()
    assert report.ok and end - start > 0.03
    inside = [t for t in ticks if start + 0.01 < t < end - 0.005]
    assert len(inside) >= 5


def test_output_true_writes_the_scenes_own_files(tmp):
    scene = torslip._scene.scene_dict(ROOT / "tests/fixtures/spheres.yaml")
    scene["output"] = {"file": str(tmp / "new" / "a.h5"), "csv": str(tmp / "new" / "a.csv")}
    result = torslip.run(scene, output=True)
    assert result.path == str(tmp / "new" / "a.h5") and (tmp / "new" / "a.csv").exists()
    assert torslip.read(result.path).steps == result.steps == 2


def test_warnings_and_an_early_stop_as_the_program_says_them(tmp, monkeypatch):
    # A ball with its moduli in GPa, a jump into a cycle and a ramp past the largest moment
    # (tests/fixtures/ball_in_gpa.yaml): three warnings, then the run stops with gross slip.
    config = "tests/fixtures/ball_in_gpa.yaml"
    monkeypatch.chdir(ROOT)  # the messages name the file as given, here relative to the repository
    ran = run_program(config, tmp)
    printed = [line.removeprefix("torslip: warning: ") for line in ran.stderr.splitlines() if line.startswith("torslip: warning: ")]
    result = torslip.run(config)
    assert ran.returncode == 3 and len(printed) == 3
    assert result.warnings == printed
    assert torslip.Simulation(config).warnings == printed
    assert result.status == "gross_slip" and result.steps == 44 and "beyond the largest moment" in result.message


def test_progress_of_a_wear_run_counts_the_steps_it_solves():
    # A wear run steps its cycle segment's period again after each jump: the progress total is the
    # steps it takes (the run's estimate after each step), never fewer than those done, and the
    # last call is (steps, steps). It was the history's 12 targets, with done going on to 108.
    scene = torslip._scene.scene_dict(ROOT / "configs/wear_torsion_partial_slip.yaml")
    scene["grid"], scene["wear"]["cycles"] = {"n": 16}, 300
    scene.pop("output")
    calls = []
    result = torslip.run(scene, progress=lambda done, total: calls.append((done, total)))
    assert result.steps > 12 and calls[-1] == (result.steps, result.steps)
    assert all(done <= total for done, total in calls)
    assert [done for done, _ in calls] == list(range(result.steps + 1))
