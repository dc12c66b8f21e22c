#!/usr/bin/env python3
"""Where does a scene really go unstable? Runs it at several 'Time/Safety factor'
values (dt = factor x dt_critical; above 1 is past the proven bound) and prints, per
factor, how the run ended, its largest energy residual and a figure of the result.

  scan.py SCENE.prm END_TIME FACTOR [FACTOR ...] [--threads N] [--work DIR]

The scene's folder (its .prm files; meshes/ linked) is copied into the work folder,
and the copy of the file holding 'subsection Time' gets the end time and the factor.
Nothing outside the work folder is written. See doc/performance.md, "Time step".
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import time

here = os.path.dirname(os.path.abspath(__file__))
program = os.path.join(here, "..", "..", "build", "rc_fdem")


def set_time_entries(text, end_time, factor):
    """The Time subsection with End time and Safety factor set (entries added if absent)."""
    match = re.search(r"^subsection Time[ \t]*\n(.*?)^end[ \t]*$", text, re.M | re.S)
    if not match:
        return None
    body = match.group(1)
    body = re.sub(r"^\s*set (End time|Safety factor|Time step)\s*=.*$\n?", "", body, flags=re.M)
    body += f"  set End time      = {end_time}\n  set Safety factor = {factor}\n"
    return text[: match.start(1)] + body + text[match.end(1):]


def prepare(scene, end_time, factor, work):
    folder = os.path.join(work, f"factor_{factor}")
    if os.path.exists(folder):
        shutil.rmtree(folder)  # our own work folder only
    os.makedirs(folder)
    source = os.path.dirname(os.path.abspath(scene))
    found = False
    for name in os.listdir(source):
        path = os.path.join(source, name)
        if name.endswith(".prm"):
            text = open(path).read()
            edited = set_time_entries(text, end_time, factor)
            if edited is not None:
                text, found = edited, True
            text = re.sub(r"^(\s*set Directory\s*=).*$", r"\1 output", text, flags=re.M)
            open(os.path.join(folder, name), "w").write(text)
        elif os.path.isdir(path) or name.endswith(".msh"):
            os.symlink(path, os.path.join(folder, name))
    if not found:
        sys.exit(f"scan.py: no 'subsection Time' in the .prm files beside {scene}")
    return folder


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    parser.add_argument("scene")
    parser.add_argument("end_time", type=float)
    parser.add_argument("factors", type=float, nargs="+")
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--work", default=None)
    args = parser.parse_args()
    work = args.work or os.path.join(here, "work-" + os.path.splitext(os.path.basename(args.scene))[0])
    os.makedirs(work, exist_ok=True)
    print(f"{'factor':>7} {'dt [s]':>10} {'dt_crit [s]':>11} {'status':>9} {'max residual':>12} "
          f"{'broken':>7} {'steps':>8} {'wall [s]':>8}")
    for factor in args.factors:
        folder = prepare(args.scene, args.end_time, factor, work)
        began = time.time()
        run = subprocess.run([program, "--threads", str(args.threads), os.path.basename(args.scene)],
                             cwd=folder, capture_output=True, text=True)
        wall = time.time() - began
        open(os.path.join(folder, "run.log"), "w").write(run.stdout + run.stderr)
        summary_file = None
        for candidate in ("output/summary.json", "output.failed/summary.json"):
            if os.path.exists(os.path.join(folder, candidate)):
                summary_file = os.path.join(folder, candidate)
        if summary_file is None:
            # scenes name their own folder: take the one that holds a summary
            for root, _, files in os.walk(folder):
                if "summary.json" in files:
                    summary_file = os.path.join(root, "summary.json")
        if summary_file is None:
            print(f"{factor:7.3f} no summary (exit {run.returncode}); see {folder}/run.log")
            continue
        s = json.load(open(summary_file))
        print(f"{factor:7.3f} {s['dt_s']:10.3e} {s['dt_critical_s']:11.3e} {s['status']:>9} "
              f"{s['max_energy_residual']:12.3e} {s.get('broken_joints', 0):7d} {s['steps']:8d} "
              f"{wall:8.1f}", flush=True)


if __name__ == "__main__":
    main()
