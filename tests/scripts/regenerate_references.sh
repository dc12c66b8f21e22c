#!/usr/bin/env bash
# Rebuilds the reference outputs of the regression scenes ON PURPOSE. This is the
# only way the files tests/scenes/<scene>/history.csv and summary.json change:
# never edit them by hand, never copy them from somewhere else.
#
#   tests/scripts/regenerate_references.sh PATH/TO/rc_fdem [SCENE...]
#
# SCENE: folder names under tests/scenes/ (default: every folder that has a
# history.csv reference, i.e. cantilever struck_bar gmsh_bracket). Each scene runs
# exactly as in its ctest (tests/scripts/run_regression.cmake: --threads 2, in a
# scratch folder); its out/history.csv (and out/breaks.csv, where the scene's folder
# holds a breaks.csv reference) is copied over the reference and the
# deterministic keys of out/summary.json are written to the reference
# summary.json (tests/scripts/summary_keys.cmake). Afterwards, check the change
# with `git diff --stat tests/scenes` and explain it in the commit message.
set -euo pipefail

if [[ $# -lt 1 || ! -x "$1" ]]; then
  echo "usage: $0 PATH/TO/rc_fdem [SCENE...]   (rc_fdem must be a built program)" >&2
  exit 2
fi
app="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"
shift
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
scenes_dir="$(cd "$here/../scenes" && pwd)"
threads=2   # as in tests/app_tests.cmake

if [[ $# -gt 0 ]]; then
  scenes=("$@")
else
  scenes=()
  for d in "$scenes_dir"/*/; do
    [[ -f "$d/history.csv" ]] && scenes+=("$(basename "$d")")
  done
fi

scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT

for scene in "${scenes[@]}"; do
  src="$scenes_dir/$scene"
  if [[ ! -f "$src/scene.prm" ]]; then
    echo "$0: no scene '$scene' ($src/scene.prm)" >&2
    exit 1
  fi
  echo "== $scene"
  mkdir -p "$scratch/$scene/input" "$scratch/$scene/run"
  # the scene and its meshes, without the references
  (cd "$src" && find . -maxdepth 1 -type f ! -name history.csv ! -name summary.json ! -name breaks.csv \
                 -exec cp {} "$scratch/$scene/input/" \;)
  (cd "$scratch/$scene/run" && "$app" --threads "$threads" "$scratch/$scene/input/scene.prm" \
     > "$scratch/$scene/log.txt" 2>&1) || {
    cat "$scratch/$scene/log.txt" >&2
    echo "$0: the run of '$scene' failed; references left as they were" >&2
    exit 1
  }
  out="$scratch/$scene/run/out"
  cp "$out/history.csv" "$src/history.csv"
  # a scene whose references include breaks.csv (the validation regression) gets it too
  if [[ -f "$src/breaks.csv" ]]; then
    cp "$out/breaks.csv" "$src/breaks.csv"
    echo "   $(($(wc -l < "$src/breaks.csv") - 1)) breaks -> $src/breaks.csv"
  fi
  cmake -DIN="$out/summary.json" -DOUT="$src/summary.json" -P "$here/summary_keys.cmake"
  echo "   $(($(wc -l < "$src/history.csv") - 1)) history rows -> $src/history.csv"
  echo "   $(tr -d '\n' < "$src/summary.json")"
done
echo "references regenerated; review with: git diff --stat -- tests/scenes"
