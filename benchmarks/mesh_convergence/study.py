#!/usr/bin/env python3
"""Mesh-convergence study of a Toronto first impact (issue 16): the same scene on several
element sizes, each with the model's effects switched off one at a time, and per run the peak
midspan deflection, when it is reached, the energy each mechanism dissipated, the impact force,
the support reactions and the hold-down force; then the observed order of convergence on the
three finest sizes, with the Richardson-extrapolated value, or, where the differences change
sign, the spread of those meshes and the scatter of one size class (convergence.py).

usage: study.py [--specimen SS2a] [--end-time 0.009] [--sizes 0.05,0.035,0.025]
                [--variants base,no_rate,...] [--jobs 2] [--rc-fdem build/rc_fdem] [--work DIR]
       study.py --table DIR... [--at 0.009] [--triplet 25,17.5,12.5] [--scatter-sizes ...]

Each run is one thread (results do not depend on the thread count) and `--jobs` run side by
side. A run whose output folder already has a summary.json of the same scene.prm is not run again (a
scene written anew with other entries is run again), so the study can
be extended or resumed; the table is printed from all runs found. Variants (scene entries
overridden, subsection -> entry -> value, by override of ../scene_edit.py) are in VARIANTS
below.

--table reads finished run folders only (scene.prm, out/history.csv, out/summary.json) and
prints the same tables, with the energies, the deflection and the force peaks at or up to
--at (default 9 ms), so that runs of different lengths compare; it runs nothing. Of several
runs of one size the convergence table takes the longest; it uses only runs with the bars'
crack spacing of the finest run."""
import argparse, concurrent.futures, csv, json, math, os, re, subprocess, sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import convergence  # noqa: E402  (beside this file)
from scene_edit import override  # noqa: E402  (benchmarks/scene_edit.py)

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))

BARS = ("bottom", "top", "stirrups")
VARIANTS = {
    # the scene as make_scene.py writes it (since session 21: 'Crack spacing' 0.18 m on the
    # stirrups, the paper's h / 2 on the bottom and top bars)
    "base": {},
    # the paper's l_cr = h / 2 at each bar joint (the shipped choice before session 8)
    "paper_crack_spacing": {f"Bar {b}": {"Crack spacing": "0"} for b in BARS},
    # 0.18 m on every bar (the shipped choice from session 8 to 20)
    "member_crack_spacing": {f"Bar {b}": {"Crack spacing": "0.18"} for b in BARS},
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
    # the open crossings of a bar within l_cr / 2 of each other pull out as one crack
    # (doc/theory/reinforcement.md 5.9; session 20: 11.7 mm +-14 % over 35-17.5 mm)
    "bond_zones": {f"Bar {b}": {"Crack spacing": "0.18", "Pull-out zone": "crack spacing"} for b in BARS},
    "tapered_zones": {f"Bar {b}": {"Crack spacing": "0.18", "Pull-out zone": "tapered crack spacing"}
                      for b in BARS},
    # zones on the bottom and top bars only, the stirrups each crossing a crack
    "chord_zones": {f"Bar {b}": {"Crack spacing": "0.18", "Pull-out zone": "crack spacing"}
                    for b in ("bottom", "top")},
    # every bar on its own nodes, tied to the concrete by bond-slip (doc/theory/bonded_bars.md)
    "bond_slip": {f"Bar {b}": {"Bond model": "bond-slip", "Strain probe": ""} for b in BARS},
    "elastic_steel": {"Steel longitudinal": {"Yield stress": "4640e6", "Ultimate stress": "6300e6"},
                      "Steel stirrup": {"Yield stress": "6050e6", "Ultimate stress": "6520e6"}},
}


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


def ran_this_scene(folder):
    """True if the folder's finished run (out/summary.json) was of its present scene.prm (the
    program keeps a copy in out/): a scene written anew with other entries (a changed
    default of make_scene.py, say) must be run again, not read as the old run."""
    try:
        return (os.path.exists(os.path.join(folder, "out", "summary.json")) and
                open(os.path.join(folder, "scene.prm")).read() ==
                open(os.path.join(folder, "out", "scene.prm")).read())
    except OSError:
        return False


def run(args, folder):
    if ran_this_scene(folder):
        return folder
    env = dict(os.environ, OMP_WAIT_POLICY="PASSIVE")
    with open(os.path.join(folder, "run.log"), "w") as log:
        subprocess.run([args.rc_fdem, "--threads", "1", "scene.prm"], cwd=folder, stdout=log,
                       stderr=subprocess.STDOUT, env=env)
    return folder


