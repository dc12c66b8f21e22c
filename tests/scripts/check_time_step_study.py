#!/usr/bin/env python3
"""The reduced time-step study of the validation suite (issue 14): one scene at several
'Time/Safety factor' values, side by side, one thread each.

  check_time_step_study.py RC_FDEM WORK SCENE FACTOR [FACTOR ...]

FACTORs from the largest down. Asserts that
  - the largest energy residual falls by at least 1.5 times at every halving of dt
    (the scheme's error; measured on the coarse SS2a to 3 ms: 2.5e-3 / 9.0e-4 / 4.8e-4);
  - the midspan deflection, the fracture dissipation and the broken joints at the end lie
    in a band of 8 %, 4 % and 5 joints (measured 4.9 %, 1.8 %, 2 joints at 1.0 / 0.5 /
    0.25). They do not converge with a trend: the crack path moves by a joint or two from
    one dt to the next. A step-dependent law (the strength factor's rate limiter capped per
    step, doc/mesh_convergence.md, changed results by 40 %) falls outside the bands.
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
    for index, name, band in ((1, "deflection", 0.08), (2, "fracture dissipation", 0.04)):
        values = [rows[f][index] for f in factors]
        spread = (max(values) - min(values)) / min(values)
        print(f"{name}: spread {100 * spread:.2f} % (band {100 * band:.0f} %)")
        if spread > band:
            failed.append(f"the {name} spreads {100 * spread:.2f} % over the factors (band {100 * band:.0f} %)")
    broken = [rows[f][3] for f in factors]
    if max(broken) - min(broken) > 5:
        failed.append(f"the broken joints differ by {max(broken) - min(broken)} (band 5)")
    if failed:
        sys.exit("time-step study failed:\n  " + "\n  ".join(failed))
    print("time-step study: the residual falls with dt, the results stay in their bands")


if __name__ == "__main__":
    main()
