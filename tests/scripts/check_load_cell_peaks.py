#!/usr/bin/python3
"""The per-impact peaks 'as the load cells saw them' (summary.json stages:
peak_impact_force_load_cell_kN, peak_support_reaction_load_cell_kN) must be the largest
mean over one load-cell interval of the contact forces, recomputed here from history.csv's
impulse columns written at every step: (I(t) - I(t - interval)) / interval, the interval
a whole number of steps, the first one of a stage measured from its start. Also the
step peaks must not lie below the interval means (a mean never exceeds its largest sample).

usage: check_load_cell_peaks.py RC_FDEM SCENE_FILE WORK_DIR END_TIME
"""
import csv
import json
import os
import re
import shutil
import subprocess
import sys


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def main():
    program, scene, work, end_time = os.path.abspath(sys.argv[1]), sys.argv[2], sys.argv[3], sys.argv[4]
    if os.path.exists(work):
        shutil.rmtree(work)
    shutil.copytree(os.path.dirname(os.path.abspath(scene)), work)
    name = os.path.basename(scene)
    # a history row at every step, to the given end time
    path = os.path.join(work, name)
    text = open(path).read()
    for entry, value in (("End time", end_time), ("History interval", "1e-12"), ("VTU interval", "0")):
        text, n = re.subn(rf"(set {entry} *= *)\S+", rf"\g<1>{value}", text)
        if n != 1:
            fail(f"{scene}: no single '{entry}' entry to set")
    open(path, "w").write(text)
    run = subprocess.run([program, "--threads", "2", name], cwd=work, capture_output=True, text=True)
    if run.returncode != 0:
        fail(f"the run ended with {run.returncode}:\n{run.stdout}\n{run.stderr}")
    out = os.path.join(work, "out")
    summary = json.load(open(os.path.join(out, "summary.json")))
    dt = summary["dt_s"]
    with open(os.path.join(out, "history.csv")) as f:
        rows = list(csv.DictReader(f))
    if len(rows) != summary["steps"]:
        fail(f"{len(rows)} history rows for {summary['steps']} steps: not one per step")
    pattern = re.compile(r"contact_impulse_y_(.+)_on_(.+)_Ns$")
    pairs = [(c, *pattern.match(c).groups()) for c in rows[0] if pattern.match(c)]

    def impulse_on(body, row):  # y impulse on `body` by all the others
        total = 0.0
        for column, first, second in pairs:
            if second == body:
                total += float(row[column])
            elif first == body:
                total -= float(row[column])
        return total

    # the weight's downward push on the plate: the plate's upward push on the weight
    impact = [float(r["contact_impulse_y_plate_on_weight_Ns"]) for r in rows]
    # a support's reaction: minus the y impulse of everything else on it
    supports = {s: [-impulse_on(s, r) for r in rows] for s in ("left_support", "right_support")}
    window = max(1, round(summary["stages"][0]["load_cell_interval_s"] / dt))
    print(f"dt = {dt:.6g} s, load-cell interval {window} steps, {len(rows)} rows")
    for stage in summary["stages"]:
        first, last = stage["start_step"], stage["end_step"]  # steps first .. last - 1
        base = lambda series: series[first - 1] if first > 0 else 0.0
        def peak(series):
            best = 0.0
            for n in range(first, min(last, len(series))):
                before = series[n - window] if n - window >= first else base(series)
                best = max(best, (series[n] - before) / (window * dt))
            return best
        force = peak(impact) / 1e3
        reaction = max(peak(s) for s in supports.values()) / 1e3
        print(f"stage {stage['stage']}: impact force {force:.6g} kN (summary "
              f"{stage['peak_impact_force_load_cell_kN']:.6g}; largest step {stage['peak_impact_force_kN']:.6g}), "
              f"support reaction {reaction:.6g} kN (summary {stage['peak_support_reaction_load_cell_kN']:.6g}; "
              f"largest step {stage['peak_support_reaction_kN']:.6g})")
        for mine, theirs in ((force, stage["peak_impact_force_load_cell_kN"]),
                             (reaction, stage["peak_support_reaction_load_cell_kN"])):
            if abs(mine - theirs) > 1e-6 * max(abs(theirs), 1e-3):
                fail(f"stage {stage['stage']}: {theirs} kN in summary.json, {mine} kN from the impulses")
        if not force > 0.0:
            fail("no impact force: the scene proves nothing")
        if stage["peak_impact_force_kN"] < force * (1 - 1e-9) or stage["peak_support_reaction_kN"] < reaction * (1 - 1e-9):
            fail("a mean over an interval above the largest single step")
    print("OK")


main()
