"""Parameter sweeps: one run per combination of values, each a task on a dask.distributed client."""

import hashlib
import itertools
import json
import math
import os
import sys
import time

import numpy as np

from ._scene import key_marks, load_scene, scene_dict, set_key, split_key, with_text_number_hint, yaml_text

# The summary of a run in the sweep's table, after the parameters.
SUMMARY = [
    "status", "steps", "M_final", "twist_final", "M_peak", "twist_peak", "stick_fraction_min",
    "dissipation", "gross_slip", "max_moment", "wall_time", "run_file", "error", "regime",
]

# The fretting regime's tolerance: a run whose stick zone shrank to at most this fraction of the
# contact area at some step is gross slip. A stick zone that small (a stick radius of 3.2 % of a
# circle's) is one or two of the innermost rings or elements, whether it is left at all depends
# on the discretisation (the innermost of 100 rings sticks where of 60 none does), and the loop
# it leaves is that of gross slip to the eye.
STICK_TOLERANCE = 1e-3


def regime(row):
    """'gross slip', 'partial slip', or '' for a run that did not finish, by STICK_TOLERANCE."""
    if row.get("status") not in ("done", "gross_slip"):
        return ""
    small = row.get("stick_fraction_min", math.nan) <= STICK_TOLERANCE
    return "gross slip" if row.get("gross_slip") or small else "partial slip"


def combinations(parameters, mode="product"):
    """The runs of a sweep: one dict of dotted key -> value per run, in order (the last key varies
    fastest in a product)."""
    keys = list(parameters)
    values = [list(parameters[k]) for k in keys]
    if mode == "product":
        return [dict(zip(keys, combo)) for combo in itertools.product(*values)]
    if mode == "zip":
        lengths = {len(v) for v in values}
        if len(lengths) > 1:
            raise ValueError(f"sweep mode zip: the parameters' lists differ in length ({sorted(lengths)})")
        return [dict(zip(keys, combo)) for combo in zip(*values)]
    raise ValueError(f"sweep mode {mode!r}: expected 'product' or 'zip'")


def run_key(base_text, overrides):
    """A name for one run that changes when the scene or its parameter values do."""
    blob = json.dumps({"scene": base_text, "parameters": overrides}, sort_keys=True, default=repr)
    return hashlib.sha1(blob.encode()).hexdigest()[:16]


def summarise(result):
    """The row of a sweep's table for one run's Result."""
    s = result.series
    steps = result.steps
    peak = lambda name: float(np.max(np.abs(s[name]))) if steps else math.nan  # noqa: E731
    last = lambda name: float(s[name][-1]) if steps else math.nan  # noqa: E731
    gross = result.status == "gross_slip" or bool(steps and "gross_slip" in s and s["gross_slip"].any())
    return {
        "status": result.status,
        "steps": steps,
        "M_final": last("M"),
        "twist_final": last("twist"),
        "M_peak": peak("M"),
        "twist_peak": peak("twist"),
        "stick_fraction_min": float(np.min(s["stick_fraction"])) if steps else math.nan,
        "dissipation": last("dissipation"),
        "gross_slip": gross,
        "max_moment": result.max_moment,
        "error": result.message,
    } | {"regime": ""}


def _with_overrides(base, overrides):
    scene = _copy(base)
    for key, value in overrides.items():
        set_key(scene, key, value)
    return scene


def run_one(base, overrides, name, base_dir, run_file=None, origin=None):
    """One run of a sweep (a task on a worker): the scene with its parameter values set, run, and
    summarised; a scene that cannot run is a row with its error instead, placed in the user's
    scene (``origin``: its file and the line and column of each key, see _origin)."""
    from . import _core
    from ._errors import InputError
    from ._run import run

    start = time.perf_counter()
    row = dict.fromkeys(SUMMARY[1:], math.nan)
    row.update(status="error", steps=0, gross_slip=False, run_file=run_file or "", error="")
    try:
        parsed = _core.parse_scene(yaml_text(_with_overrides(base, overrides)), name, base_dir)
        row.update(summarise(run(parsed, output=run_file)))
    except InputError as e:
        e = with_text_number_hint(e, _with_overrides(base, overrides))
        row["error"] = f"InputError: {placed(e, overrides, origin or (name, {}))}"
    except Exception as e:  # noqa: BLE001 - whatever stops one run is that run's row, not the sweep's end
        row["error"] = f"{type(e).__name__}: {e}"
    row["wall_time"] = time.perf_counter() - start
    row["regime"] = regime(row)
    return row


def _reason(error):
    """An InputError's text without its place (``file:line:column: key 'k': ``)."""
    text = error.message
    place = f"{error.file}:{error.line}:{error.column}: "
    if text.startswith(place):
        text = text[len(place) :]
    if error.key and text.startswith(f"key '{error.key}': "):
        text = text[len(f"key '{error.key}': ") :]
    return text


