#!/bin/bash
# Notched three-point-bending beam study (doc/verification_fracture.md):
# makes the scenes from scene_template.prm, runs them, plots.
#   benchmarks/three_point_bending/run.sh [path/to/rc_fdem] [--finest]   (default build/rc_fdem)
# Runs (one thread each, two at a time; wall times in the doc):
#   coarse  h = 2.5 mm at the ligament, 0.01 m/s to 0.6 mm deflection (60 ms)
#   fine    h = 1.25 mm,                 0.01 m/s to 0.6 mm deflection (60 ms)
#   finest  h = 0.625 mm (--finest only), 0.01 m/s to 0.15 mm (15 ms: the peak and the start
#           of the softening; about 26 min on one thread), printed after the plot
# Output: output/three_point_bending/<run>/, then doc/figures/three_point_bending_load_deflection.png and summary.csv
# in this folder. The .msh files are committed (made from beam.geo with Gmsh 4.8.4,
# see its header); gmsh is not needed.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
rc_fdem=${1:-$root/build/rc_fdem}
finest=${2:-}
out=$root/output/three_point_bending
mkdir -p "$out"
make_scene() { # tag velocity end_time mesh
  sed -e "s/@TAG@/$1/; s/@VELOCITY@/$2/g; s/@END_TIME@/$3/; s#@OUT@#$out/$1#; \
          s/@VTU_INTERVAL@/0/; s/@HISTORY_INTERVAL@/1e-5/; s/@DAMPING@/0/; s#@MESH@#$here/$4#" \
      "$here/scene_template.prm" > "$out/$1.prm"
}
make_scene coarse 0.01 60e-3 beam_h2.5.msh
make_scene fine 0.01 60e-3 beam_h1.25.msh
runs="coarse fine"
if [ "$finest" = --finest ]; then
  make_scene finest 0.01 15e-3 beam_h0.625.msh
  runs="coarse fine finest"
fi
for run in $runs; do
  ( /usr/bin/time -f "$run: %e s wall" "$rc_fdem" --threads 1 "$out/$run.prm" > "$out/$run.log" 2>&1 ) &
done
wait
tail -n 3 "$out"/coarse.log "$out"/fine.log
/usr/bin/python3 "$here/plot.py" "$root/doc/figures/three_point_bending_load_deflection.png" "$here/summary.csv" \
  "coarse h=2.5mm v=0.01=$out/coarse" "fine h=1.25mm v=0.01=$out/fine"
if [ "$finest" = --finest ]; then
  /usr/bin/python3 - "$here" "$out" <<'PY'
import sys
sys.path.insert(0, sys.argv[1])
import plot
for run in ("coarse", "fine", "finest"):
    s = plot.summarise(run, plot.read(f"{sys.argv[2]}/{run}"))
    print(f"{run}: peak load {s['peak_load_N']} N (0.2 ms mean; raw {s['peak_load_raw_N']} N) at "
          f"{s['deflection_at_peak_mm']} mm")
PY
fi
