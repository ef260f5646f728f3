#!/usr/bin/env python3
"""How fine the critical-plane search must be, and what it costs (docs/THEORY.md, "Fatigue criteria").

For a set of random non-proportional stress histories (every component a sinusoid of random
amplitude, phase and mean, fixed seed), prints for Findley and SWT at each hemisphere-grid spacing,
with and without the tangent-plane climb (and the invariant criteria's time, which need none): the planes evaluated per history, the time per history
and the largest shortfall of the index below the largest any of the searches found for that
history (the reference).

    PYTHONPATH=build/python python3 scripts/fatigue_plane_table.py [--histories 40] [--steps 40]
"""

import argparse
import time

import numpy as np

import torslip

SIGMA_W, TAU_W = 4.0e8, 2.6e8


def histories(count, steps, seed=7):
    rng = np.random.default_rng(seed)
    t = 2.0 * np.pi * np.arange(steps) / steps
    amp = rng.uniform(0.0, 2.0e8, size=(count, 1, 6))
    phase = rng.uniform(0.0, 2.0 * np.pi, size=(count, 1, 6))
    mean = rng.uniform(-1.0e8, 1.0e8, size=(count, 1, 6))
    return mean + amp * np.sin(t[None, :, None] + phase)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--histories", type=int, default=40)
    parser.add_argument("--steps", type=int, default=40)
    args = parser.parse_args()
    sigma = histories(args.histories, args.steps)
    print(f"{args.histories} histories of {args.steps} steps; sigma_w {SIGMA_W:.3g} Pa, tau_w {TAU_W:.3g} Pa")
    for criterion in ("crossland", "dang_van"):
        start = time.perf_counter()
        torslip.fatigue_index(sigma, criterion, sigma_w=SIGMA_W, tau_w=TAU_W)
        print(f"{criterion}: {(time.perf_counter() - start) / len(sigma) * 1e3:.3f} ms/history (no plane search)")
    print(f"{'criterion':>9} {'grid':>6} {'climb':>5} {'planes':>7} {'ms/history':>10} {'max |error|':>12}")
    for criterion in ("findley", "swt"):
        rows, found = [], {}
        for step in (20.0, 10.0, 5.0, 2.5, 1.0):
            for refine in (False, True):
                start = time.perf_counter()
                found[step, refine] = [torslip.critical_plane(s, criterion, SIGMA_W, TAU_W, step, refine) for s in sigma]
                rows.append((step, refine, (time.perf_counter() - start) / len(sigma) * 1e3))
        # The reference: the largest index any search found for each history.
        best = np.max([[f["index"] for f in runs] for runs in found.values()], axis=0)
        for step, refine, cost in rows:
            runs = found[step, refine]
            error = max(b - f["index"] for f, b in zip(runs, best))
            planes = np.mean([f["planes"] for f in runs])
            print(f"{criterion:>9} {step:>5.1f}° {'yes' if refine else 'no':>5} {planes:>7.0f} {cost:>10.2f} {error:>12.2e}")

if __name__ == "__main__":
    main()
