#!/usr/bin/env python3
"""Prediction bands of the Toronto first impacts (issue 14, item 4): the inputs that the test
data leave uncertain, each varied on its own over a stated range around the shipped scene,
and per measured quantity the model's band next to the measurement.

One parameter set for every specimen: the base is the scene make_scene.py writes (the
shipped choices), and every variant changes the same entries by the same rule on every
specimen. Nothing here is chosen by comparing with the measurements.

Varied (low / high; base in brackets), and why the range:
  tensile strength  f_t 3.2 MPa, the split-cylinder values reported for these beams
                    (3.1-3.4 MPa) [the paper's Table 1: 5.6 / 6.2 / 5.8 MPa]; the cohesion
                    follows the scenes' rule c = 2 f_t
  fracture energy   G_f x 0.7 / x 1.3 (the scatter of the fib MC 2010 estimate) [73 f_c^0.18];
                    G_II = 10 G_f follows
  aggregate size    20 mm [10 mm]: not reported; 10-20 mm is the usual range
  damping           viscosity 0.86e5 / 3.44e5 Pa s [1.72e5, critical in the 25 mm mesh's mean
                    triangle's highest mode]: half and twice, the range over which
                    doc/damping.md found the mesh-scale ringing damped
  friction          contact friction 0.2 / 0.5 [0.3]: steel on concrete and concrete on
                    concrete
  supports          as built (pin, roller, hold-downs on rollers) [fixed steel blocks]: the
                    two ends of the unknown hold-down stiffness and pre-tension
  drop-weight       E = 50 GPa, a steel tube filled with concrete [a solid steel block,
                    200 GPa]: the weight's make is not reported

  ensemble.py [--specimens SS1a,SS2a,SS3a] [--jobs 1] [--rc-fdem build/rc_fdem] [--work DIR]
              [--doc doc/validation_impact.md] [--report-only]

Measured quantities and the filter applied to the model: the test's load cells were sampled
at about 2 400 Hz, so every force is compared as its largest moving mean over 1/2400 s
(0.42 ms), from the impulse columns of history.csv (exact for the scheme); the support
reaction is that of the more loaded support. The peak midspan deflection is the largest up
to the run's end. SS1a and SS2a run to 20 ms (the peak on the bearings comes near 16 ms),
SS3a, whose only measured figure is the impact force, to 3 ms.

The band is reported two ways: the range of the runs (every one-at-a-time value and the
base), and, wider, the base with the root sum of squares of each input's largest deviation
below it and above it, side by side (the inputs taken as independent, each moving a result
one way or both). "Inside" is judged on the range of the runs. Each run is one thread; a
run whose folder holds out/summary.json of the same scene.prm is not run again. Writes the part of --doc between its two marker lines.
"""
import argparse
import concurrent.futures
import importlib.util
import json
import math
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "benchmarks"))
from scene_edit import override  # noqa: E402  (benchmarks/scene_edit.py)
from doc_markers import write_between_markers  # noqa: E402  (benchmarks/doc_markers.py)

_spec = importlib.util.spec_from_file_location(
    "mesh_study", os.path.join(ROOT, "benchmarks", "mesh_convergence", "study.py"))
mesh_study = importlib.util.module_from_spec(_spec)
sys.path.insert(0, os.path.join(ROOT, "benchmarks", "mesh_convergence"))
_spec.loader.exec_module(mesh_study)

BEGIN = "<!-- ensemble.py: measured part, begin -->"
END = "<!-- ensemble.py: measured part, end -->"

# secondary transcription of the thesis tables (../shared/data/saatci2009/first_impact_results.csv)
MEASURED = {
    "SS1a": {"peak_mm": 12.1, "support_kN": 356.0},
    "SS2a": {"peak_mm": 10.0, "support_kN": 327.0},
    "SS3a": {"impact_kN": 1421.0},
}
END_TIME = {"SS1a": 0.02, "SS2a": 0.02, "SS3a": 0.003}
LOAD_CELL_WINDOW = 1.0 / 2400.0  # s

# input -> [(label, how the scene changes)]; a change is a function of the base scene's
# concrete entries (so that the same rule gives each specimen its own values)
def _scaled_fracture_energy(factor):
    def change(base):
        g1 = factor * float(base["Fracture energy mode I"])
        return {"Material concrete": {"Fracture energy mode I": f"{g1:.4g}",
                                      "Fracture energy mode II": f"{10 * g1:.4g}"}}
    return change


