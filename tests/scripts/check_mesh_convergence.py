#!/usr/bin/env python3
"""Mesh objectivity of an impact (issue 16; doc/mesh_convergence.md).

usage: check_mesh_convergence.py RC_FDEM WORK_DIR PROBE TOLERANCE BOUND COARSE.prm FINE.prm

Runs the same scene on a coarse and a fine mesh (each in its own copy of the scene's
folder, one thread, the two side by side) and asserts that the peak of the history column PROBE (its largest
magnitude) differs by at most TOLERANCE, relative to the fine mesh's, and that each run
finishes with its largest relative energy residual within BOUND. Standard library only.
"""
import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from side_by_side import run_all  # noqa: E402


def peak(out, probe):
    with open(os.path.join(out, "history.csv")) as f:
        rows = list(csv.DictReader(f))
    if not rows or probe not in rows[0]:
        sys.exit(f"{out}/history.csv has no column '{probe}'")
    row = max(rows, key=lambda r: abs(float(r[probe])))
    return abs(float(row[probe])), float(row["time_s"])


def main():
    program, work, probe, tolerance, bound, coarse, fine = sys.argv[1:8]
    tolerance, bound = float(tolerance), float(bound)
    # the two runs side by side, one thread each (the test takes two processors)
    results = run_all(program, work, {"coarse": coarse, "fine": fine}, timeout=1500)
    figures = {label: peak(out, probe) + (residual,) for label, (out, residual) in results.items()}
    (c, c_at, c_res), (f, f_at, f_res) = figures["coarse"], figures["fine"]
    change = abs(c - f) / f if f > 0 else float("inf")
    print(f"peak {probe}: coarse {1e3 * c:.3f} mm at {1e3 * c_at:.2f} ms, fine {1e3 * f:.3f} mm at "
          f"{1e3 * f_at:.2f} ms: relative change {100 * change:.2f} % (tolerance {100 * tolerance:g} %); "
          f"largest residuals {c_res:.2e}, {f_res:.2e} (bound {bound:g})")
    if max(c_res, f_res) > bound:
        sys.exit(f"a run's largest relative energy residual exceeds {bound:g}")
    if f <= 0:
        sys.exit(f"the fine run's {probe} never moved")
    if change > tolerance:
        sys.exit(f"the peak of {probe} changed by {100 * change:.2f} % between the meshes, more than "
                 f"{100 * tolerance:g} %: the response depends on the element size")


if __name__ == "__main__":
    main()
