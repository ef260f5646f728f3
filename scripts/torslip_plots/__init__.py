"""The figures of scripts/plot.py: a run's HDF5 file read once (run.py), figure helpers (layout.py),
the series plots (series.py), the per-element maps (maps.py) and the convergence study (study.py).

Every reference curve comes from the file's /reference group, which torslip writes from its C++
closed forms (docs/OUTPUT.md): nothing here derives physics of its own.
"""