INPUTS = {
    "tensile strength": [
        ("f_t = 3.2 MPa (split cylinder)",
         lambda base: {"Material concrete": {"Tensile strength": "3.2e6", "Cohesion": "6.4e6"}})],
    "fracture energy": [("G_f x 0.7", _scaled_fracture_energy(0.7)),
                        ("G_f x 1.3", _scaled_fracture_energy(1.3))],
    "aggregate size": [("aggregate 20 mm",
                        lambda base: {"Material concrete": {"Aggregate size": "0.02"}})],
    # the shipped 1.72e5 Pa s halved and doubled (critical damping of the 25 mm mesh's
    # mean triangle x 0.5 and x 2, doc/damping.md)
    "damping": [("viscosity 0.86e5 Pa s",
                 lambda base: {"Material concrete": {"Viscous damping": "0.86e5"}}),
                ("viscosity 3.44e5 Pa s",
                 lambda base: {"Material concrete": {"Viscous damping": "3.44e5"}})],
    "friction": [("friction 0.2", lambda base: {"Contact": {"Friction coefficient": "0.2"}}),
                 ("friction 0.5", lambda base: {"Contact": {"Friction coefficient": "0.5"}})],
    "supports": [("supports as built", "as-built")],
    # the drop-weight's make is not reported: a solid steel block (the scenes) is the
    # stiffest it can be; a steel tube filled with concrete about a quarter of that
    "drop-weight stiffness": [
        ("drop-weight E = 50 GPa",
         lambda base: {"": {"Materials": "concrete, steel, striker"},
                       "Material striker": {"Density": "7850", "Young's modulus": "50e9",
                                            "Poisson's ratio": "0.2"},
                       "Body weight": {"Material": "striker"}})],
}

# measured quantity: (key in the run's figures, heading, unit)
QUANTITIES = [("peak_mm", "peak midspan deflection", "mm"),
              ("support_kN", "peak support reaction (0.42 ms mean, the more loaded support)", "kN"),
              ("impact_kN", "peak impact force (0.42 ms mean)", "kN")]


def slug(label):
    return re.sub(r"[^A-Za-z0-9.]+", "_", label).strip("_")


def concrete_entries(text):
    """The 'Material concrete' entries of a scene text (name -> value)."""
    entries, inside = {}, False
    for line in text.splitlines():
        s = line.strip()
        if s == "subsection Material concrete":
            inside = True
        elif inside and s == "end":
            break
        elif inside and s.startswith("set ") and "=" in s:
            name, value = s[4:].split("=", 1)
            entries[name.strip()] = value.split("#")[0].strip()
    return entries


def write_scene(args, specimen, label, change):
    folder = os.path.join(args.work, f"{specimen}-{slug(label)}")
    os.makedirs(folder, exist_ok=True)
    scene = os.path.join(folder, "scene.prm")
    supports = change if isinstance(change, str) else "fixed"
    subprocess.run([sys.executable, os.path.join(HERE, "make_scene.py"), specimen, "0.01",
                    str(END_TIME[specimen]), "--mesh-dir", os.path.join(args.work, "meshes"),
                    "--supports", supports, "--output", scene],
                   check=True, capture_output=True, text=True)
    text = open(scene).read()
    # the time step of the session-14 runs (0.5 dt_critical; the scenes now use 0.75, which
    # doc/accuracy_cost.md finds within 2.3 % on every measured quantity)
    changes = {"Output": {"Directory": "out", "VTU interval": str(END_TIME[specimen] / 2),
                          "Crack pictures": "false"},
               "Time": {"Safety factor": "0.5"}}
    if callable(change):
        for section, entries in change(concrete_entries(text)).items():
            changes.setdefault(section, {}).update(entries)
    with open(scene, "w") as f:
        f.write(override(text, changes))
    return folder


def cases_of(args):
    """(specimen, input, label, folder) of every run, the base first per specimen."""
    cases = []
    for specimen in args.specimens:
        cases.append((specimen, "base", "base", write_scene(args, specimen, "base", None)))
        for name, variants in INPUTS.items():
            for label, change in variants:
                cases.append((specimen, name, label, write_scene(args, specimen, label, change)))
    return cases


def figures(folder):
    """The measured quantities of a run, filtered as the test measured them."""
    f = mesh_study.figures(folder)
    import csv
    rows = list(csv.DictReader(open(os.path.join(folder, "out", "history.csv"))))
    t = [float(r["time_s"]) for r in rows]
    def impulse(key, sign):
        return [sign * float(r[f"contact_impulse_y_{key}_Ns"]) for r in rows]
    n = len(t)
    impact = mesh_study._largest_mean(t, impulse("plate_on_weight", 1.0), LOAD_CELL_WINDOW, n)[0]
    supports = [mesh_study._largest_mean(t, impulse(s, -1.0), LOAD_CELL_WINDOW, n)[0]
                for s in mesh_study.SUPPORTS]
    summary = json.load(open(os.path.join(folder, "out", "summary.json")))
    return {"peak_mm": f["peak_mm"], "peak_ms": f["peak_ms"], "rising": f["rising"],
            "support_kN": 1e-3 * max(supports), "impact_kN": 1e-3 * impact,
            "broken": f["broken"], "residual": f["residual"], "steps": f["steps"],
            "wall_s": float(summary.get("wall_time_s", "nan")), "status": summary.get("status", "")}


