#!/usr/bin/env python3
"""What accuracy costs in time (issue 14, item 5): the SS2a first impact (to 9 ms, the
deflection's first peak) with one knob turned at a time, and per run the change of each
result against the wall time it took.

Knobs:
  mesh      element size 50 / 35 / 25 / 17.5 / 12.5 mm (the scenes' dt fraction); reference 12.5 mm
  dt        'Time/Safety factor' 0.25 / 0.5 / 0.75 / 1.0 on the 25 mm mesh; reference 0.25
            (the scenes' default is 0.75 since session 14: the 'base' run of the other knobs)
  effects   each effect off on the 25 mm mesh (rate effect, aggregate interlock, contact
            friction, viscous damping, the bars' dowel action); reference: all on. For an
            effect the "change" is what the effect contributes, not an error.
  damping   the viscous term on the 25 mm mesh: one viscosity 0.86e5 / 3.44e5 / 5e5 Pa s for
            every triangle, or 'Element damping ratio' 1 / 2 (each triangle's own viscosity,
            critical damping of its highest mode at ratio 1); reference: the shipped
            1.72e5 Pa s (the mean ratio-1 viscosity of the 25 mm mesh, since session 23)
  mesh_ratio  the mesh knob with 'Element damping ratio = 1' on every mesh (the scenes'
            damping from session 13 to 22: a viscosity that falls with h); reference 12.5 mm
  mesh_eta  the mesh knob with one viscosity, 5e5 Pa s, on every mesh (the scenes' damping up
            to session 12); reference 12.5 mm

  accuracy_cost.py [--knobs mesh,dt,effects,damping,mesh_ratio,mesh_eta] [--jobs 1] [--end-time 0.009]
                   [--rc-fdem build/rc_fdem] [--work DIR] [--doc doc/accuracy_cost.md]
  accuracy_cost.py --report-only ...    (reads the runs found, runs nothing)

Each run is one thread; --jobs runs side by side (1 by default: the wall times are then those
of one run on a machine otherwise idle; with 2 the two runs share the memory bandwidth). A run
whose folder has a summary.json of the same scene.prm is not run again. The scenes come from
benchmarks/mesh_convergence/study.py (make_scene.py with its probes), with the knob's entries
overridden. Writes the measured part of doc/accuracy_cost.md (between its two marker lines;
the text around them is kept) and doc/figures/accuracy_cost.png (matplotlib, optional).
"""
import argparse
import concurrent.futures
import importlib.util
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))

# the mesh study's scene writer, runner and result reader (benchmarks/mesh_convergence/study.py)
_spec = importlib.util.spec_from_file_location(
    "mesh_study", os.path.join(ROOT, "benchmarks", "mesh_convergence", "study.py"))
mesh_study = importlib.util.module_from_spec(_spec)
sys.path.insert(0, os.path.join(ROOT, "benchmarks", "mesh_convergence"))
_spec.loader.exec_module(mesh_study)
sys.path.insert(0, os.path.join(ROOT, "benchmarks"))
from doc_markers import write_between_markers  # noqa: E402  (benchmarks/doc_markers.py)

BEGIN = "<!-- accuracy_cost.py: measured part, begin -->"
END = "<!-- accuracy_cost.py: measured part, end -->"

BARS = ("bottom", "top", "stirrups")


