#!/usr/bin/env python3
"""Mesh-convergence study of a Toronto first impact (issue 16): the same scene on several
element sizes, each with the model's effects switched off one at a time, and per run the peak
midspan deflection, when it is reached, and the energy each mechanism dissipated.

usage: study.py [--specimen SS2a] [--end-time 0.009] [--sizes 0.05,0.035,0.025]
                [--variants base,no_rate,...] [--jobs 2] [--rc-fdem build/rc_fdem] [--work DIR]

Each run is one thread (results do not depend on the thread count) and `--jobs` run side by
side. A run whose output folder already has a summary.json is not run again, so the study can
be extended or resumed; the table is printed from all runs found. Variants (scene entries
overridden, subsection -> entry -> value) are in VARIANTS below."""
import argparse, concurrent.futures, csv, json, math, os, subprocess, sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))

BARS = ("bottom", "top", "stirrups")
VARIANTS = {
    # the scene as make_scene.py writes it (since session 8 with 'Crack spacing' 0.18 m)
    "base": {},
    # the paper's l_cr = h / 2 at each bar joint (the shipped choice before session 8)
    "paper_crack_spacing": {f"Bar {b}": {"Crack spacing": "0"} for b in BARS},
    "no_rate": {"Material concrete": {"Strain rate effect": "false"}},
    "no_interlock": {"Material concrete": {"Aggregate interlock": "false"}},
    "no_damping": {"Material concrete": {"Viscous damping": "0"}},
    "no_friction": {"Contact": {"Friction coefficient": "0"}},
    "no_stirrups": {"": {"Bars": "bottom, top"}},
    # a striker of a tenth of steel's stiffness (same mass): a lower, longer contact pulse
    "soft_striker": {"": {"Materials": "concrete, steel, striker"},
                     "Material striker": {"Density": "7850", "Young's modulus": "20e9",
                                          "Poisson's ratio": "0.3"},
                     "Body weight": {"Material": "striker"}},
    # the crack spacing of the adjacent-crack reduction as a property of the member (fib MC
    # 2010 mean spacing of the bottom bars, about 0.18 m) instead of h / 2: what 'base' is now
    "crack_spacing": {f"Bar {b}": {"Crack spacing": "0.18"} for b in BARS},
    # crack spacing 0.18 m and almost no dowel action of the longitudinal bars (a curvature
    # length of 1 m makes the dowel stiffness 34.9 E_s I / L_c^3 negligible)
    "spacing_no_dowel": {**{f"Bar {b}": {"Crack spacing": "0.18", "Curvature length": "1"}
                            for b in ("bottom", "top")},
                         "Bar stirrups": {"Crack spacing": "0.18"}},
    "elastic_steel": {"Steel longitudinal": {"Yield stress": "4640e6", "Ultimate stress": "6300e6"},
                      "Steel stirrup": {"Yield stress": "6050e6", "Ultimate stress": "6520e6"}},
}


def override(text, changes):
    """The scene text with `set` entries replaced (or added) in the named subsections
    ("" is the top level)."""
    lines = text.splitlines(keepends=True)
    out, stack, done = [], [], set()
    def pending(section):
        return [(k, v) for k, v in changes.get(section, {}).items() if (section, k) not in done]
    for line in lines:
        s = line.strip()
        section = " ".join(stack)
        if s.startswith("subsection "):
            stack.append(s[len("subsection "):].strip())
        elif s == "end" and stack:
            for k, v in pending(section):
                out.append(f"  set {k} = {v}\n")
                done.add((section, k))
            stack.pop()
        elif s.startswith("set ") and "=" in s:
            key = s[4:].split("=", 1)[0].strip()
            if key in changes.get(section, {}):
                indent = line[:len(line) - len(line.lstrip())]
                out.append(f"{indent}set {key} = {changes[section][key]}\n")
                done.add((section, key))
                continue
        out.append(line)
    for sec, entries in changes.items():
        missing = [k for k in entries if (sec, k) not in done]
        if not missing:
            continue
        if sec == "":
            out[0:0] = [f"set {k} = {entries[k]}\n" for k in missing]
        else:
            out.append(f"\nsubsection {sec}\n" + "".join(f"  set {k} = {entries[k]}\n" for k in missing) + "end\n")
    return "".join(out)


