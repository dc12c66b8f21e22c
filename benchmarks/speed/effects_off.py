#!/usr/bin/env python3
"""A scene pays only for the effects it switches on: runs parameters/ss2a.prm (the first
impact, to END_TIME) as shipped and with one effect switched off at a time, and prints
the time per step of each variant and the split of the full scene by effect (summary.json
"effects"). Variants that differ only in an effect's cost must differ in time by about
that effect's share, and the effect must be missing from their table.

  effects_off.py [END_TIME] [--threads N] [--work DIR]    (default 0.001 s, 2 threads)

Writes only into the work folder (default benchmarks/speed/work-effects). doc/performance.md.
"""
import argparse
import json
import os
import re
import shutil
import subprocess

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.normpath(os.path.join(here, "..", ".."))
program = os.path.join(root, "build", "rc_fdem")


def drop_bars(text):
    text = re.sub(r"^set Bars\s*=.*$", "set Bars        =", text, flags=re.M)
    return re.sub(r"^subsection Bar .*?^end\s*$\n?", "", text, flags=re.M | re.S)


def set_entry(name, value):
    return lambda text: re.sub(rf"^(\s*set {re.escape(name)}\s*=).*$", rf"\g<1> {value}", text, flags=re.M)


VARIANTS = [
    ("as shipped", []),
    ("no strain-rate effect", [set_entry("Strain rate effect", "false")]),
    ("no aggregate interlock", [set_entry("Aggregate interlock", "false")]),
    ("no viscous damping", [set_entry("Viscous damping", "0")]),
    ("no gravity", [set_entry("Gravity", "false")]),
    ("no friction", [set_entry("Friction coefficient", "0")]),  # saatci_common.prm: contact only
    ("no bars", [drop_bars]),
    ("no fracture", [set_entry("Fracture", "false"), set_entry("Strain rate effect", "false"),
                     set_entry("Aggregate interlock", "false")]),
]


def run_variant(index, name, edits, end_time, threads, work):
    folder = os.path.join(work, f"{index}")
    if os.path.exists(folder):
        shutil.rmtree(folder)  # our own work folder only
    os.makedirs(folder)
    for prm in ("ss2a.prm", "saatci_common.prm"):
        text = open(os.path.join(root, "parameters", prm)).read()
        text = re.sub(r"^(\s*set End time\s*=).*$", rf"\g<1> {end_time}", text, flags=re.M)
        for edit in edits:
            # friction is the contact's only; the concrete's joint friction stays
            if prm == "ss2a.prm" and name == "no friction":
                continue
            text = edit(text)
        open(os.path.join(folder, prm), "w").write(text)
    os.symlink(os.path.join(root, "parameters", "meshes"), os.path.join(folder, "meshes"))
    run = subprocess.run([program, "--threads", str(threads), "ss2a.prm"], cwd=folder,
                         capture_output=True, text=True)
    open(os.path.join(folder, "run.log"), "w").write(run.stdout + run.stderr)
    summary = os.path.join(folder, "output", "ss2a", "summary.json")
    if run.returncode != 0 or not os.path.exists(summary):
        print(f"{name:24s} failed (exit {run.returncode}): {folder}/run.log")
        return None
    return json.load(open(summary))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    parser.add_argument("end_time", nargs="?", type=float, default=0.001)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--work", default=os.path.join(here, "work-effects"))
    args = parser.parse_args()
    os.makedirs(args.work, exist_ok=True)
    full = None
    print(f"{'variant':24s} {'steps':>7s} {'wall s':>8s} {'us/step':>8s} {'M tri-steps/s':>14s}")
    for index, (name, edits) in enumerate(VARIANTS):
        s = run_variant(index, name, edits, args.end_time, args.threads, args.work)
        if s is None:
            continue
        full = full or s
        print(f"{name:24s} {s['steps']:7d} {s['wall_time_s']:8.2f} {1e6 * s['wall_time_s'] / s['steps']:8.1f} "
              f"{s['triangle_steps_per_second'] / 1e6:14.2f}", flush=True)
    if full:
        print("\nthe shipped scene by effect:")
        for e in full["effects"]:
            print(f"  {e['name']:58s} {e['wall_time_s']:8.3f} s {100 * e['share']:6.1f} % "
                  f"{e['us_per_step']:9.1f} us/step")


if __name__ == "__main__":
    main()
