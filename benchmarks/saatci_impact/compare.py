#!/usr/bin/env python3
"""Compares a run of a Toronto drop-weight scene (its history.csv) with the measured
first-impact response. usage: compare.py WORK_DIR SPECIMEN MEASURED_CSV
(run.sh calls it; WORK_DIR holds out/history.csv)"""
import csv, sys
work, specimen, measured_file = sys.argv[1:4]
rows = list(csv.DictReader(open(f"{work}/out/history.csv")))
t = [float(r["time_s"]) for r in rows]
d = [-1e3 * float(r["midspan_deflection"]) for r in rows]
support = [-(float(r["contact_force_y_beam_on_left_support_N"]) +
             float(r["contact_force_y_beam_on_right_support_N"])) / 2e3 for r in rows]
hold = [(float(r["contact_force_y_beam_on_left_hold_N"]) +
         float(r["contact_force_y_beam_on_right_hold_N"])) / 2e3 for r in rows]
dt = t[1] - t[0]
window = max(1, round(1e-3 / dt))
mean = [sum(support[i:i + window]) / window for i in range(len(support) - window + 1)]
k = max(range(len(d)), key=lambda i: d[i])
m = {}
try:
    lines = [l for l in open(measured_file) if not l.startswith("#")]
    for r in csv.DictReader(lines):
        if r["specimen"] == specimen:
            m = r
except OSError:
    pass
def measured(key):
    return m.get(key, "NA")
print(f"{specimen}: peak midspan deflection {d[k]:.2f} mm at {1e3 * t[k]:.2f} ms (measured "
      f"{measured('peak_midspan_displacement_mm')} mm); at {1e3 * t[-1]:.1f} ms {d[-1]:.2f} mm "
      f"(measured residual {measured('residual_midspan_displacement_mm')} mm)")
print(f"{specimen}: support reaction per support, largest sample {max(support):.0f} kN, largest "
      f"1 ms mean {max(mean):.0f} kN (measured peak {measured('peak_support_reaction_kN')} kN); "
      f"hold-down, largest sample {max(hold):.0f} kN")
impact = [float(r["contact_force_y_plate_on_weight_N"]) / 1e3 for r in rows]
half = max(1, round(0.5e-3 / dt))
impact_mean = max(sum(impact[i:i + half]) / half for i in range(len(impact) - half + 1))
print(f"{specimen}: impact force (weight on plate), largest sample {max(impact):.0f} kN, largest "
      f"0.5 ms mean {impact_mean:.0f} kN (measured peak {measured('peak_impact_force_kN')} kN)")
# embedded bars count their broken bar joints; bars on their own nodes have no joints
bars = (f", bar joints broken {int(float(rows[-1]['bar_joints_broken']))}"
        if "bar_joints_broken" in rows[-1] else "")
print(f"{specimen}: broken joints {int(float(rows[-1]['broken_joints']))}{bars}")