# knob -> [(label, element size m, variant entries)], the reference first
KNOBS = {
    "mesh": [("h = 12.5 mm", 0.0125, {}), ("h = 17.5 mm", 0.0175, {}), ("h = 25 mm", 0.025, {}),
             ("h = 35 mm", 0.035, {}), ("h = 50 mm", 0.05, {})],
    # (0.75 is the scenes' own since session 14; 0.5 was until then)
    "dt": [("dt = 0.25 dt_crit", 0.025, {"Time": {"Safety factor": "0.25"}}),
           ("dt = 0.5 dt_crit", 0.025, {"Time": {"Safety factor": "0.5"}}),
           ("dt = 0.75 dt_crit", 0.025, {}),
           ("dt = 1.0 dt_crit", 0.025, {"Time": {"Safety factor": "1.0"}})],
    "effects": [("all effects", 0.025, {}),
                ("no rate effect", 0.025, {"Material concrete": {"Strain rate effect": "false"}}),
                ("no aggregate interlock", 0.025, {"Material concrete": {"Aggregate interlock": "false"}}),
                ("no contact friction", 0.025, {"Contact": {"Friction coefficient": "0"}}),
                ("no viscous damping", 0.025, {"Material concrete": {"Viscous damping": "0"}}),
                # a curvature length of 1 m makes the dowel stiffness 34.9 E_s I / L_c^3 negligible
                ("no dowel action", 0.025, {f"Bar {b}": {"Curvature length": "1"} for b in ("bottom", "top")})],
    # the viscous term on the 25 mm mesh: one viscosity for every triangle ('Viscous
    # damping', shipped 1.72e5 Pa s; the scenes' 5e5 Pa s up to session 12), or each
    # triangle's own from the damping ratio of its highest mode ('Element damping ratio',
    # the scenes' ratio 1 from session 13 to 22)
    "damping": [("eta = 1.72e5 Pa s", 0.025, {})] + [
        (f"eta = {eta} Pa s", 0.025, {"Material concrete": {"Viscous damping": eta}})
        for eta in ("0.86e5", "3.44e5", "5e5")] + [
        (f"ratio {r}", 0.025, {"Material concrete": {"Viscous damping": "0", "Element damping ratio": r}})
        for r in ("1", "2")],
    # the mesh knob with each triangle's viscosity from ratio 1 (falls with h); reference 12.5 mm
    "mesh_ratio": [(f"h = {1e3 * h:g} mm, ratio 1", h,
                    {"Material concrete": {"Viscous damping": "0", "Element damping ratio": "1"}})
                   for h in (0.0125, 0.0175, 0.025, 0.035, 0.05)],
    # the mesh knob at one viscosity for every mesh (5e5 Pa s); reference 12.5 mm
    "mesh_eta": [(f"h = {1e3 * h:g} mm, eta = 5e5 Pa s", h,
                  {"Material concrete": {"Viscous damping": "5e5"}})
                 for h in (0.0125, 0.0175, 0.025, 0.035, 0.05)],
}

# result, key of mesh_study.figures(), unit
RESULTS = [
    ("peak deflection", "peak_at_mm", "mm"),
    ("impact force (0.5 ms mean)", "impact_mean_kN", "kN"),
    ("support reaction (1 ms mean)", "support_mean_kN", "kN"),
    ("fracture dissipation", "fracture_J", "J"),
    ("viscous dissipation", "viscous_J", "J"),
]


def variant_name(knob, label, entries):
    """The run folder's variant: "base" for the scene as written (so that the reference runs
    of the knobs share one run), else the knob and label."""
    if not entries:
        return "base"
    return f"{knob}-" + "".join(c if c.isalnum() or c in "." else "_" for c in label)


def folder_for(args, knob, label, size, entries):
    """Writes the run's scene (mesh_study.scene_for with this study's variant) and returns its
    folder; runs nothing."""
    name = variant_name(knob, label, entries)
    mesh_study.VARIANTS[name] = entries
    return mesh_study.scene_for(args, size, name)


def run_all(args, cases):
    # each folder once, the largest first, so that side-by-side jobs end together
    order = sorted({c[3]: c for c in cases}.values(), key=lambda c: c[2])
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        list(pool.map(lambda c: mesh_study.run(args, c[3]), order))


def rel(value, reference):
    if not (math.isfinite(value) and math.isfinite(reference)) or reference == 0:
        return float("nan")
    return (value - reference) / abs(reference)


