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
# The comparison is the beam tests' own measurement (tests/unit/rebar_beam.h): the largest
# bending moment from statics as a midspan point load, 4 M_max / L, against the hand
# section analysis of this specimen. It reruns the scene on one thread.
hand="$(awk '$1 == "P_cr" {c = $2} $1 == "P_y" {y = $2} $1 == "P_n" {n = $2} $1 == "deflection_at_yield_m" {d = $2} END {print c, y, n, d}' "$work/hand.txt")"
(RC_FDEM_BEAM_SCENE="$work/scene.prm" RC_FDEM_BEAM_HAND="$hand" OMP_NUM_THREADS=1 \
  "$(dirname "$exe")/tests/rebar_beam_test" || true) | grep '^beam ' | sed "s/^beam ss2a.prm:/$specimen h $h:/" | tee "$work/comparison.txt"
