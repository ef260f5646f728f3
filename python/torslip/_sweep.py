"""Parameter sweeps: one run per combination of values, each a task on a dask.distributed client."""

import hashlib
import itertools
import json
import math
import os
import time

import numpy as np

from ._scene import load_scene, scene_dict, set_key, yaml_text

# The summary of a run in the sweep's table, after the parameters.
SUMMARY = [
    "status", "steps", "M_final", "twist_final", "M_peak", "twist_peak", "stick_fraction_min",
    "dissipation", "gross_slip", "max_moment", "wall_time", "run_file", "error",
]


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
    }


def run_one(base, overrides, name, base_dir, run_file=None):
    """One run of a sweep (a task on a worker): the scene with its parameter values set, run, and
    summarised; a scene that cannot run is a row with its error instead."""
    from . import _core
    from ._run import run

    start = time.perf_counter()
    row = dict.fromkeys(SUMMARY[1:], math.nan)
    row.update(status="error", steps=0, gross_slip=False, run_file=run_file or "", error="")
    try:
        scene = _copy(base)
        for key, value in overrides.items():
            set_key(scene, key, value)
        parsed = _core.parse_scene(yaml_text(scene), name, base_dir)
        row.update(summarise(run(parsed, output=run_file)))
    except Exception as e:  # noqa: BLE001 - whatever stops one run is that run's row, not the sweep's end
        row["error"] = f"{type(e).__name__}: {e}"
    row["wall_time"] = time.perf_counter() - start
    return row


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

    base, name, base_dir = _base_scene(scene)
    runs = combinations(parameters, mode)
    for key in parameters:  # a key that names nothing in the scene is the caller's mistake
        set_key(_copy(base), key, runs[0][key] if runs else None)
    base_text = yaml_text(base)
    keys = [run_key(base_text, r) for r in runs]
    if out:
        os.makedirs(out, exist_ok=True)
    rows = {i: _finished(out, k) for i, k in enumerate(keys)}
    todo = [i for i, row in rows.items() if row is None]
    if todo:
        rows.update(_compute(base, runs, keys, todo, name, base_dir, client, out, progress, len(runs)))
    table = [{**runs[i], **{c: rows[i].get(c) for c in SUMMARY}} for i in range(len(runs))]
    return pd.DataFrame(table, columns=list(parameters) + SUMMARY)


def _base_scene(scene):
    if isinstance(scene, dict):
        return scene_dict(scene), "<sweep>", os.getcwd()
    parsed = load_scene(scene)
    folder = os.path.dirname(os.path.abspath(parsed.path)) if os.path.exists(parsed.path) else os.getcwd()
    return scene_dict(parsed), parsed.path, folder


def _compute(base, runs, keys, todo, name, base_dir, client, out, progress, total):
    own = None
    if client is None:
        client, own = _default_client()
    try:
        futures = {}
        for i in todo:
            run_file = os.path.abspath(os.path.join(out, keys[i] + ".h5")) if out else None
            label = f"{name} (sweep run {i})"
            f = client.submit(run_one, base, runs[i], label, base_dir, run_file, key=f"torslip-{keys[i]}-{i}", pure=False)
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
