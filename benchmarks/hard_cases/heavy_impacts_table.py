#!/usr/bin/env python3
"""Prints a Markdown table of the heavy-impact runs made by heavy_impacts.sh.

usage: heavy_impacts_table.py RUN_FOLDER...   (each holding scene.prm, run.log and out/ or
out.failed/). Standard library only."""
import csv
import json
import os
import sys


def figures(folder):
    out = next((os.path.join(folder, d) for d in ("out", "out.failed") if os.path.isdir(os.path.join(folder, d))),
               None)
    if out is None:
        return {"run": os.path.basename(folder), "status": "no output"}
    summary = json.load(open(os.path.join(out, "summary.json")))
    with open(os.path.join(out, "history.csv")) as f:
        rows = list(csv.DictReader(f))
    deflection = [(-float(r["midspan_deflection"]), float(r["time_s"])) for r in rows]
    peak, at = max(deflection)
    last = rows[-1]
    return {
        "run": os.path.basename(folder),
        "status": summary.get("status", "?") + ("" if summary.get("status") == "finished" else
                                                 ": " + str(summary.get("reason", ""))[:80]),
        "end_ms": 1e3 * float(summary["end_time_s"]),
        "residual": summary["max_energy_residual"],
        "peak_mm": 1e3 * peak,
        "peak_ms": 1e3 * at,
        "end_mm": 1e3 * deflection[-1][0],
        "kinetic_end_J": float(last["kinetic_J"]),
        "fracture_J": float(last["fracture_dissipation_J"]),
        "viscous_J": float(last["viscous_dissipation_J"]),
        "broken": summary["broken_joints"],
        "bar_joints_broken": int(float(last.get("bar_joints_broken", 0))),
        "wall_s": summary.get("wall_time_s", float("nan")),
        "steps": summary.get("steps", 0),
    }


def main():
    keys = ["run", "status", "end_ms", "residual", "peak_mm", "peak_ms", "end_mm", "kinetic_end_J", "fracture_J",
            "viscous_J", "broken", "bar_joints_broken", "steps", "wall_s"]
    print("| " + " | ".join(keys) + " |")
    print("|" + "---|" * len(keys))
    for folder in sys.argv[1:]:
        f = figures(folder)
        cells = []
        for k in keys:
            v = f.get(k, "")
            cells.append(f"{v:.4g}" if isinstance(v, float) else str(v))
        print("| " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
