#!/usr/bin/env bash
# Renders every filter on every shipped scene (and a few option variants) at a small size into
# OUT/<scene>/<variant>/<filter>.exr, for before/after checks of changes that must not change any
# render (refactors):
#
#   tools/render-sweep.sh /tmp/before          # on the old commit
#   tools/render-sweep.sh /tmp/after           # on the new one
#   tools/render-sweep.sh --diff /tmp/before /tmp/after   # idiff -fail 0 on every pair
#
#   tools/render-sweep.sh --compare /tmp/before   # the same images, one `compare` of every filter
#                                                 # per scene and variant (a process per 20-odd
#                                                 # renders: many times faster on a busy machine)
#
# Uses build/texfilter as it is (build first). Size: TEXFILTER_SWEEP_SIZE (default 96x54).
# Both modes draw each filter once (compare with --frames 1), so their images can be diffed
# against each other; the ea4838c script has no --compare: copy this one there to use it.
set -euo pipefail
cd "$(dirname "$0")/.."
if [[ ${1:-} == --diff ]]; then
  before=$2 after=$3 bad=0 n=0
  while IFS= read -r -d '' file; do
    rel=${file#"$before"/}
    n=$((n + 1))
    if [[ ! -f $after/$rel ]]; then echo "MISSING $rel"; bad=$((bad + 1)); continue; fi
    if ! idiff -q -fail 0 -failpercent 0 -hardfail 0 "$file" "$after/$rel" >/dev/null 2>&1; then
      echo "DIFFERENT $rel"; bad=$((bad + 1))
    fi
  done < <(find "$before" -name '*.exr' -print0 | sort -z)
  echo "render-sweep: $n images compared, $bad different or missing"
  [[ $bad -eq 0 ]]
  exit
fi
mode=render
if [[ ${1:-} == --compare ]]; then mode=compare; shift; fi
out=${1:?usage: tools/render-sweep.sh [--compare] OUT | --diff BEFORE AFTER}
source tools/env.sh
size=${TEXFILTER_SWEEP_SIZE:-96x54}
w=${size%x*} h=${size#*x}
mapfile -t filters < <(build/texfilter filters | awk '{print $1}')
list=$(IFS=,; echo "${filters[*]}") # every filter, debug-* too ("all" leaves them out)
variants=("default:" "coarse-emulate:--derivs coarse --emulate-lavapipe" "bias:--lod-bias 1.5 --max-aniso 4"
          "affine-gaussian:--affine --pixel-filter gaussian")
for scene in scenes/*.toml tests/gpu/scenes/*.toml; do
  name=$(basename "$scene" .toml)
  for variant in "${variants[@]}"; do
    vname=${variant%%:*} vargs=${variant#*:}
    dir=$out/$name/$vname
    mkdir -p "$dir"
    if [[ $mode == compare ]]; then
      # shellcheck disable=SC2086
      build/texfilter compare --scene "$scene" --filters "$list" --width "$w" --height "$h" --spp 4 --frames 1 \
        --quiet $vargs --out "$dir" 2>"$dir/compare.log" || echo "exit $? $name/$vname" >>"$dir/exits.txt"
      rm -f "$dir"/*.png "$dir/report.json" # the diff reads the .exr files only
      continue
    fi
    for f in "${filters[@]}"; do
      # shellcheck disable=SC2086
      build/texfilter render --scene "$scene" --filter "$f" --width "$w" --height "$h" --spp 4 $vargs \
        --out "$dir/$f.exr" 2>"$dir/$f.log" || echo "exit $? $name/$vname/$f" >>"$dir/exits.txt"
    done
  done
  echo "render-sweep: $name" >&2
done