def _related(a, b):
    """Is dotted key a the key b or one inside it, or the other way round?"""
    return a == b or a.startswith(b + ".") or a.startswith(b + "[") or b.startswith(a + ".") or b.startswith(a + "[")


def placed(error, overrides, origin):
    """An InputError of a sweep run's scene (parsed from generated text, whose lines mean nothing
    to the user) told at the user's scene file, the key and the value the sweep gave it."""
    file, marks = origin
    key = error.key
    where = marks.get(key)
    at = f"{file}:{where[0]}:{where[1]}" if where else file
    given = [k for k in overrides if key and _related(key, k)]
    setting = f" (the sweep sets {given[0]} = {overrides[given[0]]!r})" if given else ""
    return f"{at}: key '{key}'{setting}: {_reason(error)}" if key else f"{at}{setting}: {_reason(error)}"


def _copy(base):
    import copy

    return copy.deepcopy(base)


def _finished(out, key):
    """The row a previous sweep into `out` kept for this run, or None."""
    if not out:
        return None
    path = os.path.join(out, key + ".json")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        row = json.load(f)
    if row.get("run_file") and not os.path.exists(row["run_file"]):
        return None
    return row


def _keep(out, key, row):
    tmp = os.path.join(out, key + ".json.tmp")
    with open(tmp, "w") as f:
        json.dump(row, f)
    os.replace(tmp, os.path.join(out, key + ".json"))  # atomic: a killed sweep leaves no half row


def _default_client():
    from distributed import Client, LocalCluster

    # One worker per core, each on one thread, its FFTs too (TORSLIP_THREADS): the cores are the
    # workers', not shared by each worker's transforms.
    cluster = LocalCluster(n_workers=os.cpu_count() or 1, threads_per_worker=1, processes=True, dashboard_address=None,
                           env={"TORSLIP_THREADS": "1"})
    return Client(cluster), cluster


def sweep(scene, parameters, client=None, out=None, mode="product", progress=None):
    """Runs the scene once per combination of parameter values and gathers one row per run.

    scene       a path, YAML text, dict or Scene
    parameters  dict: dotted key (``friction``, ``contact.hertz.P``,
                ``history.segments[0].cycle.amplitude``) -> list of values
    client      a dask.distributed Client; None starts a LocalCluster with one worker per core
                for this sweep
    out         a folder: one HDF5 file per run (<key>.h5) and its row (<key>.json), so that the
                same sweep given the same folder again runs only what is not finished
    mode        'product' (every combination) or 'zip' (the lists side by side)
    progress    None or a callable progress(done, total) called as rows come in
    Returns a pandas DataFrame: the parameters by their dotted names, then the columns of SUMMARY,
    one row per run in the order of the combinations. A scene that fails is a row whose status
    is 'error' and whose error column says why; a task lost with its workers is one with status
    'lost'.
    """
    import pandas as pd

    refuse_reimport()
    base, name, base_dir = _base_scene(scene)
    runs = combinations(parameters, mode)
    origin = _origin(scene, name)
    check_keys(base, parameters, runs, name, base_dir)
    base_text = yaml_text(base)
    keys = [run_key(base_text, r) for r in runs]
    if out:
        os.makedirs(out, exist_ok=True)
    rows = {i: _finished(out, k) for i, k in enumerate(keys)}
    todo = [i for i, row in rows.items() if row is None]
    if todo:
        rows.update(_compute(base, runs, keys, todo, (name, base_dir, origin), client, out, progress, len(runs)))
    table = [{**runs[i], **{c: rows[i].get(c) for c in SUMMARY}} for i in range(len(runs))]
    return pd.DataFrame(table, columns=list(parameters) + SUMMARY)


def check_parameters(scene, parameters, mode="product"):
    """What sweep checks before it runs anything: KeyError for a parameter that names nothing in
    the scene (check_keys), ValueError for a bad mode or zip of unequal lists."""
    base, name, base_dir = _base_scene(scene)
    check_keys(base, parameters, combinations(parameters, mode), name, base_dir)


def check_keys(base, parameters, runs, name, base_dir):
    """Raises KeyError, before anything runs, for a parameter that names nothing in the scene: a
    list index beyond its list, a map that is not there (set_key), or a key the reader does not
    know ('frictoin', 'contact.hertz.R'), found by reading each run's scene without running it."""
    from . import _core
    from ._errors import InputError

    for key in parameters:
        set_key(_copy(base), key, runs[0][key] if runs else None)
    for run in runs:
        try:
            _core.parse_scene(yaml_text(_with_overrides(base, run)), name, base_dir)
        except InputError as e:
            for key in run:
                last = split_key(key)[-1]
                if e.key == key and f"unknown key '{last}'" in e.message:
                    raise KeyError(f"sweep parameter {key!r} names nothing in the scene {name}: {_reason(e)}") from None


