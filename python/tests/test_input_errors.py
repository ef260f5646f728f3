"""InputError for the bad inputs of the program's own tests (tests/test_config_errors.cpp,
tests/test_bad_input.cpp): the same file, line, column, key and message as `torslip run`."""

import subprocess

import pytest
import torslip
from conftest import ROOT, program, small_sphere_scene

GOOD = (ROOT / "tests/fixtures/config_every_key.yaml").read_text()

# (text replaced, its replacement, line, column, key), as tests/test_config_errors.cpp has them.
CASES = [
    ("friction: 0.1", "frction: 0.1", 5, 1, "frction"),
    ("E: 207.0e9", "E: -207.0e9", 3, 9, "bodies[0].E"),
    ("grid: {n: 20}\n", "", 1, 1, "grid"),
    ("P: 9600.0", "P: heavy", 7, 35, "contact.hertz.P"),
    ('R1: 0.025', 'R1: "0.025"', 7, 15, "contact.hertz.R1"),
    ("nu: 0.28", "nu: 0.6", 4, 21, "bodies[1].nu"),
    ("- ramp:", "- rmp:", 12, 7, "history.segments[0].rmp"),
    ("measured.csv", "absent.csv", 16, 20, "history.segments[4].file.path"),
    ("steps: 30", "steps: 2.5", 12, 30, "history.segments[0].ramp.steps"),
    ("method: auto", "method: paper_lp", 17, 18, "solver.method"),
    ("control: moment", "control: torque", 10, 12, "history.control"),
]


@pytest.fixture
def folder(tmp):
    (tmp / "histories").mkdir()
    # The history file the scene reads, as tests/config_fixture.hpp writes it.
    (tmp / "histories/measured.csv").write_text("# measured moment\n\n0.05\n  -0.02\n1.5e-1\n")
    return tmp


@pytest.mark.parametrize("old,new,line,column,key", CASES)
def test_a_bad_file_names_its_place_as_the_program_does(folder, old, new, line, column, key):
    assert old in GOOD
    path = folder / "scene.yaml"
    path.write_text(GOOD.replace(old, new, 1))
    with pytest.raises(torslip.InputError) as caught:
        torslip.load_scene(path)
    e = caught.value
    assert (e.file, e.line, e.column, e.key) == (str(path), line, column, key)
    assert str(e).startswith(f"{path}:{line}:{column}:") and f"key '{key}'" in str(e)
    ran = subprocess.run([program(), "run", str(path), "--quiet"], capture_output=True, text=True, cwd=folder)
    assert ran.returncode == 1 and ran.stderr.strip() == f"torslip: {e}"


def test_a_bad_text_names_its_place(folder):
    text = GOOD.replace("P: 9600.0", "P: heavy")
    with pytest.raises(torslip.InputError) as caught:
        torslip.load_scene(text, name="mine.yaml")
    assert (caught.value.file, caught.value.line, caught.value.column) == ("mine.yaml", 7, 35)


def test_a_bad_dict_names_its_key():
    scene = small_sphere_scene()
    scene["contact"]["hertz"]["P"] = -5.0
    with pytest.raises(torslip.InputError) as caught:
        torslip.run(scene)
    assert caught.value.key == "contact.hertz.P" and "> 0" in str(caught.value)
    scene = small_sphere_scene()
    scene["bodies"][1]["G"] = 1.0
    with pytest.raises(torslip.InputError, match="bodies\\[1\\].G"):
        torslip.load_scene(scene)


def test_malformed_yaml_and_a_missing_file(folder):
    with pytest.raises(torslip.InputError, match="malformed YAML") as caught:
        torslip.load_scene(GOOD.replace("grid: {n: 20}", "grid: {n: 20"))
    assert caught.value.line > 0
    with pytest.raises(torslip.InputError, match="the scene file does not exist"):
        torslip.load_scene(folder / "nothere.yaml")


def test_overlapping_regions_are_refused_at_set_up():
    scene = {
        "bodies": [{"E": 207.0e9, "nu": 0.3}, "rigid"],
        "friction": 0.1,
        "contact": {"regions": [
            {"shape": "circle", "radius": 1.0e-3, "pressure": {"uniform": 1.0e8}},
            {"shape": "rectangle", "center": [1.5e-3, 0.0], "size": [2.0e-3, 1.0e-3], "pressure": {"uniform": 1.0e8}},
        ]},
        "grid": {"n": 16},
        "history": {"control": "moment", "segments": [{"ramp": {"to": 0.01, "steps": 2}}]},
    }
    with pytest.raises(torslip.InputError, match="overlap") as caught:
        torslip.Simulation(scene)
    assert caught.value.key == "contact.regions[1]"