def scene_for(args, size, variant):
    folder = os.path.join(args.work, f"{variant}-h{1e3 * size:g}mm")
    os.makedirs(folder, exist_ok=True)
    # the meshes go to the work folder (Gmsh runs once per size; the shipped 25 mm files
    # come out the same), the scene names them relative to its own folder
    scene = os.path.join(folder, "scene.prm")
    subprocess.run([sys.executable, os.path.join(ROOT, "benchmarks", "saatci_impact", "make_scene.py"),
                    args.specimen, "0.01", str(args.end_time), "--element-size", str(size),
                    "--mesh-dir", os.path.join(args.work, "meshes"), "--output", scene],
                   check=True, capture_output=True, text=True)
    text = open(scene).read()
    changes = {"Output": {"Directory": "out", "VTU interval": str(args.end_time / 3),
                          "Crack pictures": "false"},
               # the midspan section above the bottom probe: a layer that splits off below
               # shows as a difference between them
               "": {"Probes": "midspan_deflection, midspan_y200, midspan_y300"}}
    for name, y in (("midspan_y200", 0.2), ("midspan_y300", 0.3)):
        changes[f"Probe {name}"] = {"Selector": "nearest vertex", "Point": f"0, {y}",
                                    "Quantity": "displacement", "Component": "y"}
    for sec, entries in VARIANTS[variant].items():
        changes.setdefault(sec, {}).update(entries)
    with open(scene, "w") as f:
        f.write(override(text, changes))
    return folder


def run(args, folder):
    if os.path.exists(os.path.join(folder, "out", "summary.json")):
        return folder
    env = dict(os.environ, OMP_WAIT_POLICY="PASSIVE")
    with open(os.path.join(folder, "run.log"), "w") as log:
        subprocess.run([args.rc_fdem, "--threads", "1", "scene.prm"], cwd=folder, stdout=log,
                       stderr=subprocess.STDOUT, env=env)
    return folder


def figures(folder):
    rows = list(csv.DictReader(open(os.path.join(folder, "out", "history.csv"))))
    summary = json.load(open(os.path.join(folder, "out", "summary.json")))
    t = [float(r["time_s"]) for r in rows]
    d = [-1e3 * float(r["midspan_deflection"]) for r in rows]
    k = max(range(len(d)), key=lambda i: d[i])
    last = rows[-1]
    def f(key):
        return float(last.get(key, "nan") or "nan")
    return {
        "triangles": summary.get("triangles", summary.get("mesh", {}).get("triangles", "")),
        "steps": int(float(last["step"])),
        "wall_s": summary.get("wall_time_s", ""),
        "peak_mm": d[k], "peak_ms": 1e3 * t[k], "end_mm": d[-1], "end_ms": 1e3 * t[-1],
        "peak_y300_mm": max(-1e3 * float(r.get("midspan_y300", "nan") or "nan") for r in rows),
        "fracture_J": f("fracture_dissipation_J"), "broken": int(f("broken_joints")),
        "bar_joint_J": f("bar_joint_dissipated_J"), "bar_plastic_J": f("bar_plastic_work_J"),
        "interlock_J": f("interlock_dissipation_J"), "friction_J": f("friction_dissipation_J"),
        "viscous_J": f("viscous_dissipation_J"),
        "residual": max(abs(float(r["relative_energy_residual"])) for r in rows),
        "stop": summary.get("status", ""),
    }


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--specimen", default="SS2a")
    p.add_argument("--end-time", type=float, default=0.009)
    p.add_argument("--sizes", default="0.05,0.035,0.025")
    p.add_argument("--variants", default="base")
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--rc-fdem", default=os.path.join(ROOT, "build", "rc_fdem"))
    p.add_argument("--work", default=os.path.join(HERE, "work"))
    args = p.parse_args()
    args.rc_fdem = os.path.abspath(args.rc_fdem)
    args.work = os.path.abspath(args.work)
    sizes = [float(s) for s in args.sizes.split(",")]
    variants = args.variants.split(",")
    for v in variants:
        if v not in VARIANTS:
            sys.exit(f"study.py: unknown variant '{v}' (known: {', '.join(VARIANTS)})")
    # the largest runs first, so that the two jobs end together
    cases = sorted(((s, v) for v in variants for s in sizes), key=lambda c: c[0])
    folders = {c: scene_for(args, *c) for c in cases}
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        list(pool.map(lambda c: run(args, folders[c]), cases))
    columns = ["variant", "h_mm", "triangles", "steps", "wall_s", "peak_mm", "peak_ms", "end_mm", "peak_y300_mm",
               "fracture_J", "broken", "bar_joint_J", "bar_plastic_J", "interlock_J", "friction_J",
               "viscous_J", "residual", "stop"]
    print("| " + " | ".join(columns) + " |")
    print("|" + "---|" * len(columns))
    for v in variants:
        for s in sorted(sizes, reverse=True):
            try:
                row = figures(folders[(s, v)])
            except (OSError, KeyError, ValueError) as e:
                print(f"| {v} | {1e3 * s:g} | failed: {e} |")
                continue
            row.update(variant=v, h_mm=f"{1e3 * s:g}")
            def fmt(x):
                return f"{x:.4g}" if isinstance(x, float) else str(x)
            print("| " + " | ".join(fmt(row[c]) for c in columns) + " |")


if __name__ == "__main__":
    main()