# Sign convention of history.csv: contact_force_<y>_<A>_on_<B>_N is the force body A exerts
# on body B (doc/theory/contact_forces.md, Outputs). A compressive contact force is therefore
# positive for plate_on_weight (the plate pushes the weight up) and for beam_on_*_hold (the
# beam pushes the hold-down up), and negative for beam_on_*_support (the beam pushes the
# support down). The table gives magnitudes: the compressive sign is turned positive.
# The moving means are taken from the impulse columns, (I(t + w) - I(t)) / w: the impulse is
# summed over every time step, so the mean is exact. A mean of the history samples (every
# 5e-5 s) aliases the contact's high-frequency oscillation; for the impact force it was off
# by up to a factor of 1.8 on the SS2a meshes. The sampled mean is kept in the table as
# impact_mean_sampled_kN: it is what benchmarks/saatci_impact/compare.py prints.
IMPACT = "plate_on_weight"
SUPPORTS = ("beam_on_left_support", "beam_on_right_support")
HOLDS = ("beam_on_left_hold", "beam_on_right_hold")


def _value_at(t, v, at):
    """v at time at, linear between samples; nan if the run ended before at (a last sample
    within 1 % of the history interval of at counts as at)."""
    tol = 0.01 * (t[1] - t[0]) if len(t) > 1 else 0.0
    if at >= t[-1]:
        return v[-1] if at - t[-1] <= tol else float("nan")
    for i in range(1, len(t)):
        if t[i] >= at:
            w = (at - t[i - 1]) / (t[i] - t[i - 1])
            return v[i - 1] + w * (v[i] - v[i - 1])
    return float("nan")


def _largest_mean(t, impulse, window, last):
    """Largest mean force over a window of about `window` seconds ending by `last` (samples
    i < last), from the impulse (exact), and the sample index where that window starts."""
    n = max(1, round(window / (t[1] - t[0])))
    best, where = float("nan"), 0
    for i in range(0, last - n):
        m = (impulse[i + n] - impulse[i]) / (t[i + n] - t[i])
        if not (m <= best):
            best, where = m, i
    return best, where


def crack_spacing(folder):
    """The bars' 'Crack spacing' entries of the run's scene.prm: '0.18' (all bars the same),
    'h/2' (absent or 0: the paper's l_cr = h / 2), or the values found, comma-separated."""
    values, stack = [], []
    for line in open(os.path.join(folder, "scene.prm")):
        s = line.split("#", 1)[0].strip()
        if s.startswith("subsection "):
            stack.append(s[len("subsection "):].strip())
        elif s == "end" and stack:
            stack.pop()
        elif s.startswith("set Crack spacing") and stack and stack[-1].startswith("Bar "):
            values.append(s.split("=", 1)[1].strip())
    values = ["h/2" if float(v) == 0 else f"{float(v):g}" for v in values] or ["h/2"]
    return ",".join(sorted(set(values)))