def report(args, cases):
    rows = {}
    for specimen, name, label, folder in cases:
        if os.path.exists(os.path.join(folder, "out", "summary.json")) and not mesh_study.ran_this_scene(folder):
            rows[(specimen, label)] = {"failed": "out/ holds a run of another scene.prm (run again)"}
            continue
        try:
            rows[(specimen, label)] = figures(folder)
        except (OSError, KeyError, ValueError, IndexError) as e:
            rows[(specimen, label)] = {"failed": str(e)}
    out = []
    for specimen in args.specimens:
        base = rows[(specimen, "base")]
        out.append(f"\n### {specimen}, first impact (to {1e3 * END_TIME[specimen]:g} ms)\n")
        head = ["run", "peak midspan deflection (mm)", "at (ms)", "support reaction (kN)",
                "impact force (kN)", "broken joints", "energy residual", "steps", "wall (s)"]
        out.append("| " + " | ".join(head) + " |")
        out.append("|" + "---|" * len(head))
        for s, name, label, folder in cases:
            if s != specimen:
                continue
            r = rows[(s, label)]
            if "failed" in r:
                out.append(f"| {label} | failed or missing: {r['failed']} |")
                continue
            def cell(key):
                v = r[key]
                if label == "base" or "failed" in base:
                    return f"{v:.4g}"
                return f"{v:.4g} ({100 * (v - base[key]) / base[key]:+.0f} %)"
            peak_at = f"{r['peak_ms']:.1f}" + (" (rising)" if r["rising"] else "")
            out.append(f"| {label} | {cell('peak_mm')} | {peak_at} | {cell('support_kN')} | "
                       f"{cell('impact_kN')} | {r['broken']} | {r['residual']:.1e} | {r['steps']} | "
                       f"{r['wall_s']:.0f} |")
        # bands of the measured quantities
        measured = MEASURED[specimen]
        if "failed" in base:
            continue
        out.append("")
        out.append("| quantity | measured | model, base | band: range of the runs | "
                   "band: RSS of each side | measured inside the range |")
        out.append("|---|---|---|---|---|---|")
        for key, heading, unit in QUANTITIES:
            if key not in measured:
                continue
            values = [rows[(s, l)][key] for s, _, l, _ in cases
                      if s == specimen and "failed" not in rows[(s, l)]]
            # per input, its largest deviation below and above the base; combined as
            # independent, side by side (one input may move a result one way only)
            below, above = {}, {}
            for s_, name, label, _ in cases:
                if s_ == specimen and name != "base" and "failed" not in rows[(s_, label)]:
                    d = rows[(s_, label)][key] - base[key]
                    below[name] = max(below.get(name, 0.0), -d)
                    above[name] = max(above.get(name, 0.0), d)
            rss_lo = base[key] - math.sqrt(sum(d * d for d in below.values()))
            rss_hi = base[key] + math.sqrt(sum(d * d for d in above.values()))
            lo, hi = min(values), max(values)
            m = measured[key]
            inside = lo <= m <= hi
            out.append(f"| {heading} | {m:.4g} {unit} | {base[key]:.4g} {unit} "
                       f"({100 * (base[key] - m) / m:+.0f} %) | {lo:.4g}-{hi:.4g} {unit} | "
                       f"{rss_lo:.4g}-{rss_hi:.4g} {unit} | "
                       f"{'yes' if inside else 'no'} |")
    return "\n".join(out) + "\n"


def write_doc(doc, measured):
    write_between_markers(doc, BEGIN, END, measured, "ensemble.py")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--specimens", default="SS1a,SS2a,SS3a")
    p.add_argument("--jobs", type=int, default=1)
    p.add_argument("--rc-fdem", default=os.path.join(ROOT, "build", "rc_fdem"))
    p.add_argument("--work", default=os.path.join(HERE, "ensemble_work"))
    p.add_argument("--doc", default=os.path.join(ROOT, "doc", "validation_impact.md"))
    p.add_argument("--report-only", action="store_true")
    args = p.parse_args()
    args.specimens = args.specimens.split(",")
    for s in args.specimens:
        if s not in MEASURED:
            sys.exit(f"ensemble.py: unknown specimen '{s}' (known: {', '.join(MEASURED)})")
    args.rc_fdem = os.path.abspath(args.rc_fdem)
    args.work = os.path.abspath(args.work)
    cases = cases_of(args)
    if not args.report_only:
        # the longest runs first, so that side-by-side jobs end together
        order = sorted(cases, key=lambda c: -END_TIME[c[0]])
        with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
            list(pool.map(lambda c: mesh_study.run(args, c[3]), order))
    measured = report(args, cases)
    write_doc(args.doc, measured)
    print(measured)


if __name__ == "__main__":
    main()
