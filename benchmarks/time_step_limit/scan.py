#!/usr/bin/env python3
"""Where does a scene really go unstable? Runs it at several 'Time/Safety factor'
values (dt = factor x dt_critical; above 1 is past the proven bound) and prints, per
factor, how the run ended, its largest energy residual and a figure of the result.

  scan.py SCENE.prm END_TIME FACTOR [FACTOR ...] [--threads N] [--work DIR] [--program BIN]

The scene's folder (its .prm files; meshes/ linked) is copied into the work folder,
and the copy of the file holding 'subsection Time' gets the end time and the factor
(a fixed 'Time step' removed; ../scene_edit.py); an 'Output/Directory' entry becomes output.
Nothing outside the work folder is written. See doc/performance.md, "Time step".
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from scene_edit import entries, override  # noqa: E402  (benchmarks/scene_edit.py)

here = os.path.dirname(os.path.abspath(__file__))
program = os.path.join(here, "..", "..", "build", "rc_fdem")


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
            if "Time" in entries(text):
                # the factor decides the step: a fixed 'Time step' goes; End time and Safety
                # factor are set where they are, or added at the end of the subsection
                time_entries = {"End time": f"{end_time}", "Safety factor": f"{factor}",
                                "Time step": None}
                text = override(text, {"Time": time_entries}, keep_spacing=True)
                found = True
            # the output into the copy's folder (a scene without the entry keeps its default)
            text = override(text, {"Output": {"Directory": "output"}}, add_missing=False,
                            keep_spacing=True)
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
    parser.add_argument("--program", default=program, help="the rc_fdem binary (default: build/rc_fdem)")
    args = parser.parse_args()
    work = args.work or os.path.join(here, "work-" + os.path.splitext(os.path.basename(args.scene))[0])
    os.makedirs(work, exist_ok=True)
    print(f"{'factor':>7} {'dt [s]':>10} {'dt_crit [s]':>11} {'status':>9} {'max residual':>12} "
          f"{'broken':>7} {'steps':>8} {'wall [s]':>8}")
    for factor in args.factors:
        folder = prepare(args.scene, args.end_time, factor, work)
        began = time.time()
        run = subprocess.run([os.path.abspath(args.program), "--threads", str(args.threads), os.path.basename(args.scene)],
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
