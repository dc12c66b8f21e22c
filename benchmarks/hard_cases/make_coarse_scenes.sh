#!/usr/bin/env bash
# Writes the coarse 600 kg hard cases of the stability suite (tests/scenes/hard_600kg_*):
# make_scene.py's Toronto beams on 50 mm rectangle meshes, drop-weight Mass = 600 kg with
# its block made 300 x 569 mm (the same density, as heavy_impact.sh does), to 60 ms; and
# SS1a's beam without its stirrups (make_scene.py --no-stirrups).
# usage: benchmarks/hard_cases/make_coarse_scenes.sh
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
scenes="$here/../../tests/scenes"
preface() {
  cat <<TEXT
# Stability hard case (tests/app_tests.cmake, label stability; doc/verification_stability.md 4):
# the scene below with a 600 kg drop-weight (block 300 x 569 mm, the same density) instead of
# the 211 kg one its header describes$1, to 60 ms. Written by
# benchmarks/hard_cases/make_coarse_scenes.sh; do not edit by hand.
TEXT
}
# tests run without the crack pictures (app.pictures.* test them)
pictures_off="s|  set History interval = .*|&\\n  set Crack pictures = false  # tests run without the pictures (app.pictures.* test them)|"
# The hard cases run at half dt_critical, where their residual bound (2e-3) was stated: the
# residual grows about as dt^1.7 (20 m/s, 1.72e5 Pa s: 1.72e-3 at 0.5, 3.47e-3 at the Toronto
# scenes' 0.75), so the bound holds at one stated fraction; stability at 0.75-1.0 is what
# app.validation.time_step_study and benchmarks/time_step_limit/scan.py show.
half_dt="s|  set Safety factor = .*|  set Safety factor = 0.5|"
for beam in SS1a SS2a SS3a no_stirrups; do
  specimen=$beam; stirrups=; note=
  [ "$beam" = no_stirrups ] && { specimen=SS1a; stirrups=--no-stirrups; note=", and no stirrups"; }
  name="${beam,,}"
  mkdir -p "$scenes/hard_600kg_$name"
  { preface "$note"
    python3 "$here/../saatci_impact/make_scene.py" --structured --element-size 0.05 $stirrups "$specimen" 0.01 0.06 \
            "${name}_600kg_coarse" |
    sed -e "s|set Directory        = .*|set Directory        = out|" \
        -e "$pictures_off" -e "$half_dt" \
        -e "s|set Mass\( *\)= 211|set Mass\1= 600|" \
        -e "s|Upper right corner = 0.15, 0.661|Upper right corner = 0.15, 1.030|"
  } > "$scenes/hard_600kg_$name/scene.prm"
  grep -q "set Mass *= 600" "$scenes/hard_600kg_$name/scene.prm"
done
# The fast impacts: SS2a's own 211 kg drop-weight (the generator's first impact, so only the
# speed and the end time differ from make_scene.py's scene) at 20 and 50 m/s, to 15 and 10 ms.
for speed in 20 50; do
  case $speed in 20) end=0.015 ;; 50) end=0.010 ;; esac
  mkdir -p "$scenes/hard_fast_ss2a_${speed}ms"
  { cat <<TEXT
# Stability hard case (tests/app_tests.cmake, label stability; doc/verification_stability.md 4):
# the scene below with its 211 kg drop-weight at $speed m/s instead of 8.0 m/s, to $end s. Written by
# benchmarks/hard_cases/make_coarse_scenes.sh; do not edit by hand.
TEXT
    python3 "$here/../saatci_impact/make_scene.py" --structured --element-size 0.05 SS2a 0.01 "$end" \
            "ss2a_${speed}ms_coarse" |
    sed -e "s|set Directory        = .*|set Directory        = out|" \
        -e "$pictures_off" -e "$half_dt" \
        -e "s|set Initial velocity = 0; -8\$|set Initial velocity = 0; -$speed|"
  } > "$scenes/hard_fast_ss2a_${speed}ms/scene.prm"
  grep -q "set Initial velocity = 0; -$speed\$" "$scenes/hard_fast_ss2a_${speed}ms/scene.prm"
done
# The validation regression (tests/app_tests.cmake, label validation; doc/validation_impact.md):
# SS2a's first impact on the same 50 mm rectangles, to 3 ms, with breaks.csv compared too.
mkdir -p "$scenes/validation_ss2a_coarse"
{ cat <<TEXT
# Validation regression (tests/app_tests.cmake, label validation; doc/validation_impact.md):
# the scene below to 3 ms, its history.csv, breaks.csv and summary against the references
# beside it (tests/scripts/regenerate_references.sh). Written by
# benchmarks/hard_cases/make_coarse_scenes.sh; do not edit by hand.
TEXT
  python3 "$here/../saatci_impact/make_scene.py" --structured --element-size 0.05 SS2a 0.01 0.003 \
          "ss2a_coarse_validation" |
  sed -e "s|set Directory        = .*|set Directory        = out|" -e "$pictures_off"
} > "$scenes/validation_ss2a_coarse/scene.prm"
