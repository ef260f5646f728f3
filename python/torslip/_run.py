"""Running a scene: whole (run) or one step at a time (Simulation)."""

import os
import shutil
import sys
import tempfile
from dataclasses import dataclass, field

import numpy as np

from . import _core
from ._result import csv_header, read
from ._scene import load_scene


def _progress_line(done, total):
    sys.stderr.write(f"\r{done} of {total} steps done" + ("\n" if done == total else ""))
    sys.stderr.flush()


def run(scene, output=None, progress=None, csv=None):
    """Runs a scene (a path, YAML text, dict or Scene) through its whole history.

    output    None: no file is kept; a path: the HDF5 file is kept there; True: the files the
              scene's output.file and output.csv name (or outputs/<scene>.h5 and .csv), as
              ``torslip run`` writes them
    csv       a path for the CSV as well (with output a path or None)
    progress  None, True (a line on stderr) or a callable progress(done, total) called before
              each step and once at the end; an exception it raises stops the run there
    Returns a Result; a run that stops early (gross slip, a failed step) says so in its status.
    Ctrl-C (KeyboardInterrupt) stops the run between two steps; a kept file then holds every
    finished step and the status 'interrupted'. Raises InputError for a bad scene.
    """
    scene = load_scene(scene)
    on_step = _progress_line if progress is True else progress
    scratch = None
    if output is True:
        h5, csv_path = "", csv or ""
    else:
        scratch = tempfile.mkdtemp(prefix="torslip-")
        h5 = os.fspath(output) if output else os.path.join(scratch, "run.h5")
        csv_path = os.fspath(csv) if csv else os.path.join(scratch, "run.csv")
    for path in (h5 or _default_path(scene, "file", ".h5"), csv_path or _default_path(scene, "csv", ".csv")):
        os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)  # as scripts/run.sh makes outputs/
    try:
        ended = _core.run_scene(scene, h5, csv_path, on_step)
        h5, csv_path = h5 or _default_path(scene, "file", ".h5"), csv_path or _default_path(scene, "csv", ".csv")
        if on_step is not None:
            total = len(_core.targets(scene)[0])
            on_step(total if ended["status"] == "done" else _steps_in(csv_path), total)
        text = ended["log"] + ended["errors"]
        if not output:  # the temporary files are gone: the log does not name them
            text = "".join(line for line in text.splitlines(True) if not line.startswith("  wrote "))
        return read(h5, text, header=csv_header(csv_path), keep=bool(output))
    finally:
        if scratch:
            shutil.rmtree(scratch, ignore_errors=True)


def _default_path(scene, kind, ext):
    own = scene.output_file if kind == "file" else scene.output_csv
    if own:
        return own
    stem = os.path.splitext(os.path.basename(scene.path or "scene"))[0]
    return os.path.join("outputs", stem + ext)


def _steps_in(csv_path):
    with open(csv_path) as f:
        return max(sum(1 for _ in f) - 1, 0)


@dataclass
class StepReport:
    """One step driven by Simulation.step.

    status is 'done', 'gross_slip' (moment control: a target at or beyond the largest moment the
    contact carries) or 'solver_failed'; when it is not 'done' the state is left as it was and
    message says why, and the numbers are NaN.
    """

    status: str
    message: str
    target: float
    step: int = -1
    segment: int = 0
    M: float = float("nan")
    twist: float = float("nan")
    dx: float = float("nan")
    dy: float = float("nan")
    increment: dict = field(default_factory=dict)
    iterations: int = 0
    linear_iterations: int = 0
    substeps: int = 0
    residual: float = float("nan")
    dissipation: float = float("nan")
    wall_time: float = 0.0
    stick_fraction: float = float("nan")
    gross_slip: bool = False

    @property
    def ok(self):
        return self.status == "done"


class Simulation:
    """A scene set up to be driven one target at a time (a moment in N*m or a twist in rad, as the
    scene's history.control says) from the unloaded state; the scene's own history is ``targets``.

    The state after the last step: ``forces`` (elements x 2, N), ``traction`` (elements x 2, Pa),
    ``slip`` (bool per element: slipped in the last step), ``stick``, ``slip_increment``
    (elements x 2, m), ``M``, ``twist``, ``dx``, ``dy``; ``grid`` holds the elements' arrays.
    Every array is a copy.
    """

    def __init__(self, scene):
        self.scene = load_scene(scene)
        self._sim = _core.Simulation(self.scene)
        self.targets, self.segments = _core.targets(self.scene)
        self.grid = self._sim.grid
        # A square element's force is spread over its whole square, a ring's over its annulus.
        self._traction_area = self.grid["area"] if self._sim.rings else np.full(len(self.grid["x"]), self.grid["h"] ** 2)

    control = property(lambda self: self.scene.control)
    max_moment = property(lambda self: self._sim.max_moment, doc="largest moment the contact carries, N*m")
    solver = property(lambda self: self._sim.solver)
    warnings = property(lambda self: list(self._sim.warnings), doc="what is doubtful about the scene, as the program warns")
    forces = property(lambda self: self._sim.forces)
    slip_increment = property(lambda self: self._sim.slip_increment)
    slip = property(lambda self: self._sim.slip.astype(bool))
    stick = property(lambda self: ~self.slip)
    M = property(lambda self: self._sim.M)
    twist = property(lambda self: self._sim.motion["twist"])
    dx = property(lambda self: self._sim.motion["dx"])
    dy = property(lambda self: self._sim.motion["dy"])

    @property
    def traction(self):
        return self._sim.forces / self._traction_area[:, None]

    @property
    def stick_fraction(self):
        area = self.grid["area"]
        return float(area[~self.slip].sum() / area.sum())

    def step(self, target, segment=0):
        """Solves one step from the current state to ``target``; the GIL is released meanwhile."""
        d = self._sim.step(float(target), int(segment))
        report = StepReport(d["status"], d["message"], d["target"])
        if not report.ok:
            return report
        for key in ("step", "segment", "M", "iterations", "linear_iterations", "substeps", "residual"):
            setattr(report, key, d[key])
        report.dissipation, report.wall_time, report.increment = d["dissipation"], d["wall_time"], d["increment"]
        report.twist, report.dx, report.dy = (d["motion"][k] for k in ("twist", "dx", "dy"))
        slip = self.slip
        report.stick_fraction = float(self.grid["area"][~slip].sum() / self.grid["area"].sum())
        report.gross_slip = bool(slip.all())
        return report

    def reset(self):
        """Back to the unloaded state; the next step is step 0."""
        self._sim.reset()

    def __repr__(self):
        return f"<torslip.Simulation {self.scene.title or self.scene.path}: {len(self.grid['x'])} elements>"
