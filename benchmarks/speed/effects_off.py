#!/usr/bin/env python3
"""A scene pays only for the effects it switches on: runs parameters/ss2a.prm (the first
impact, to END_TIME) as shipped and with one effect switched off at a time, and prints
the time per step of each variant and the split of the full scene by effect (summary.json
"effects"). Variants that differ only in an effect's cost must differ in time by about
that effect's share, and the effect must be missing from their table.

  effects_off.py [END_TIME] [--threads N] [--work DIR]    (default 0.001 s, 2 threads)

Writes only into the work folder (default benchmarks/speed/work-effects): per variant a
folder with its copies of ss2a.prm and saatci_common.prm (write_scene, which runs nothing:
each entry set only in its own subsection, by ../scene_edit.py) and the simulator's output.
doc/performance.md.
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from scene_edit import entries, override  # noqa: E402  (benchmarks/scene_edit.py)

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.normpath(os.path.join(here, "..", ".."))
program = os.path.join(root, "build", "rc_fdem")
# ss2a.prm (its concrete and stirrups, 'include saatci_common.prm') and the file it includes
# (contact, time, gravity, the longitudinal bars): each variant edits both copies
SCENE_FILES = ("ss2a.prm", "saatci_common.prm")


def drop_bars(text):
    text = re.sub(r"^set Bars\s*=.*$", "set Bars        =", text, flags=re.M)
    return re.sub(r"^subsection Bar .*?^end\s*$\n?", "", text, flags=re.M | re.S)


# per variant the entries it sets (subsection -> entry -> value, scene_edit.override: only
# the named subsection's entry, in whichever of the two files has it), or a function of the
# text of each file
VARIANTS = [
    ("as shipped", {}),
    ("no strain-rate effect", {"Material concrete": {"Strain rate effect": "false"}}),
    ("no aggregate interlock", {"Material concrete": {"Aggregate interlock": "false"}}),
    ("no viscous damping", {"Material concrete": {"Viscous damping": "0"}}),
    ("no gravity", {"Model": {"Gravity": "false"}}),
    # the contact's friction only (saatci_common.prm); the concrete joints' Coulomb friction
    # (Material concrete, ss2a.prm) stays
    ("no friction", {"Contact": {"Friction coefficient": "0"}}),
    ("no bars", drop_bars),
    ("no fracture", {"Material concrete": {"Fracture": "false", "Strain rate effect": "false",
                                           "Aggregate interlock": "false"}}),
]


def write_scene(folder, edit, end_time):
    """Writes the variant's copies of ss2a.prm and saatci_common.prm, with the end time, into
    folder (made anew) and links parameters/meshes there; runs nothing."""
    changes = {"Time": {"End time": f"{end_time}"}}
    if not callable(edit):
        for sec, values in edit.items():
            changes.setdefault(sec, {}).update(values)
    texts = {prm: open(os.path.join(root, "parameters", prm)).read() for prm in SCENE_FILES}
    present = {(sec, key) for text in texts.values() for sec, keys in entries(text).items()
               for key in keys}
    missing = [f"{sec}/{key}" for sec, keys in changes.items() for key in keys
               if (sec, key) not in present]
    if missing:
        raise SystemExit(f"effects_off.py: no {', '.join(missing)} in {' or '.join(SCENE_FILES)}")
    if os.path.exists(folder):
        shutil.rmtree(folder)  # our own work folder only
    os.makedirs(folder)
    for prm, text in texts.items():
        # each file gets the entries it has; nothing is added to either
        text = override(text, changes, add_missing=False, keep_spacing=True)
        if callable(edit):
            text = edit(text)
        open(os.path.join(folder, prm), "w").write(text)
    os.symlink(os.path.join(root, "parameters", "meshes"), os.path.join(folder, "meshes"))


def run_variant(index, name, edit, end_time, threads, work):
    folder = os.path.join(work, f"{index}")
    write_scene(folder, edit, end_time)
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
    for index, (name, edit) in enumerate(VARIANTS):
        s = run_variant(index, name, edit, args.end_time, args.threads, args.work)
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
