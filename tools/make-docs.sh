#!/usr/bin/env bash
# Remakes the README's pictures (docs/*.png) and its generated tables (results, benchmark) from
# fresh runs on this machine's default device (lavapipe). Look at every picture before committing.
#   tools/make-docs.sh            everything
#   tools/make-docs.sh --no-bench pictures and the results table only
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build.sh >/dev/null
source tools/env.sh
tf=build/texfilter
work=out/docs
mkdir -p "$work" docs

# The main job: compare every filter on the default scene; its sheet and results table.
$tf compare --scene scenes/plane.toml --out "$work/plane" --filters all,debug-lod,debug-aniso,debug-cost --quiet
python3 tools/results-table.py "$work/plane/report.json" --replace README.md
# Its report page (docs/report.md) in headless Chromium: hw-trilinear split against the truth at 2x.
python3 tools/headless.py screenshot "$work/plane/index.html#hw-trilinear" docs/plane-report.png --size 1400x740 --keys "s + +"
# The README's picture: the same comparison for the filters that tell the story (a small file).
key=hw-nearest,hw-trilinear,hw-aniso16,trilinear,ripmap,ewa,ewa-approx
$tf compare --scene scenes/plane.toml --out "$work/plane-key" --filters $key --quiet
oiiotool "$work/plane-key/sheet.png" --fit 900x0 -o docs/plane-sheet.png

# Error against cost (compare's pareto.png) on plane and tunnel, and plane's ranking under both
# truths (the Gaussian truth's EWA radius follows it: docs/filters.md).
oiiotool "$work/plane/pareto.png" --fit 800x0 -o docs/plane-pareto.png
$tf compare --scene scenes/tunnel.toml --out "$work/tunnel" --filters all --quiet
oiiotool "$work/tunnel/pareto.png" --fit 800x0 -o docs/tunnel-pareto.png
$tf compare --scene scenes/plane.toml --out "$work/plane-gaussian" --filters all --pixel-filter gaussian --quiet
python3 tools/results-table.py --ranking "$work/plane/report.json" "$work/plane-gaussian/report.json" |
  python3 tools/mdblock.py README.md ranking

# D toward the horizon, and the anisotropy ratio.
oiiotool "$work/plane/debug-lod.png" "$work/plane/debug-aniso.png" --mosaic 2x1 --fit 900x0 -o docs/plane-debug.png

# Why interpolation must be perspective-correct: the same quad, affine vs perspective-correct uv.
$tf render --scene scenes/perspective.toml --filter trilinear --out "$work/perspective.png" --width 640 --height 360
$tf render --scene scenes/perspective.toml --filter trilinear --out "$work/perspective-affine.png" --width 640 --height 360 --affine
oiiotool "$work/perspective.png" "$work/perspective-affine.png" --mosaic 2x1 -o docs/perspective.png

# Where the ripmap falls back to blur: diagonal anisotropy (rotated-plane), ripmap vs ewa.
$tf compare --scene scenes/rotated-plane.toml --out "$work/rotated" --filters ripmap,ewa,hw-trilinear --width 640 --height 360 --quiet
oiiotool "$work/rotated/ripmap.png" "$work/rotated/ewa.png" "$work/rotated/ripmap.err.png" "$work/rotated/ewa.err.png" \
  --mosaic 2x2 --fit 800x0 -o docs/rotated-ripmap.png
python3 tools/results-table.py "$work/rotated/report.json" > "$work/rotated/table.md"
python3 tools/mdblock.py README.md rotated < "$work/rotated/table.md"

# Bicubic magnification on magnify: bilinear's diamonds at the texel corners, gone under the
# B-spline; Catmull-Rom keeps the contrast (crops of the image's middle, left to right).
bicubic=hw-bilinear,bicubic-exact,bicubic-bspline,bicubic-catmull-rom,bicubic-catmull-rom-exact,smart-bicubic
$tf compare --scene scenes/magnify.toml --out "$work/magnify" --filters "$bicubic" --width 640 --height 360 --quiet
crop=(--cut 240x160+200+100)
oiiotool "$work/magnify/hw-bilinear.png" "${crop[@]}" "$work/magnify/bicubic-bspline.png" "${crop[@]}" \
  "$work/magnify/bicubic-catmull-rom.png" "${crop[@]}" --mosaic 3x1 -o docs/magnify-bicubic.png
python3 tools/results-table.py "$work/magnify/report.json" > "$work/magnify/table.md"
python3 tools/mdblock.py README.md magnify < "$work/magnify/table.md"

# Real assets (Debian assimp-testmodels): the glTF box's own texture under the key filters, and the
# photographic ground's ranking against plane's (docs/scenes.md, "Real assets").
$tf compare --scene scenes/box-gltf.toml --out "$work/box-gltf" --filters $key --width 640 --height 360 --quiet
oiiotool "$work/box-gltf/sheet.png" --fit 900x0 -o docs/box-gltf-sheet.png
$tf compare --scene scenes/ground-photo.toml --out "$work/ground-photo" --filters $key --width 640 --height 360 --quiet
python3 tools/results-table.py "$work/ground-photo/report.json" | python3 tools/mdblock.py docs/scenes.md ground-photo

# Motion (docs/sequence.md): plane-dolly's 32 frames, the strip (README), the flicker bars and the
# results tables of plane-dolly and tunnel-fly.
motion=hw-nearest,hw-trilinear,hw-aniso16,trilinear,ewa
$tf sequence --scene scenes/plane-dolly.toml --out "$work/plane-dolly" --filters $motion --spp 8 --quiet
oiiotool "$work/plane-dolly/strip.png" --fit 800x0 -o docs/plane-dolly-strip.png
cp "$work/plane-dolly/flicker.png" docs/plane-dolly-flicker.png
python3 tools/results-table.py "$work/plane-dolly/report.json" | python3 tools/mdblock.py docs/sequence.md plane-dolly
$tf sequence --scene scenes/tunnel-fly.toml --out "$work/tunnel-fly" --filters $motion --spp 8 --quiet
python3 tools/results-table.py "$work/tunnel-fly/report.json" | python3 tools/mdblock.py docs/sequence.md tunnel-fly

# Stochastic filtering (docs/stochastic.md): stf-trilinear's mean over frames per noise kind.
$tf converge --scene scenes/plane.toml --filter stf-trilinear --out "$work/converge" --width 640 --height 360 --frames 256 --spp 8 --quiet
cp "$work/converge/converge.png" docs/plane-converge.png

if [[ "${1:-}" != "--no-bench" ]]; then
  $tf bench --scene scenes/plane.toml --aniso-sweep > "$work/bench.md"
  python3 tools/mdblock.py README.md bench < "$work/bench.md"
  $tf bench --scene scenes/magnify.toml --filters "${bicubic#hw-bilinear,},bilinear" > "$work/bench-bicubic.md"
  python3 tools/mdblock.py README.md bench-bicubic < "$work/bench-bicubic.md"
fi
echo "make-docs: updated docs/*.png and the generated blocks of README.md and docs/sequence.md; look at them before committing" >&2
