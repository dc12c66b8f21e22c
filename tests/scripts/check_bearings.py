#!/usr/bin/env python3
"""Pin and roller bearings let a beam turn on its supports (issue 14, item 1).

usage: check_bearings.py RC_FDEM WORK_DIR SCENE_DIR

Runs the three scenes of tests/scenes/bearings side by side (one thread each): an elastic
beam between support and hold-down blocks held by pins and rollers (pinned_blocks), the
same blocks fixed in space (fixed_blocks), and the beam pinned at its own soffit with no
blocks (ideal_pins, the textbook simply supported beam on the same mesh). Each is released
with the velocity of the first simply supported mode. Asserts
  - the period of the beam on pinned blocks is within 5 % of the ideal pins' (measured
    2.6 % shorter: the blocks' 100 mm contact still restrains the ends a little);
  - the fixed blocks clamp the ends: their period is below 0.8 of the pinned blocks'
    (measured 0.60; clamped ends would give 0.44);
  - every run's largest relative energy residual is below 2e-3 (measured 1.2e-3 on the
    pinned blocks, 3e-4 fixed, 1e-6 ideal pins: it grows with the friction work as the
    beam's soffit slides on the blocks, about 0.4 % of it; 0.13 J of the 0.43 J given).
Standard library only.
"""
import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from side_by_side import run_all  # noqa: E402


def period(out):
    """The period of the midspan probe's oscillation from its zero crossings [s]."""
    with open(os.path.join(out, "history.csv")) as f:
        rows = [(float(r["time_s"]), float(r["midspan"])) for r in csv.DictReader(f)]
    crossings = []
    for (t0, d0), (t1, d1) in zip(rows, rows[1:]):
        if d0 * d1 < 0.0 or (d0 != 0.0 and d1 == 0.0):
            crossings.append(t0 + (t1 - t0) * d0 / (d0 - d1))
    if len(crossings) < 3:
        sys.exit(f"{out}: the midspan probe crossed zero {len(crossings)} times; no period to measure")
    return 2.0 * (crossings[-1] - crossings[0]) / (len(crossings) - 1)


def main():
    program, work, scenes = sys.argv[1:4]
    names = ("pinned_blocks", "fixed_blocks", "ideal_pins")
    results = run_all(program, work, {n: os.path.join(scenes, n + ".prm") for n in names}, timeout=600)
    periods, failed = {}, []
    for name, (out, residual) in results.items():
        periods[name] = period(out)
        print(f"{name}: period {1e3 * periods[name]:.3f} ms, largest relative residual {residual:.2e}")
        if residual > 2e-3:
            failed.append(f"{name}: residual {residual:.2e} above 2e-3")
    pinned = periods["pinned_blocks"] / periods["ideal_pins"]
    clamped = periods["fixed_blocks"] / periods["pinned_blocks"]
    print(f"pinned blocks / ideal pins: {pinned:.4f} (1 +- 0.05); fixed / pinned blocks: {clamped:.4f} (< 0.8)")
    if abs(pinned - 1.0) > 0.05:
        failed.append("the beam on pinned blocks does not vibrate like a simply supported beam")
    if clamped >= 0.8:
        failed.append("the fixed blocks do not clamp the beam's ends (or the pins do not free them)")
    if failed:
        sys.exit("; ".join(failed))


if __name__ == "__main__":
    main()
