"""What a sweep checks before it runs (its keys, a script without the main guard), where its error
rows point, the fretting regime's tolerance, and PyYAML's text numbers in a dict scene."""

import os
import subprocess
import sys

import pytest
import torslip
import yaml
from conftest import ROOT
from torslip._scene import scene_dict, set_key
from torslip._sweep import STICK_TOLERANCE, _base_scene, _origin, run_one, summarise


class NoCluster:
    """A client that fails the test if the sweep gets as far as submitting a run."""

    def submit(self, *args, **kwargs):
        raise AssertionError("a run was submitted")


SPHERES = str(ROOT / "tests/fixtures/spheres.yaml")


@pytest.mark.parametrize("key, hint", [("frictoin", "did you mean 'friction'"), ("contact.hertz.R", "did you mean 'R1'"),
                                       ("history.segments[3].ramp.to", "segments\\[3\\]")])
def test_a_key_that_names_nothing_raises_before_anything_runs(key, hint):
    with pytest.raises(KeyError, match=hint):
        torslip.sweep(SPHERES, {"friction": [0.1, 0.2], key: [1.0, 2.0]}, client=NoCluster())


def test_a_bad_value_is_a_row_placed_in_the_users_file(monkeypatch):
    # Not a KeyError: the key exists, its value is refused, and the row names the user's file, the
    # key's line and column there (line 6: "  hertz: {R1: 0.025, R2: 0.025, P: 9600.0}", P's value
    # at column 36) and the value the sweep gave it.
    monkeypatch.chdir(ROOT)
    base, name, folder = _base_scene("tests/fixtures/spheres.yaml")
    row = run_one(base, {"contact.hertz.P": -1.0}, f"{name} (sweep run 0)", folder, None,
                  _origin("tests/fixtures/spheres.yaml", name))
    assert row["status"] == "error"
    assert row["error"] == ("InputError: tests/fixtures/spheres.yaml:6:36: key 'contact.hertz.P' "
                            "(the sweep sets contact.hertz.P = -1.0): must be > 0, got -1.0")


def test_the_command_line_names_the_sweep_files_line(tmp):
    (tmp / "s.yaml").write_text(f"scene: {SPHERES}\nparameters:\n  friction: [0.1]\n  frictoin: [0.2]\n")
    ran = subprocess.run([sys.executable, "-m", "torslip", "sweep", str(tmp / "s.yaml")], capture_output=True, text=True)
    assert ran.returncode == 1
    assert ran.stderr.startswith(f"torslip: {tmp / 's.yaml'}:4:13: sweep parameter 'frictoin' names nothing"), ran.stderr


SCRIPT = """
import torslip
{guard}table = torslip.sweep({scene!r}, {{"friction": [0.1, 0.2]}})
{guard}print(list(table["status"]))
"""


def test_a_script_without_the_main_guard_is_refused_instead_of_hanging(tmp):
    # Each LocalCluster worker would import the script and start a sweep of its own (multiprocessing
    # spawn), the cluster restarting them without end; the sweep says why at once instead.
    (tmp / "unguarded.py").write_text(SCRIPT.format(guard="", scene=SPHERES))
    ran = subprocess.run([sys.executable, str(tmp / "unguarded.py")], capture_output=True, text=True, timeout=120,
                         env=dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path)))
    assert ran.returncode == 1
    assert ran.stderr.rstrip().splitlines()[-1].startswith("RuntimeError: torslip.sweep was called while a worker process")
    assert "if __name__ == \"__main__\":" in ran.stderr


def test_the_guarded_script_runs_on_its_own_cluster(tmp):
    guarded = SCRIPT.format(guard="    ", scene=SPHERES).replace("import torslip\n", "import torslip\nif __name__ == \"__main__\":\n")
    (tmp / "guarded.py").write_text(guarded)
    ran = subprocess.run([sys.executable, str(tmp / "guarded.py")], capture_output=True, text=True, timeout=300,
                         env=dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path)))
    assert ran.returncode == 0, ran.stderr
    assert ran.stdout.strip() == "['done', 'done']"


def test_the_regime_does_not_depend_on_whether_the_innermost_ring_sticks():
    # The fretting map's point at 2 kN and 18.7 mrad: 100 rings keep their innermost one in stick
    # (2.2e-4 of the area), 60 rings keep none. Every element slipping (gross_slip) tells them apart;
    # the regime, by its tolerance, does not.
    rows = {}
    for rings in (60, 100):
        d = scene_dict(ROOT / "configs/sweeps/fretting_base.yaml")
        set_key(d, "history.segments[0].cycle.amplitude", 0.0187)
        set_key(d, "contact.hertz.P", 2000.0)
        d["solver"]["rings"] = rings
        rows[rings] = summarise(torslip.run(d))
        rows[rings]["regime"] = torslip._sweep.regime(rows[rings])
    assert rows[60]["gross_slip"] and not rows[100]["gross_slip"]
    assert 0.0 < rows[100]["stick_fraction_min"] <= STICK_TOLERANCE
    assert rows[60]["regime"] == rows[100]["regime"] == "gross slip"
    assert torslip._sweep.regime({"status": "done", "gross_slip": False, "stick_fraction_min": 2 * STICK_TOLERANCE}) == "partial slip"


def test_pyyaml_text_numbers_are_named_in_the_message():
    # yaml.safe_load reads 207.0e9 (no sign after the e) as text; the reader refuses the text, and
    # the message says why and what reads the file as the program does.
    d = yaml.safe_load((ROOT / "tests/fixtures/spheres.yaml").read_text())
    assert d["bodies"][0]["E"] == "207.0e9"
    with pytest.raises(torslip.InputError) as raised:
        torslip.load_scene(d)
    e = raised.value
    assert e.key == "bodies[0].E" and "PyYAML" in str(e) and "torslip.load_scene(path)" in str(e)
    d["bodies"][0]["E"] = "stiff"  # text that is no number: the reader's message alone
    with pytest.raises(torslip.InputError) as plain:
        torslip.load_scene(d)
    assert "PyYAML" not in str(plain.value)


def test_the_docs_result_line_is_the_results_own():
    # docs/PYTHON.md shows repr(torslip.run("configs/lubkin_axisym.yaml")) with its number of series.
    text = (ROOT / "docs/PYTHON.md").read_text()
    shown = next(line.split("# ", 1)[1].strip() for line in text.splitlines() if line.startswith("r   ") and "torslip.Result" in line)
    assert shown == repr(torslip.run(ROOT / "configs/lubkin_axisym.yaml"))
