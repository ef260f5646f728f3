"""torslip.sweep on dask.distributed: a LocalCluster, a scheduler and workers as processes of
their own, a worker killed half-way, and a sweep kept in a folder and run again."""

import os
import signal
import subprocess
import sys
import time

import pytest
import torslip
from conftest import ROOT, assert_close, small_sphere_scene
from torslip._scene import set_key
from torslip._sweep import SUMMARY, combinations, summarise

distributed = pytest.importorskip("distributed")

# Summary columns that are numbers of the physics (wall_time and run_file are not).
NUMBERS = ["steps", "M_final", "twist_final", "M_peak", "twist_peak", "stick_fraction_min", "dissipation", "max_moment"]


def sequential(scene, parameters, mode="product"):
    """The rows a sweep must give, each scene run here in turn."""
    rows = []
    for combo in combinations(parameters, mode):
        d = torslip._scene.scene_dict(scene)
        for key, value in combo.items():
            set_key(d, key, value)
        try:
            rows.append(summarise(torslip.run(d)))
        except torslip.InputError:
            rows.append({"status": "error"})
    return rows


def assert_table_equals(table, expected):
    assert len(table) == len(expected)
    for i, row in enumerate(expected):
        assert table["status"][i] == row["status"], table["error"][i]
        if row["status"] != "error":
            for c in NUMBERS:
                assert_close([table[c][i]], [row[c]], what=f"row {i} {c}")
            assert table["gross_slip"][i] == row["gross_slip"]


@pytest.fixture(scope="module")
def local_client():
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            yield client


# Four friction coefficients by four loads, one of them refused (P must be > 0).
GRID = {"friction": [0.1, 0.15, 0.2, 0.3], "contact.hertz.P": [3000.0, 9600.0, -1.0, 20000.0]}


def test_sixteen_scenes_on_two_local_workers_equal_the_sequential_runs(local_client):
    scene = small_sphere_scene()
    table = torslip.sweep(scene, GRID, client=local_client)
    assert list(table.columns) == list(GRID) + SUMMARY
    assert list(table["friction"]) == [f for f in GRID["friction"] for _ in GRID["contact.hertz.P"]]
    assert_table_equals(table, sequential(scene, GRID))
    refused = table[table["contact.hertz.P"] < 0]
    assert (refused["status"] == "error").all() and refused["error"].str.contains("contact.hertz.P").all()
    assert (table[table["contact.hertz.P"] > 0]["status"] == "done").all()


def test_zip_and_list_indices(local_client):
    parameters = {"history.segments[0].ramp.to": [0.02, 0.05, 0.08], "bodies[1].E": [100e9, 207e9, 300e9]}
    table = torslip.sweep(small_sphere_scene(), parameters, client=local_client, mode="zip")
    assert len(table) == 3
    assert_table_equals(table, sequential(small_sphere_scene(), parameters, "zip"))
    assert_close(table["M_final"], [0.02, 0.05, 0.08], rtol=1e-9)  # moment control meets each ramp's end
    with pytest.raises(KeyError, match="segments\\[3\\]"):
        torslip.sweep(small_sphere_scene(), {"history.segments[3].ramp.to": [1.0]}, client=local_client)


def test_a_sweep_kept_in_a_folder_runs_only_what_is_missing(local_client, tmp):
    parameters = {"friction": [0.1, 0.2], "grid.n": [8, 10]}
    first = torslip.sweep(small_sphere_scene(), parameters, client=local_client, out=tmp)
    files = sorted(p.name for p in tmp.glob("*.h5"))
    assert len(files) == 4 and all(os.path.exists(f) for f in first["run_file"])
    assert torslip.read(first["run_file"][0]).steps == 4
    # Everything finished: no cluster is needed, and the table comes back as it was.
    again = torslip.sweep(small_sphere_scene(), parameters, out=tmp)
    assert again.drop(columns="wall_time").equals(first.drop(columns="wall_time"))
    assert list(again["wall_time"]) == list(first["wall_time"])  # the kept rows, not new runs
    os.remove(os.path.join(tmp, os.path.basename(first["run_file"][2])))
    ran = []
    third = torslip.sweep(small_sphere_scene(), parameters, client=local_client, out=tmp, progress=lambda d, t: ran.append(d))
    assert ran == [4] and third["wall_time"][2] != first["wall_time"][2]
    assert_table_equals(third, sequential(small_sphere_scene(), parameters))


