"""python3 -m torslip sweep SWEEP.yaml [--scheduler ADDRESS]: a sweep file run on Dask.

The sweep file (docs/PYTHON.md, "The sweep file"):
    scene: base.yaml                 # a path relative to the sweep file, or the scene as a map
    mode: product                    # or zip
    parameters: {dotted.key: [values, ...], ...}
    out: FOLDER                      # optional: one HDF5 file per run, rerun skips finished runs
    table: TABLE.csv                 # optional (default: beside the sweep file's name in outputs/)
    plot: {file: MAP.png, x: KEY, y: KEY}   # optional: the fretting map of two parameters
"""

import argparse
import os
import sys
import time

from ._scene import yaml_dict


def _parser():
    p = argparse.ArgumentParser(prog="python3 -m torslip", description="torslip from Python")
    sub = p.add_subparsers(dest="command", required=True)
    s = sub.add_parser("sweep", help="run a sweep file's scenes on Dask and write their table")
    s.add_argument("sweep", help="the sweep file (YAML)")
    s.add_argument("--scheduler", help="a Dask scheduler's address (default: a local cluster, one worker per core)")
    s.add_argument("--workers", type=int, help="workers of the local cluster (default: one per core)")
    s.add_argument("--out", help="folder of the runs' HDF5 files (overrides the file's out)")
    s.add_argument("--table", help="the table, CSV (overrides the file's table)")
    s.add_argument("--no-plot", action="store_true", help="leave out the plot")
    return p


def _read_sweep(path):
    with open(path) as f:
        spec = yaml_dict(f.read()) or {}
    unknown = set(spec) - {"scene", "mode", "parameters", "out", "table", "plot"}
    if unknown or "scene" not in spec or not isinstance(spec.get("parameters"), dict):
        raise SystemExit(f"{path}: a sweep file has scene, parameters (a map of lists) and optionally mode, out, "
                         f"table, plot" + (f"; unknown: {', '.join(sorted(unknown))}" if unknown else ""))
    scene = spec["scene"]
    if isinstance(scene, str):
        scene = os.path.join(os.path.dirname(os.path.abspath(path)), scene)
    return spec, scene


def _parameter_place(path, message):
    """'FILE:LINE:COLUMN: ' of the parameter a sweep's KeyError names (its first quoted key)."""
    from ._scene import key_marks

    with open(path) as f:
        marks = key_marks(f.read())
    for key, (line, column) in marks.items():
        name = key[len("parameters.") :]
        if key.startswith("parameters.") and (f"parameter '{name}'" in message or message.startswith(f"'{name}'")):
            return f"{path}:{line}:{column}: "
    return f"{path}: "


def _client(args):
    from distributed import Client, LocalCluster

    if args.scheduler:
        return Client(args.scheduler), None
    cluster = LocalCluster(n_workers=args.workers or os.cpu_count() or 1, threads_per_worker=1, dashboard_address=None,
                           env={"TORSLIP_THREADS": "1"})  # as torslip.sweep's own cluster
    return Client(cluster), cluster


def _progress(done, total):
    """In place on a terminal, else a line at every tenth of the runs."""
    if sys.stderr.isatty():
        print(f"\r{done} of {total} runs done", end="\n" if done == total else "", file=sys.stderr, flush=True)
    elif done == total or done % max(total // 10, 1) == 0:
        print(f"{done} of {total} runs done", file=sys.stderr, flush=True)


def sweep_command(args):
    from ._errors import InputError
    from ._sweep import check_parameters, sweep

    spec, scene = _read_sweep(args.sweep)
    stem = os.path.splitext(os.path.basename(args.sweep))[0]
    table_path = args.table or spec.get("table") or os.path.join("outputs", stem + ".csv")
    try:  # before a cluster is started: a parameter that names nothing is refused at once
        check_parameters(scene, spec["parameters"], spec.get("mode", "product"))
    except KeyError as e:
        print(f"torslip: {_parameter_place(args.sweep, e.args[0])}{e.args[0]}", file=sys.stderr)
        return 1
    client, cluster = _client(args)
    start = time.perf_counter()
    try:
        table = sweep(scene, spec["parameters"], client=client, out=args.out or spec.get("out"), mode=spec.get("mode", "product"), progress=_progress)
    except InputError as e:
        print(f"torslip: {e}", file=sys.stderr)
        return 1
    except KeyError as e:  # a parameter that names nothing in the scene: at its line of the sweep file
        print(f"torslip: {_parameter_place(args.sweep, e.args[0])}{e.args[0]}", file=sys.stderr)
        return 1
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    seconds = time.perf_counter() - start
    os.makedirs(os.path.dirname(os.path.abspath(table_path)), exist_ok=True)
    table.to_csv(table_path, index=False)
    counts = table["status"].value_counts().to_dict()
    print(f"{len(table)} runs in {seconds:.1f} s ({len(table) / seconds:.1f} per second): "
          + ", ".join(f"{n} {s}" for s, n in sorted(counts.items())) + f"; wrote {table_path}")
    plot = spec.get("plot")
    if plot and not args.no_plot:
        from ._plot import fretting_map

        fretting_map(table, plot["x"], plot["y"], plot["file"], plot.get("title"))
        print(f"wrote {plot['file']}")
    return 0 if counts.get("lost", 0) == 0 else 4


def main(argv=None):
    args = _parser().parse_args(argv)
    if args.command == "sweep":
        return sweep_command(args)
    return 2


if __name__ == "__main__":
    sys.exit(main())
