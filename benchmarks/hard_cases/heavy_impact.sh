#!/usr/bin/env bash
# The heavy (600 kg, 8.0 m/s) drop-weight of the Toronto second and third impacts on an
# undamaged beam: the scene of make_scene.py with the weight's mass set to 600 kg and its
# block made 300 x 569 mm (the same density; on the Gmsh meshes the 300 x 200 mm block
# keeps its mesh and is made denser), run on two threads, history every 5e-5 s.
# doc/verification_stability.md section 3 holds the figures.
# usage: benchmarks/hard_cases/heavy_impact.sh [SPECIMEN=SS1a] [AGGREGATE_SIZE=0.01]
#        [END_TIME=0.05] [--structured] [rc_fdem=build/rc_fdem]
# (AGGREGATE_SIZE 0: no aggregate interlock; --structured: the rectangle meshes)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
specimen="${1:-SS1a}"
aggregate="${2:-0.01}"
end_time="${3:-0.05}"
mesh="${4:-}"
exe="$(realpath "${5:-$here/../../build/rc_fdem}")"
work="$here/work-$specimen-600kg-a$aggregate-t$end_time${mesh:+-structured}"
mkdir -p "$work"
python3 "$here/../saatci_impact/make_scene.py" $mesh --mesh-dir "$work/meshes" "$specimen" "$aggregate" "$end_time" \
        "${specimen,,}_600kg" |
  sed -e "s|set Directory        = .*|set Directory        = out|" \
      -e "s|set Mass\( *\)= 211|set Mass\1= 600|" \
      -e "s|Upper right corner = 0.15, 0.661|Upper right corner = 0.15, 1.030|" > "$work/scene.prm"
grep -q "set Mass *= 600" "$work/scene.prm" || { echo "heavy_impact.sh: the generated scene has no 211 kg weight to change" >&2; exit 1; }
cd "$work" && "$exe" --threads 2 scene.prm | tee run.log
