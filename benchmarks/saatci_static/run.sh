#!/usr/bin/env bash
# A Toronto beam (SS1a, SS2a, SS3a) loaded slowly at midspan, on a mesh of your choice (the
# ctest cases, tests/scenes/saatci_static, use h = 0.05 m): generates the scene, runs it and
# compares cracking, yield and capacity with the hand section analysis
# (doc/verification_rebar.md).
# usage: benchmarks/saatci_static/run.sh [SPECIMEN=SS2a] [ELEMENT_SIZE=0.035] [STIRRUP_C_PL=0.047]
#        [END_TIME=0.23] [AGGREGATE_SIZE=0.01] [rc_fdem=build/rc_fdem]
# (loading at 0.1 m/s: END_TIME 0.23 s is 23 mm of midspan deflection; AGGREGATE_SIZE 0: no
# aggregate interlock, the paper's model)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
specimen="${1:-SS2a}"
h="${2:-0.035}"
c_pl="${3:-0.047}"
end_time="${4:-0.23}"
aggregate="${5:-0.01}"
exe="$(realpath "${6:-$here/../../build/rc_fdem}")"
work="$here/work-$specimen-h$h-c$c_pl-a$aggregate"
mkdir -p "$work"
python3 "$here/make_scene.py" "$specimen" "$h" "$end_time" 0.1 "$work/out" "saatci_static_${specimen}_h$h" "$c_pl" "$aggregate" |
  sed "s/set History interval = .*/set History interval = 2e-4/" > "$work/scene.prm"
(cd "$work" && rm -rf out && "$exe" --threads 2 scene.prm | tee run.log)
python3 "$here/hand_analysis.py" "$specimen" > "$work/hand.txt"
python3 - "$work" <<'PY'
import csv, statistics, sys
work = sys.argv[1]
hand = dict(line.split() for line in open(f"{work}/hand.txt"))
rows = list(csv.DictReader(open(f"{work}/out/history.csv")))
t = [float(r["time_s"]) for r in rows]
P = [-2 * float(r["load_reaction"]) for r in rows]        # half model: half the load
d = [-float(r["deflection"]) for r in rows]
eps_y = 464e6 / 195e9
cracking = next(P[i] for i, r in enumerate(rows) if float(r["damaged_joints"]) > 0)
probe = [float(r["bar_bottom_largest_crack_strain"]) for r in rows]   # any open joint of the line
yield_load = next((P[i] for i in range(len(rows)) if probe[i] >= eps_y), None)
window = max(3, round(5e-3 / (t[1] - t[0])))
medians = [statistics.median(P[i:i + window]) for i in range(len(P) - window + 1)]
# up to the end of the yield plateau at the crack, as in tests/unit/rebar_beam_test.cc
end = next((i for i in range(len(medians)) if probe[i + window // 2] > 0.012), len(medians))
medians = medians[:max(end, 1)]
k = max(range(len(medians)), key=lambda i: medians[i])
capacity = medians[k]
def report(name, model, ref):
    print(f"{name:10s} model {model / 1e3:8.1f} kN   hand {float(ref) / 1e3:8.1f} kN   {100 * (model / float(ref) - 1):+6.1f} %")
report("cracking", cracking, hand["P_cr"])
if yield_load is not None:
    report("yield", yield_load, hand["P_y"])
else:
    print(f"yield      not reached by the bottom bars: largest crack strain {max(probe[:k + window]):.3e} = {max(probe[:k + window]) / eps_y:.3f} eps_y")
report("capacity", capacity, hand["P_n"])
print(f"capacity at midspan deflection {1e3 * d[k + window // 2]:.2f} mm")
PY
