#!/usr/bin/env bash
# The 600 kg, 8.0 m/s drop-weight of the Toronto second and third impacts on the four
# undamaged beams (SS1a, SS2a, SS3a and SS1a without stirrups) on the shipped 25 mm Gmsh
# meshes, to END_TIME (default 60 ms): issue 11's "the 600 kg runs of all four beams
# finish". One thread per run, two runs at a time; then a table of the figures
# (heavy_impacts_table.py). doc/verification_stability.md section 3 holds the result.
# usage: benchmarks/hard_cases/heavy_impacts.sh [END_TIME=0.06] [AGGREGATE_SIZE=0.01] [rc_fdem=build/rc_fdem]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
end_time="${1:-0.06}"
aggregate="${2:-0.01}"
exe="$(realpath "${3:-$here/../../build/rc_fdem}")"
work="$here/work/heavy-a$aggregate-t$end_time"
mkdir -p "$work"
for beam in SS1a SS2a SS3a no_stirrups; do
  specimen=$beam; stirrups=
  [ "$beam" = no_stirrups ] && { specimen=SS1a; stirrups=--no-stirrups; }
  mkdir -p "$work/$beam"
  python3 "$here/../saatci_impact/make_scene.py" --mesh-dir "$work/meshes" --output "$work/$beam/scene.prm" \
          $stirrups "$specimen" "$aggregate" "$end_time" "${beam,,}_600kg"
  sed -i -e "s|set Directory        = .*|set Directory        = out|" \
         -e "s|set Mass\( *\)= 211|set Mass\1= 600|" \
         -e "s|set VTU interval     = .*|set VTU interval     = 5e-3|" "$work/$beam/scene.prm"
  grep -q "set Mass *= 600" "$work/$beam/scene.prm" ||
    { echo "heavy_impacts.sh: the generated scene has no 211 kg weight to change" >&2; exit 1; }
done
[ "${SCENES_ONLY:-0}" = 1 ] && exit 0 # (only write the scenes)
run() { cd "$work/$1" && OMP_WAIT_POLICY=PASSIVE "$exe" --threads 1 scene.prm > run.log 2>&1 || true; }
run SS1a & run SS2a & wait
run SS3a & run no_stirrups & wait
python3 "$here/heavy_impacts_table.py" "$work"/{SS1a,SS2a,SS3a,no_stirrups}