class ProcessCluster:
    """dask-scheduler and dask-worker processes on 127.0.0.1, started and stopped by the test."""

    def __init__(self, folder):
        self.file = str(folder / "scheduler.json")
        self.env = dict(os.environ, PYTHONPATH=os.pathsep.join(p for p in sys.path if p))
        self.procs = [self._start("dask-scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard", "--scheduler-file", self.file)]
        for _ in range(100):
            if os.path.exists(self.file):
                break
            time.sleep(0.1)
        self.workers = [self.start_worker() for _ in range(2)]
        self.client = distributed.Client(scheduler_file=self.file)
        self.client.wait_for_workers(2, timeout=60)

    def _start(self, *cmd):
        return subprocess.Popen([os.path.join(os.path.dirname(sys.executable), cmd[0]), *cmd[1:]], env=self.env,
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)

    def start_worker(self):
        p = self._start("dask-worker", "--scheduler-file", self.file, "--nthreads", "1", "--no-nanny", "--no-dashboard", "--host", "127.0.0.1")
        self.procs.append(p)
        return p

    def close(self):
        self.client.close()
        for p in reversed(self.procs):
            if p.poll() is None:
                p.terminate()
        for p in self.procs:
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()


@pytest.fixture(scope="module")
def processes(tmp_path_factory):
    cluster = ProcessCluster(tmp_path_factory.mktemp("dask"))
    yield cluster
    cluster.close()


def test_a_scheduler_and_two_worker_processes(processes):
    scene = small_sphere_scene()
    table = torslip.sweep(scene, GRID, client=processes.client)
    assert_table_equals(table, sequential(scene, GRID))
    assert len(processes.client.scheduler_info()["workers"]) == 2


def test_the_command_line_on_that_scheduler(processes, tmp):
    (tmp / "base.yaml").write_text(torslip._scene.yaml_text(small_sphere_scene()))
    (tmp / "s.yaml").write_text("scene: base.yaml\nparameters:\n  friction: [0.1, 0.2]\n  contact.hertz.P: [5000.0, 9600.0]\n"
                                f"table: {tmp / 't.csv'}\nplot: {{file: {tmp / 'map.png'}, x: friction, y: contact.hertz.P}}\n")
    address = processes.client.scheduler.address
    ran = subprocess.run([sys.executable, "-m", "torslip", "sweep", str(tmp / "s.yaml"), "--scheduler", address],
                         capture_output=True, text=True, env=processes.env)
    assert ran.returncode == 0, ran.stderr
    assert "4 runs" in ran.stdout and (tmp / "map.png").stat().st_size > 0
    import pandas as pd

    table = pd.read_csv(tmp / "t.csv")
    assert_table_equals(table, sequential(small_sphere_scene(), {"friction": [0.1, 0.2], "contact.hertz.P": [5000.0, 9600.0]}))


def test_a_worker_killed_during_the_sweep_loses_no_result(processes):
    # A third worker joins, is killed while it holds tasks, and the scheduler runs them elsewhere.
    before = set(processes.client.scheduler_info()["workers"])
    victim = processes.start_worker()
    processes.client.wait_for_workers(3, timeout=60)
    (address,) = set(processes.client.scheduler_info()["workers"]) - before
    scene = small_sphere_scene(steps=30, n=16)
    parameters = {"friction": [0.1, 0.12, 0.14, 0.16], "contact.hertz.P": [4000.0, 6000.0, 9600.0]}
    held = []

    def kill_once(done, total):
        if not held:
            held.append(len(processes.client.processing()[address]))
            os.kill(victim.pid, signal.SIGKILL)

    table = torslip.sweep(scene, parameters, client=processes.client, progress=kill_once)
    victim.wait(timeout=10)
    assert held[0] >= 1  # it was working on a task when it died
    assert (table["status"] == "done").all()
    assert_table_equals(table, sequential(scene, parameters))