def tables(args, cases):
    """Markdown of the measured part, and per knob the points (wall s, largest |change|)."""
    rows = {}
    for knob, label, size, folder in cases:
        r = mesh_study.read_run(folder, label, f"{1e3 * size:g}", args.end_time)
        rows[(knob, label)] = r
    out, points = [], {}
    for knob in args.knobs:
        ref_label = KNOBS[knob][0][0]
        ref = rows.get((knob, ref_label))
        out.append(f"\n### Knob: {knob} (reference: {ref_label})\n")
        head = ["run", "triangles", "steps", "wall time (s)", "cost / reference"]
        head += [f"{n} ({u})" for n, _, u in RESULTS] + ["largest change", "energy residual"]
        out.append("| " + " | ".join(head) + " |")
        out.append("|" + "---|" * len(head))
        points[knob] = []
        for label, _, _ in KNOBS[knob]:
            r = rows.get((knob, label))
            if r is None or "failed" in r or ref is None or "failed" in ref:
                why = r.get("failed", "not run") if r else "not run"
                out.append(f"| {label} | failed or missing: {why} |")
                continue
            wall, ref_wall = float(r["wall_s"]), float(ref["wall_s"])
            cells = [label, str(r["triangles"]), str(r["steps"]), f"{wall:.1f}", f"{wall / ref_wall:.2f}"]
            changes = []
            for _, key, _ in RESULTS:
                c = rel(r[key], ref[key])
                changes.append(abs(c) if math.isfinite(c) else 0.0)
                cells.append(f"{r[key]:.4g}" + ("" if label == ref_label else f" ({100 * c:+.1f} %)"))
            largest = max(changes[:3])  # of the measured quantities: deflection and forces
            cells += ["-" if label == ref_label else f"{100 * largest:.1f} %", f"{r['residual']:.1e}"]
            out.append("| " + " | ".join(cells) + " |")
            if label != ref_label:
                points[knob].append((label, wall, largest, changes))
    return "\n".join(out) + "\n", points


def plot(points, file):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("accuracy_cost.py: no matplotlib, no figure")
        return False
    # one panel per measured quantity: the support reaction scatters far more than the rest
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.6), sharey=True)
    for q, ax in enumerate(axes):
        for knob, pts in points.items():
            if not pts:
                continue
            xs = [p[1] for p in pts]
            ys = [max(0.05, 100 * p[3][q]) for p in pts]
            ax.plot(xs, ys, "o-" if knob not in ("effects", "damping") else "s", label=knob)
            for label, x, y in zip([p[0] for p in pts], xs, ys):
                ax.annotate(label, (x, y), fontsize=6.5, xytext=(3, 3), textcoords="offset points")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("wall time of the run, s (1 thread)")
        ax.set_title(RESULTS[q][0], fontsize=10)
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel("change against the knob's reference, % (0.05: none)")
    axes[0].legend()
    fig.suptitle("SS2a first impact to 9 ms: what each knob changes, and what the run cost")
    fig.tight_layout()
    fig.savefig(file, dpi=110)
    return True


def write_doc(doc, measured):
    write_between_markers(doc, BEGIN, END, measured, "accuracy_cost.py",
                          new_page=f"# What accuracy costs in time\n\n{BEGIN}\n{END}\n")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--knobs", default="mesh,dt,effects,damping,mesh_ratio,mesh_eta")
    p.add_argument("--jobs", type=int, default=1)
    p.add_argument("--end-time", type=float, default=0.009)
    p.add_argument("--rc-fdem", default=os.path.join(ROOT, "build", "rc_fdem"))
    p.add_argument("--work", default=os.path.join(HERE, "work"))
    p.add_argument("--doc", default=os.path.join(ROOT, "doc", "accuracy_cost.md"))
    p.add_argument("--figure", default=os.path.join(ROOT, "doc", "figures", "accuracy_cost.png"))
    p.add_argument("--report-only", action="store_true")
    args = p.parse_args()
    args.knobs = args.knobs.split(",")
    for k in args.knobs:
        if k not in KNOBS:
            sys.exit(f"accuracy_cost.py: unknown knob '{k}' (known: {', '.join(KNOBS)})")
    args.specimen = "SS2a"
    args.rc_fdem = os.path.abspath(args.rc_fdem)
    args.work = os.path.abspath(args.work)
    cases = [(k, label, size, folder_for(args, k, label, size, entries))
             for k in args.knobs for label, size, entries in KNOBS[k]]
    if not args.report_only:
        run_all(args, cases)
    measured, points = tables(args, cases)
    figure_ok = plot(points, args.figure)
    if figure_ok:
        measured += f"\n![change against wall time](figures/{os.path.basename(args.figure)})\n"
    write_doc(args.doc, measured)
    print(measured)


if __name__ == "__main__":
    main()