def figures(folder, at=None):
    """Per run: the existing columns (peaks over the whole run, energies at `at`) and the
    forces. `at` (s) is the common time at which energies, broken joints and the deflection
    are read and up to which the force peaks are searched; None: the end of the run."""
    rows = list(csv.DictReader(open(os.path.join(folder, "out", "history.csv"))))
    summary = json.load(open(os.path.join(folder, "out", "summary.json")))
    def col(key):
        return [float(r.get(key, "nan") or "nan") for r in rows]
    t = col("time_s")
    if at is None:
        at = t[-1]
    # samples up to the common time (the last sample of a run ended at `at` counts)
    tol = 0.01 * (t[1] - t[0])
    last = max(i for i in range(len(t)) if t[i] <= at + tol) + 1
    d = [-1e3 * x for x in col("midspan_deflection")]
    k = max(range(len(d)), key=lambda i: d[i])
    ka = max(range(last), key=lambda i: d[i])
    def f(key):
        return _value_at(t, col(key), at)
    def count(key):
        return int(col(key)[last - 1]) if last and t[-1] >= at - tol else ""
    # forces, compressive positive (see above), N
    impact = col(f"contact_force_y_{IMPACT}_N")
    impact_I = col(f"contact_impulse_y_{IMPACT}_Ns")
    sup = [col(f"contact_force_y_{s}_N") for s in SUPPORTS]
    sup_I = [col(f"contact_impulse_y_{s}_Ns") for s in SUPPORTS]
    support = [-(a + b) for a, b in zip(*sup)]
    support_I = [-(a + b) for a, b in zip(*sup_I)]
    hold = [a + b for a, b in zip(*(col(f"contact_force_y_{s}_N") for s in HOLDS))]
    imp_mean, imp_i = _largest_mean(t, impact_I, 0.5e-3, last)
    sup_mean, sup_i = _largest_mean(t, support_I, 1e-3, last)
    n_half = max(1, round(0.5e-3 / (t[1] - t[0])))
    imp_sampled = max(sum(impact[i:i + n_half]) / n_half for i in range(last - n_half + 1))
    run_end = t[-1] >= at - tol
    return {
        "triangles": summary.get("triangles", summary.get("mesh", {}).get("triangles", "")),
        "steps": int(float(rows[-1]["step"])),
        "wall_s": summary.get("wall_time_s", ""),
        "peak_mm": d[k], "peak_ms": 1e3 * t[k], "end_mm": d[-1], "end_ms": 1e3 * t[-1],
        "peak_y300_mm": max(-1e3 * float(r.get("midspan_y300", "nan") or "nan") for r in rows),
        # the same peak searched up to `at`; still rising if it is the last sample by then
        "peak_at_mm": d[ka], "peak_at_ms": 1e3 * t[ka],
        "rising": ka == last - 1 and (last == len(d) or d[last] > d[ka]),
        "d_at_mm": _value_at(t, d, at), "at_ms": 1e3 * at,
        "fracture_J": f("fracture_dissipation_J"), "broken": count("broken_joints"),
        "bar_joint_J": f("bar_joint_dissipated_J"), "bar_plastic_J": f("bar_plastic_work_J"),
        "interlock_J": f("interlock_dissipation_J"), "friction_J": f("friction_dissipation_J"),
        "viscous_J": f("viscous_dissipation_J"),
        "residual": max(abs(float(r["relative_energy_residual"])) for r in rows),
        "stop": summary.get("status", ""),
        # forces in kN, peaks up to `at`
        "impact_peak_kN": 1e-3 * max(impact[:last]),
        "impact_mean_kN": 1e-3 * imp_mean, "impact_mean_ms": 1e3 * t[imp_i],
        "impact_mean_sampled_kN": 1e-3 * imp_sampled,
        "support_peak_kN": 1e-3 * max(support[:last]),
        "support_mean_kN": 1e-3 * sup_mean, "support_mean_ms": 1e3 * t[sup_i],
        "left_mean_kN": 1e-3 * _largest_mean(t, [-x for x in sup_I[0]], 1e-3, last)[0],
        "right_mean_kN": 1e-3 * _largest_mean(t, [-x for x in sup_I[1]], 1e-3, last)[0],
        "hold_peak_kN": 1e-3 * max(hold[:last]),
        "complete": run_end,
    }


COLUMNS = ["variant", "h_mm", "triangles", "steps", "wall_s", "peak_mm", "peak_ms", "end_mm",
           "peak_y300_mm", "fracture_J", "broken", "bar_joint_J", "bar_plastic_J", "interlock_J",
           "friction_J", "viscous_J", "residual", "stop"]
FORCE_COLUMNS = ["variant", "h_mm", "l_cr", "end_ms", "d_at_mm", "impact_peak_kN",
                 "impact_mean_kN", "impact_mean_ms", "impact_mean_sampled_kN", "support_peak_kN",
                 "support_mean_kN", "support_mean_ms", "left_mean_kN", "right_mean_kN",
                 "hold_peak_kN"]


def fmt(x):
    if isinstance(x, bool):
        return "yes" if x else "no"
    if isinstance(x, float):
        return f"{x:.0f}" if math.isfinite(x) and abs(x) >= 1e4 else f"{x:.4g}"
    return str(x)


def print_table(columns, rows):
    print("| " + " | ".join(columns) + " |")
    print("|" + "---|" * len(columns))
    for row in rows:
        if "failed" in row:
            print(f"| {row['variant']} | {row['h_mm']} | failed: {row['failed']} |")
            continue
        print("| " + " | ".join(fmt(row.get(c, "")) for c in columns) + " |")


# quantity, key in figures(), unit; evaluated at or up to the common time
QUANTITIES = [
    ("peak midspan deflection", "peak_at_mm", "mm"),
    ("time of the peak", "peak_at_ms", "ms"),
    ("deflection at t_at", "d_at_mm", "mm"),
    ("impact force, 0.5 ms mean", "impact_mean_kN", "kN"),
    ("support reaction (sum), 1 ms mean", "support_mean_kN", "kN"),
    ("fracture dissipation", "fracture_J", "J"),
    ("viscous dissipation", "viscous_J", "J"),
    ("bar joint dissipation", "bar_joint_J", "J"),
    ("friction dissipation", "friction_J", "J"),
    ("interlock dissipation", "interlock_J", "J"),
]


