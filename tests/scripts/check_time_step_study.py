#!/usr/bin/env python3
"""The reduced time-step study of the validation suite (issue 14): one scene at several
'Time/Safety factor' values, side by side, one thread each.

  check_time_step_study.py RC_FDEM WORK SCENE FACTOR [FACTOR ...]

FACTORs from the largest down. Asserts that
  - the largest energy residual falls by at least 1.5 times at every halving of dt
    (the scheme's error; measured on the coarse SS2a to 3 ms at 1.72e5 Pa s:
    3.4e-3 / 1.0e-3 / 5.8e-4);
  - the midspan deflection and the fracture dissipation at the end converge: their
    difference from the finest run falls from one factor to the next (measured at 1.0 / 0.5
    against 0.25: 0.027 / 0.006 mm, 54.5 / 7.0 J) and all lie in a band of 8 % (measured
    0.3 % and 4.6 %);
  - the broken joints at the end lie within 5 % of the finest run's (measured 151 / 157
    against 154: the crack path moves by a joint or two from one dt to the next, without a
    trend).
  A step-dependent law (the strength factor's rate limiter capped per step,
  doc/mesh_convergence.md, changed results by 40 %) falls outside the bands. (With the
  scenes' damping up to session 22, 5e5 Pa s at factor 0.5, the spreads were 4.9 % / 1.8 % /
  2 joints; the lighter 1.72e5 Pa s leaves more of the dt error in the fracture dissipation
  at factor 1.0.)
Standard library only.
"""
import csv
import os
import re
import shutil
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from side_by_side import run_all  # noqa: E402


def main():
    program, work, scene = sys.argv[1], sys.argv[2], sys.argv[3]
    factors = [float(f) for f in sys.argv[4:]]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    text = open(scene).read()
    if not re.search(r"^  set Safety factor = ", text, re.M):
        sys.exit(f"{scene}: no 'Safety factor' entry to vary")
    scenes = {}
    for factor in factors:
        source = os.path.join(work, f"scene_{factor}")
        shutil.copytree(os.path.dirname(os.path.abspath(scene)), source)
        open(os.path.join(source, os.path.basename(scene)), "w").write(
            re.sub(r"^  set Safety factor = .*$", f"  set Safety factor = {factor}", text, flags=re.M))
        scenes[f"factor_{factor}"] = os.path.join(source, os.path.basename(scene))
    results = run_all(program, os.path.join(work, "runs"), scenes, timeout=600)
    rows = {}
    print(f"{'factor':>7} {'residual':>10} {'deflection mm':>14} {'fracture J':>11} {'broken':>7}")
    for factor in factors:
        out, residual = results[f"factor_{factor}"]
        last = list(csv.DictReader(open(os.path.join(out, "history.csv"))))[-1]
        broken = sum(1 for _ in open(os.path.join(out, "breaks.csv"))) - 1
        rows[factor] = (residual, -1e3 * float(last["midspan_deflection"]),
                        float(last["fracture_dissipation_J"]), broken)
        print(f"{factor:7.3f} {residual:10.3e} {rows[factor][1]:14.4f} {rows[factor][2]:11.2f} {broken:7d}")
    failed = []
    for coarse, fine in zip(factors, factors[1:]):
        if rows[coarse][0] < 1.5 * rows[fine][0]:
            failed.append(f"the residual fell only {rows[coarse][0] / rows[fine][0]:.2f} times "
                          f"from factor {coarse} to {fine} (at least 1.5 expected)")
    finest = factors[-1]
    for index, name, band in ((1, "deflection", 0.08), (2, "fracture dissipation", 0.08)):
        values = [rows[f][index] for f in factors]
        spread = (max(values) - min(values)) / min(values)
        errors = [abs(rows[f][index] - rows[finest][index]) for f in factors[:-1]]
        print(f"{name}: spread {100 * spread:.2f} % (band {100 * band:.0f} %), difference from "
              f"factor {finest}: " + " / ".join(f"{e:.4g}" for e in errors))
        if spread > band:
            failed.append(f"the {name} spreads {100 * spread:.2f} % over the factors (band {100 * band:.0f} %)")
        for coarse, fine, e_coarse, e_fine in zip(factors, factors[1:], errors, errors[1:]):
            if e_fine > e_coarse:
                failed.append(f"the {name}'s difference from factor {finest} grew from {e_coarse:.4g} "
                              f"at factor {coarse} to {e_fine:.4g} at {fine}")
    broken = [rows[f][3] for f in factors]
    allowed = 0.05 * rows[finest][3]
    if max(abs(b - rows[finest][3]) for b in broken) > allowed:
        failed.append(f"the broken joints {broken} differ from factor {finest}'s by more than "
                      f"{allowed:.1f} (5 %)")
    if failed:
        sys.exit("time-step study failed:\n  " + "\n  ".join(failed))
    print("time-step study: the residual falls with dt, the results converge within their bands")


if __name__ == "__main__":
    main()
