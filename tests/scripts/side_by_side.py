"""Runs of rc_fdem side by side for the test scripts (check_mesh_convergence.py,
check_bearings.py): each scene in its own copy of its folder, one thread each.
Standard library only."""
import json
import os
import shutil
import subprocess
import sys


def start(program, work, label, scene):
    """Starts `scene` in WORK/LABEL (a copy of the scene's folder); its output goes to
    WORK/LABEL.log. Returns the process."""
    folder = os.path.join(work, label)
    shutil.rmtree(folder, ignore_errors=True)
    shutil.copytree(os.path.dirname(os.path.abspath(scene)), folder)
    copy = os.path.join(folder, os.path.basename(scene))
    log = open(os.path.join(work, label + ".log"), "w")
    return subprocess.Popen([program, "--threads", "1", copy], cwd=folder, stdout=log,
                            stderr=subprocess.STDOUT, env=dict(os.environ, OMP_WAIT_POLICY="PASSIVE"))


def run_all(program, work, scenes, timeout):
    """Runs the scenes {label: scene file} side by side and waits for them; exits with the
    log's tail if one fails. Returns {label: (output folder, largest relative residual)}."""
    os.makedirs(work, exist_ok=True)
    runs = {label: start(program, work, label, scene) for label, scene in scenes.items()}
    results = {}
    for label, process in runs.items():
        if process.wait(timeout=timeout) != 0:
            sys.exit(f"the {label} run stopped (exit {process.returncode}):\n"
                     + open(os.path.join(work, label + ".log")).read()[-3000:])
        out = os.path.join(work, label, "out")
        results[label] = (out, json.load(open(os.path.join(out, "summary.json")))["max_energy_residual"])
    return results
