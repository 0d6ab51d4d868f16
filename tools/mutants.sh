#!/usr/bin/env bash
# The mutant experiment of docs/testing.md ("What catches a wrong formula on another driver"):
# applies each deliberately wrong shader change of tools/mutants/*.patch alone and lists the tests
# that fail, with every stored reference image out of the way, as on a driver the references were
# not made with. Nothing in the tracked tree is touched:
#   - each patch is applied to a temporary copy of shaders/, compiled with glslc (the flags of the
#     top-level CMakeLists.txt) into a temporary folder that TEXFILTER_SHADER_DIR points at;
#   - the render cases run from temporary copies of tests/render/<case>/ without their ref/
#     folders (so their image comparisons skip), through a copy of build/tests' CTest file with
#     the case folders (and --out) rewritten to the copies.
# It first runs the same tests unmutated: they must all pass, or the experiment means nothing.
# use: tools/mutants.sh                      # every mutant (about 2 minutes each on lavapipe)
# use: tools/mutants.sh lod-offset ...       # some (names are tools/mutants/<name>.patch)
# use: MUTANT_TESTS='-L gpu -E viewer' tools/mutants.sh   # another ctest selection (default below)
# Prints one line per mutant, "<name>: <failing tests>" (or "SURVIVED"), and exits 1 when any
# mutant survives or the unmutated run fails.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
tools/build.sh >/dev/null
source tools/env.sh
export TEXFILTER_VALIDATION=1
# The tests that compare a filter with a known answer: CPU references, the ray-cast truth, probes,
# twins, spec bounds, quality. Left out for time (about 7 minutes more per mutant on lavapipe):
# the image cases (they skip without ref/), the NaN/Inf sweeps (hw-scenes, all-scenes,
# degenerate), determinism, stochastic, the CLI, sequence and the viewer.
selection=(${MUTANT_TESTS:--L reference|truth|probe|twin|bounds|quality})

names=("$@")
if [[ ${#names[@]} -eq 0 ]]; then
  for patch in tools/mutants/*.patch; do names+=("$(basename "$patch" .patch)"); done
fi
for name in "${names[@]}"; do
  [[ -f tools/mutants/$name.patch ]] || { echo "mutants.sh: no tools/mutants/$name.patch" >&2; exit 2; }
done

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/cases" "$tmp/out" "$tmp/ctest"
for dir in tests/render/*/; do
  case=$(basename "$dir")
  mkdir -p "$tmp/cases/$case"
  find "$dir" -maxdepth 1 -type f -exec cp {} "$tmp/cases/$case/" \;
done
sed -e "s#$root/tests/render/#$tmp/cases/#g" -e "s#$root/build/tests/render/#$tmp/out/#g" \
  build/tests/CTestTestfile.cmake >"$tmp/ctest/CTestTestfile.cmake"

# Compiles shaders/ with the patch applied (none for "") into $tmp/spv-<label>.
compile() {
  local label=$1 patch=$2 src="$tmp/src-$1" spv="$tmp/spv-$1"
  mkdir -p "$src" "$spv"
  cp -r shaders "$src/"
  if [[ -n $patch ]]; then patch -s -p1 --fuzz=0 -d "$src" <"$patch"; fi
  for shader in "$src"/shaders/*.vert "$src"/shaders/*.frag "$src"/shaders/*.comp; do
    glslc --target-env=vulkan1.2 -O -Werror -I "$src/shaders" -I "$src/shaders/include" \
      -o "$spv/$(basename "$shader").spv" "$shader"
  done
}

# Runs the selection with the shaders of $tmp/spv-<label>; prints the failing tests' names.
failing() {
  local label=$1
  rm -rf "${tmp:?}/out"; mkdir -p "$tmp/out"
  TEXFILTER_SHADER_DIR="$tmp/spv-$label" ctest --test-dir "$tmp/ctest" -j2 "${selection[@]}" \
    >"$tmp/log-$label" 2>&1 || true
  # ctest's summary: "The following tests FAILED:", then one "<n> - <name> (<why>)" line each
  sed -n '/^The following tests FAILED:/,$s/^[[:space:]]*[0-9][0-9]* - \([^ ]*\) (.*/\1/p' \
    "$tmp/log-$label" | sort | paste -sd' '
  grep -E '^[0-9]+% tests passed|Total Test time' "$tmp/log-$label" >&2 || true
}

compile none ""
baseline=$(failing none)
if [[ -n $baseline ]] || ! grep -q '100% tests passed' "$tmp/log-none"; then
  echo "mutants.sh: the unmutated shaders fail: ${baseline:-see below}" >&2
  tail -n 30 "$tmp/log-none" >&2
  exit 1
fi
echo "unmutated: every selected test passes (image comparisons skipped: no ref/)"

survived=0
for name in "${names[@]}"; do
  compile "$name" "tools/mutants/$name.patch"
  failed=$(failing "$name")
  echo "$name ($(head -n 1 "tools/mutants/$name.patch")): ${failed:-SURVIVED}"
  [[ -n $failed ]] || survived=1
done
exit $survived
