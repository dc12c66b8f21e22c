#!/usr/bin/env bash
# A Toronto drop-weight test (SS1a, SS2a, SS3a), first impact: generates the scene
# (make_scene.py: the first impact alone, in one file; parameters/<specimen>.prm runs all three
# impacts from the fragment parameters/saatci_common.prm), runs it on two
# threads and compares the midspan deflection and the support reactions with the measured
# first-impact response (../../../shared/data/saatci2009/first_impact_results.csv).
# usage: benchmarks/saatci_impact/run.sh [SPECIMEN=SS2a] [AGGREGATE_SIZE=0.01] [END_TIME=0.03]
#        [rc_fdem=build/rc_fdem]
# (AGGREGATE_SIZE 0: no aggregate interlock, the paper's model; RC_MAKE_SCENE_ARGS: more
# arguments of make_scene.py, e.g. "--element-size 0.0125"; the work folder is then named
# after them too). Last, crack_symmetry.py: broken joints left and right of midspan.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
specimen="${1:-SS2a}"
aggregate="${2:-0.01}"
end_time="${3:-0.03}"
exe="$(realpath "${4:-$here/../../build/rc_fdem}")"
work="$here/work-$specimen-a$aggregate-t$end_time$(echo "${RC_MAKE_SCENE_ARGS:-}" | tr -d ' -')"
mkdir -p "$work"
# the scene names its meshes (parameters/meshes) relative to its own folder
python3 "$here/make_scene.py" "$specimen" "$aggregate" "$end_time" ${RC_MAKE_SCENE_ARGS:-} \
  --output "$work/scene.prm"
sed -i "s|set Directory        = .*|set Directory        = out|" "$work/scene.prm"
(cd "$work" && rm -rf out && "$exe" --threads 2 scene.prm | tee run.log)
python3 "$here/compare.py" "$work" "$specimen" "$here/../../../shared/data/saatci2009/first_impact_results.csv"
python3 "$here/crack_symmetry.py" "$work/out"