def print_convergence(rows, triplet=None, scatter_sizes=(), at_label="the end of the run"):
    """Observed order and extrapolation on three sizes (default: the three finest), or, when
    there is none, the spread of those meshes and the scatter of one size class (the runs whose
    sizes are in scatter_sizes, mm). Of several runs of one size the longest is used."""
    ok = [r for r in rows if "failed" not in r and r.get("complete", True)]
    if not ok:
        return
    # only runs with the crack spacing of the finest run
    finest = min(ok, key=lambda r: float(r["h_mm"]))
    left_out = [r for r in ok if r.get("l_cr") != finest.get("l_cr")]
    if left_out:
        print(f"\n(left out of the convergence table, crack spacing not {finest.get('l_cr')}: "
              + ", ".join(f"{r['variant']} {r['h_mm']} mm" for r in left_out) + ")")
    ok = [r for r in ok if r.get("l_cr") == finest.get("l_cr")]
    by_size = {}
    for r in sorted(ok, key=lambda r: r["end_ms"]):
        by_size[float(r["h_mm"])] = r
    sizes = sorted(by_size, reverse=True)
    triplet = sorted(triplet or sizes[-3:], reverse=True)
    if len(triplet) != 3 or any(h not in by_size for h in triplet):
        print(f"\n(no convergence table: runs on three sizes are needed, found {sizes} mm)")
        return
    cls = [by_size[h] for h in sorted(scatter_sizes, reverse=True) if h in by_size]
    hs = " / ".join(f"{h:g}" for h in triplet)
    cs = " / ".join(f"{float(r['h_mm']):g}" for r in cls)
    print(f"\nConvergence on h = {hs} mm (f(h) = f0 + C h^p; R = (f1 - f2) / (f2 - f3)), "
          f"t_at = {at_label}; one size class: {cs or 'none'} mm")
    print()
    cols = ["quantity", *(f"{h:g} mm" for h in triplet), "R", "order p", "extrapolated f0",
            "three meshes: mean ± sd (spread)", "one size class: mean ± sd (range)",
            "order with the coarse mesh swapped", "reading"]
    print("| " + " | ".join(cols) + " |")
    print("|" + "---|" * len(cols))
    for name, key, unit in QUANTITIES:
        name = name.replace("t_at", at_label)
        vals = [by_size[h][key] for h in triplet]
        res = convergence.observed_order(triplet, vals)
        m, sd, _ = convergence.mean_sd(vals)
        spread = (max(vals) - min(vals)) / abs(m) if m else float("nan")
        cv = [r[key] for r in cls]
        cm, csd, cn = convergence.mean_sd(cv)
        diffs = [abs(vals[0] - vals[1]), abs(vals[1] - vals[2])]
        if res["kind"] == "monotone":
            reading = f"monotone, p = {res['p']:.2g}"
        elif res["kind"] == "oscillatory":
            reading = "differences change sign: no order"
        elif res["kind"] == "diverging":
            reading = f"monotone, differences grow on refinement (p = {res['p']:.2g})"
        else:
            reading = res["kind"]
        # a difference smaller than the scatter between meshes of one size cannot be told from
        # that scatter: the order is then not resolved by these meshes
        if res["kind"] in ("monotone", "diverging") and cn > 1 and min(diffs) < csd:
            reading += "; a difference is below the scatter of one size: order not resolved"
        # the same with the coarse point taken from each mesh of the size class
        swapped = []
        if triplet[0] in [float(r["h_mm"]) for r in cls]:
            for r in cls:
                h1 = float(r["h_mm"])
                if h1 <= triplet[1]:
                    continue
                s = convergence.observed_order((h1, *triplet[1:]), (r[key], *vals[1:]))
                has_p = s["kind"] in ("monotone", "diverging")
                swapped.append(f"{h1:g}: " + (f"p {s['p']:.2g}" if has_p else "none"))
        rising = [f"{h:g}" for h in triplet if by_size[h]["rising"]]
        if rising and key.startswith("peak_at"):
            reading += f"; still rising at {at_label} on {', '.join(rising)} mm"
        def g(x, digits=4):
            if not math.isfinite(x):
                return "-"
            if digits == 2 and x != 0:
                return f"{x:.{max(0, 1 - math.floor(math.log10(abs(x))))}f}"
            return f"{x:.0f}" if abs(x) >= 10 ** digits else f"{x:.{digits}g}"
        print("| " + " | ".join([
            f"{name} ({unit})", *(g(v) for v in vals), g(res["R"], 3), g(res["p"], 3),
            g(res["f0"]),
            f"{g(m)} ± {g(sd, 2)} ({100 * spread:.1f} %)" if math.isfinite(spread) else "-",
            (f"{g(cm)} ± {g(csd, 2)} ({g(min(cv))} to {g(max(cv))}, n = {cn})" if cn > 1 else "-"),
            "; ".join(swapped) or "-", reading]) + " |")


