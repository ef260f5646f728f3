#!/usr/bin/env python3
"""Sweep throughput: torslip.sweep on a local Dask cluster against `torslip run` once per scene.

    /usr/bin/python3 scripts/bench_sweep.py [-o TABLE.md] [--workers N]

Two sets of scenes: the fretting map's 48 runs (configs/sweeps/fretting_map.yaml: rings, a few
milliseconds of solving each, so the cost of a run's surroundings shows) and 16 runs of the
sphere pair on a 24-across grid with the cone solver (tenths of a second each). For each set, the
scenes per second of: the program run once per scene, one after the other and N at a time; the
module's run() in one process; sweep() on a LocalCluster of N workers (its start-up apart).
Every way writes each run's HDF5 and CSV files, as the program does.
"""

import argparse
import concurrent.futures
import os
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "build", "python"))

import torslip  # noqa: E402
from torslip._scene import scene_dict, set_key, yaml_text  # noqa: E402
from torslip._sweep import combinations  # noqa: E402

PROGRAM = os.path.join(ROOT, "build", "torslip")


def scene_sets():
    fretting = torslip._scene.yaml_dict(open(os.path.join(ROOT, "configs/sweeps/fretting_map.yaml")).read())
    grid = {"friction": [0.1, 0.12, 0.14, 0.16], "contact.hertz.P": [4000.0, 6000.0, 9600.0, 14000.0]}
    cone = scene_dict(os.path.join(ROOT, "configs/deresiewicz.yaml"))
    cone["history"]["segments"][0]["cycle"].update(amplitude=0.1, cycles=1, steps_per_cycle=40)
    cone["output"] = {"fields": []}
    cone["grid"] = {"n": 24}
    return [
        ("fretting map (rings)", scene_dict(os.path.join(ROOT, "configs/sweeps", fretting["scene"])), fretting["parameters"]),
        ("sphere pair, 24 across (cone)", cone, grid),
    ]


def scene_files(base, parameters, folder):
    paths = []
    for i, combo in enumerate(combinations(parameters)):
        d = scene_dict(base)
        for k, v in combo.items():
            set_key(d, k, v)
        path = os.path.join(folder, f"s{i}.yaml")
        with open(path, "w") as f:
            f.write(yaml_text(d))
        paths.append(path)
    return paths


def program_run(path):
    stem = path[:-5]
    subprocess.run([PROGRAM, "run", path, "-o", stem + ".h5", "--csv", stem + ".csv", "--quiet"], check=False)


def timed(fn):
    start = time.perf_counter()
    fn()
    return time.perf_counter() - start


def measure(base, parameters, workers, folder):
    from distributed import Client, LocalCluster

    paths = scene_files(base, parameters, folder)
    rows = [("program, one after the other", 1, timed(lambda: [program_run(p) for p in paths]))]
    with concurrent.futures.ThreadPoolExecutor(workers) as pool:
        rows.append((f"program, {workers} at a time", workers, timed(lambda: list(pool.map(program_run, paths)))))
    rows.append(("torslip.run in one process", 1, timed(lambda: [torslip.run(p, output=p[:-5] + "_py.h5") for p in paths])))
    start = time.perf_counter()
    with LocalCluster(n_workers=workers, threads_per_worker=1, dashboard_address=None,
                      env={"TORSLIP_THREADS": "1"}) as cluster, Client(cluster) as client:
        client.submit(sum, [1]).result()  # every worker up
        started = time.perf_counter() - start
        out = os.path.join(folder, "sweep")
        rows.append((f"torslip.sweep, {workers} workers", workers, timed(lambda: torslip.sweep(base, parameters, client=client, out=out))))
    return len(paths), rows, started


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("-o", "--output", help="Markdown table (default: standard output)")
    p.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    args = p.parse_args()
    load = os.getloadavg()[0]
    lines = [f"Sweep throughput on this machine ({os.cpu_count()} cores, load average {load:.1f} at the start), "
             "scripts/bench_sweep.py", "",
             "| scenes | way | processes | time (s) | scenes per second |", "| --- | --- | --- | --- | --- |"]
    starts = []
    for name, base, parameters in scene_sets():
        with tempfile.TemporaryDirectory(prefix="torslip-bench-") as folder:
            n, rows, started = measure(base, parameters, args.workers, folder)
        starts.append(started)
        for way, procs, seconds in rows:
            lines.append(f"| {name}: {n} | {way} | {procs} | {seconds:.2f} | {n / seconds:.1f} |")
    lines += ["", f"Starting the LocalCluster of {args.workers} workers took {min(starts):.1f}-{max(starts):.1f} s "
              "(not in the sweep's time)."]
    text = "\n".join(lines) + "\n"
    if args.output:
        with open(args.output, "w") as f:
            f.write(text)
    sys.stdout.write(text)


if __name__ == "__main__":
    main()
