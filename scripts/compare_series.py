#!/usr/bin/python3
"""Compares the CSV series of two folders written by scripts/series_snapshot.sh.

Every column of BEFORE but wall_time must agree (AFTER may add columns at the end) to a relative tolerance (default 1e-12), measured against
the column's largest magnitude, so that values passing through zero are judged on the column's
scale. Prints one line per scene and exits 1 when any scene differs or is missing.

    scripts/compare_series.py BEFORE AFTER [--rtol 1e-12]
"""
import argparse
import csv
import math
import pathlib
import sys


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def compare(a, b, rtol):
    head_a, rows_a = read(a)
    head_b, rows_b = read(b)
    if head_b[: len(head_a)] != head_a:
        return f"columns differ: {head_a} / {head_b}"
    if len(rows_a) != len(rows_b):
        return f"{len(rows_a)} rows / {len(rows_b)} rows"
    worst = (0.0, "")
    for j, name in enumerate(head_a):
        if name == "wall_time":
            continue
        col_a = [float(r[j]) for r in rows_a]
        col_b = [float(r[j]) for r in rows_b]
        scale = max((abs(v) for v in col_a + col_b if math.isfinite(v)), default=0.0)
        for i, (u, v) in enumerate(zip(col_a, col_b)):
            if math.isnan(u) and math.isnan(v):
                continue
            d = abs(u - v) / scale if scale > 0 else abs(u - v)
            if not d <= rtol:
                return f"column {name} row {i}: {u!r} / {v!r} (relative {d:.3g})"
            if d > worst[0]:
                worst = (d, name)
    added = f" (columns added after: {', '.join(head_b[len(head_a):])})" if len(head_b) > len(head_a) else ""
    if worst[0] == 0:
        return None if not added else "ok, identical" + added
    return f"ok, largest relative difference {worst[0]:.3g} ({worst[1]}){added}"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("before")
    ap.add_argument("after")
    ap.add_argument("--rtol", type=float, default=1e-12)
    args = ap.parse_args()
    before, after = pathlib.Path(args.before), pathlib.Path(args.after)
    bad = 0
    for a in sorted(before.glob("*.csv")):
        b = after / a.name
        if not b.exists():
            print(f"{a.stem}: missing in {after}")
            bad += 1
            continue
        why = compare(a, b, args.rtol)
        if why is None:
            print(f"{a.stem}: identical")
        elif why.startswith("ok"):
            print(f"{a.stem}: {why}")
        else:
            print(f"{a.stem}: DIFFERS, {why}")
            bad += 1
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