def refuse_reimport():
    """A script that calls sweep without the ``if __name__ == "__main__":`` guard is imported again
    by each LocalCluster worker process (multiprocessing's spawn and forkserver run the parent's
    script as __mp_main__ to start a child), which would start a sweep of its own there, and so on
    without end. Raised in that worker, the error stops the script's second run and says why."""
    import multiprocessing

    # While a child bootstraps, multiprocessing marks the process as inheriting (what its own
    # "bootstrapping phase" check reads) and runs the parent's script as a module __mp_main__ of its
    # own (elsewhere __mp_main__ is another name of __main__).
    rerun = sys.modules.get("__mp_main__", sys.modules.get("__main__")) is not sys.modules.get("__main__")
    if getattr(multiprocessing.current_process(), "_inheriting", False) or rerun:
        if os.environ.get(_PROBE):  # the parent's probe (_refuse_unguarded_script) asks
            with open(os.environ[_PROBE], "w") as f:
                f.write("re-imported")
        raise RuntimeError(REIMPORT)


_PROBE = "TORSLIP_SWEEP_PROBE"


def _probe_child():
    """The probe's target: nothing (a guarded script's child gets here and ends)."""


def _refuse_unguarded_script():
    """Before a LocalCluster is started for a sweep run from a script: one child process started as
    its workers would be, which imports the script as they would. If that child calls sweep (the
    script has no ``if __name__ == "__main__":`` guard), it says so through a file and the sweep
    raises here at once, where the workers, failing to start, would be restarted without end."""
    import multiprocessing
    import tempfile

    import dask

    main = sys.modules.get("__main__")
    method = dask.config.get("distributed.worker.multiprocessing-method", "spawn")
    if method == "fork" or not getattr(main, "__file__", None):
        return  # forked workers import nothing; an interactive session has no script to import
    with tempfile.TemporaryDirectory(prefix="torslip-probe-") as folder:
        flag = os.path.join(folder, "flag")
        previous = os.environ.get(_PROBE)
        os.environ[_PROBE] = flag  # the child inherits the environment at its start
        try:
            child = multiprocessing.get_context(method).Process(target=_probe_child, daemon=True)
            child.start()
            child.join()
        finally:
            if previous is None:
                os.environ.pop(_PROBE, None)
            else:
                os.environ[_PROBE] = previous
        if os.path.exists(flag):
            raise RuntimeError(REIMPORT)


REIMPORT = (
    "torslip.sweep was called while a worker process of a local Dask cluster imported the script that "
    "started the sweep: a script that calls torslip.sweep without a client must do it under "
    "'if __name__ == \"__main__\":' (the workers are new Python processes that import the script; "
    "without the guard each of them would start a sweep of its own). See docs/PYTHON.md, \"Sweeps\"."
)


def _origin(scene, name):
    """The user's scene file and the (line, column) of each of its dotted keys, for the messages of
    the runs; a dict or text has no lines of its own."""
    path = os.fspath(scene) if isinstance(scene, (str, os.PathLike)) else None
    if not path or not os.path.exists(path):
        return (name, {})
    with open(path) as f:
        return (name, key_marks(f.read()))


def _base_scene(scene):
    if isinstance(scene, dict):
        return scene_dict(scene), "<sweep>", os.getcwd()
    parsed = load_scene(scene)
    folder = os.path.dirname(os.path.abspath(parsed.path)) if os.path.exists(parsed.path) else os.getcwd()
    return scene_dict(parsed), parsed.path, folder


def _compute(base, runs, keys, todo, where, client, out, progress, total):
    name, base_dir, origin = where
    own = None
    if client is None:
        _refuse_unguarded_script()
        client, own = _default_client()
    try:
        futures = {}
        for i in todo:
            run_file = os.path.abspath(os.path.join(out, keys[i] + ".h5")) if out else None
            label = f"{name} (sweep run {i})"
            f = client.submit(run_one, base, runs[i], label, base_dir, run_file, origin, key=f"torslip-{keys[i]}-{i}",
                              pure=False)
            futures[f] = i
        return _gather(futures, keys, out, progress, total - len(todo), total)
    finally:
        if own is not None:
            client.close()
            own.close()


def _gather(futures, keys, out, progress, done, total):
    from distributed import as_completed

    rows = {}
    for future in as_completed(list(futures)):
        i = futures[future]
        try:
            rows[i] = future.result()
        except Exception as e:  # the task's workers died (KilledWorker) or the task raised
            rows[i] = {"status": "lost", "steps": 0, "gross_slip": False, "error": f"{type(e).__name__}: {e}"}
        if out and rows[i]["status"] != "lost":
            _keep(out, keys[i], rows[i])
        done += 1
        if progress:
            progress(done, total)
    return rows