def label(folder):
    """variant and element size (mm) of a run folder named <variant>-h<size>mm (study.py's
    naming); the size from the beam's mesh file otherwise."""
    name = os.path.basename(os.path.normpath(folder))
    parent = os.path.basename(os.path.dirname(os.path.abspath(folder)))
    m = re.fullmatch(r"(.*)-h([0-9.]+)mm", name)
    if m:
        return f"{parent}/{m.group(1)}", m.group(2)
    for line in open(os.path.join(folder, "scene.prm")):
        m = re.search(r"beam_([0-9.]+)mm\.msh", line)
        if m:
            return f"{parent}/{name}", m.group(1)
    return f"{parent}/{name}", "?"


def read_run(folder, variant, h_mm, at):
    if os.path.exists(os.path.join(folder, "out", "summary.json")) and not ran_this_scene(folder):
        return {"variant": variant, "h_mm": h_mm,
                "failed": "out/ holds a run of another scene.prm (run the study again)"}
    try:
        row = figures(folder, at)
        row["l_cr"] = crack_spacing(folder)
    except (OSError, KeyError, ValueError, IndexError, ZeroDivisionError) as e:
        return {"variant": variant, "h_mm": h_mm, "failed": e}
    row.update(variant=variant, h_mm=h_mm)
    return row


def report(rows, args):
    at = f"{1e3 * args.at:g} ms" if args.at else "the end of each run"
    print(f"Deflection and energies (peaks over the whole run, energies at {at}):\n")
    print_table(COLUMNS, rows)
    print(f"\nForces in kN, compressive, peaks up to {at} (impact: plate on weight; support: "
          f"sum of the two supports, left / right each; hold: sum of the two hold-downs; means "
          f"from the impulse; d_at_mm: deflection at {at}):\n")
    print_table(FORCE_COLUMNS, rows)
    triplet = [float(x) for x in args.triplet.split(",")] if args.triplet else None
    scatter = [float(x) for x in args.scatter_sizes.split(",")] if args.scatter_sizes else []
    # a study: one analysis per variant; folders given by hand (--table): one over all of them
    groups = {"": rows} if args.table else {}
    for r in ([] if args.table else rows):
        groups.setdefault(r["variant"], []).append(r)
    for v, rs in groups.items():
        if v:
            print(f"\nvariant {v}:")
        print_convergence(rs, triplet, scatter, at)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--specimen", default="SS2a")
    p.add_argument("--end-time", type=float, default=0.009)
    p.add_argument("--sizes", default="0.05,0.035,0.025")
    p.add_argument("--variants", default="base")
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--rc-fdem", default=os.path.join(ROOT, "build", "rc_fdem"))
    p.add_argument("--work", default=os.path.join(HERE, "work"))
    p.add_argument("--table", nargs="+", metavar="DIR",
                   help="only read these finished run folders (scene.prm, out/history.csv, "
                        "out/summary.json) and print the tables; runs nothing")
    p.add_argument("--at", type=float, default=None,
                   help="common time (s) for the energies, the deflection and the force peaks; "
                        "default: the end of each run, with --table 0.009")
    p.add_argument("--triplet", default=None,
                   help="the three element sizes (mm) of the convergence table; default: the "
                        "three finest")
    p.add_argument("--scatter-sizes", default="27.5,26,25,24,22.5",
                   help="element sizes (mm) of one size class: their runs give the scatter "
                        "between meshes of about one size")
    args = p.parse_args()
    if args.table:
        if args.at is None:
            args.at = 0.009
        rows = [read_run(d, *label(d), args.at) for d in args.table]
        rows.sort(key=lambda r: (-float(r["h_mm"]) if r["h_mm"] != "?" else 0, r["variant"]))
        report(rows, args)
        return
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
    rows = [read_run(folders[(s, v)], v, f"{1e3 * s:g}", args.at)
            for v in variants for s in sorted(sizes, reverse=True)]
    report(rows, args)


if __name__ == "__main__":
    main()
