#!/usr/bin/python3
"""summary.json's "energy" (the last history step's balance, every term by name) must be
the balance the run checked: its terms add up to its residual, its relative residual is
the summary's final one, each force pass's terms are those of its own history.csv columns
at the same step, and the passes listed are the force passes of the "effects" list.

usage: check_energy_summary.py RC_FDEM SCENE_FILE WORK_DIR [history column=pass name start ...]
"""
import csv
import json
import math
import os
import shutil
import subprocess
import sys


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def main():
    program, scene, work = os.path.abspath(sys.argv[1]), sys.argv[2], sys.argv[3]
    columns = dict(pair.split("=", 1) for pair in sys.argv[4:])
    if os.path.exists(work):
        shutil.rmtree(work)
    shutil.copytree(os.path.dirname(os.path.abspath(scene)), work)
    name = os.path.basename(scene)
    run = subprocess.run([program, "--threads", "2", name], cwd=work, capture_output=True, text=True)
    if run.returncode != 0:
        fail(f"the run ended with {run.returncode}:\n{run.stdout}\n{run.stderr}")
    out = next(os.path.join(work, d) for d in ("out", "output") if os.path.isdir(os.path.join(work, d)))
    if not os.path.exists(os.path.join(out, "summary.json")): # output/<Name>
        out = os.path.join(out, os.listdir(out)[0])
    summary = json.load(open(os.path.join(out, "summary.json")))
    if "energy" not in summary:
        fail("summary.json has no \"energy\"")
    e = summary["energy"]
    for key in ("time_s", "initial_J", "external_work_J", "weight_handling_J", "kinetic_J", "strain_J",
                "bond_J", "viscous_J", "fracture_J", "settling_J", "force_passes", "residual_J",
                "scale_J", "relative_residual"):
        if key not in e:
            fail(f"\"energy\" has no \"{key}\"")
    stored = sum(p["stored_J"] for p in e["force_passes"])
    dissipated = sum(p["dissipated_J"] for p in e["force_passes"])
    balance = (e["initial_J"] + e["external_work_J"] + e["weight_handling_J"] -
               (e["kinetic_J"] + e["strain_J"] + e["bond_J"] + e["viscous_J"] + e["fracture_J"] +
                e["settling_J"] + stored + dissipated))
    print(f"energy at t = {e['time_s']:.6g} s: terms give a residual of {balance:.9g} J, "
          f"summary.json {e['residual_J']:.9g} J (scale {e['scale_J']:.6g} J)")
    # each term is written with 10 significant digits
    if abs(balance - e["residual_J"]) > 1e-8 * e["scale_J"]:
        fail("the named terms do not add up to the residual")
    if not math.isclose(abs(e["residual_J"]) / e["scale_J"], e["relative_residual"], rel_tol=1e-5):
        fail("relative_residual is not |residual| / scale")
    if not math.isclose(e["relative_residual"], summary["final_energy_residual"], rel_tol=1e-5,
                        abs_tol=1e-12):
        fail("relative_residual is not the summary's final_energy_residual")
    if e["relative_residual"] > 0.01:
        fail("the run's own residual bound would have stopped it")
    names = [p["name"] for p in e["force_passes"]]
    effects = [x["name"] for x in summary["effects"]]
    for n in names:
        if n not in effects:
            fail(f"force pass '{n}' is not among the effects {effects}")
    with open(os.path.join(out, "history.csv")) as f:
        rows = list(csv.DictReader(f))
    last = rows[-1]
    if not math.isclose(float(last["time_s"]), e["time_s"], rel_tol=1e-12):
        fail(f"the energy is of t = {e['time_s']}, history.csv's last row of t = {last['time_s']}")
    for column, start in columns.items():
        match = [p for p in e["force_passes"] if p["name"].startswith(start)]
        if len(match) != 1:
            fail(f"no single force pass named '{start}...' in {names}")
        value = float(last[column])
        print(f"  {match[0]['name']}: stored {match[0]['stored_J']:.9g} J, history.csv {column} {value:.9g} J")
        if not math.isclose(match[0]["stored_J"], value, rel_tol=1e-8, abs_tol=1e-12 * e["scale_J"]):
            fail(f"'{start}' stored energy is not history.csv's {column} of the same step")
    if stored == 0.0 and columns:
        fail("the force passes stored nothing: the scene proves nothing")
    print("OK")


main()
