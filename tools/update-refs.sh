#!/usr/bin/env bash
# Regenerates every reference image of the image-diff cases (tests/render/<case>/ref/*.exr and
# ref/DRIVER) on the current driver, and prints which references changed. The only way to update
# references: never edit them by hand. Afterwards look at every CHANGED/NEW image (docs/testing.md
# shows how: oiiotool ref.exr -o /tmp/ref.png) before committing it.
#
#   tools/update-refs.sh            # every case with image references
#   tools/update-refs.sh scene-plane scene-tunnel   # only these cases
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset default >/dev/null
cmake --build build --target texfilter_render_case
source tools/env.sh
export TEXFILTER_VALIDATION=1
runner=build/tests/texfilter_render_case
cases=("$@")
if [[ ${#cases[@]} -eq 0 ]]; then
  for file in tests/render/*/case.toml; do
    grep -q '^filters *=' "$file" && cases+=("$(basename "$(dirname "$file")")")
  done
fi
status=0
for name in "${cases[@]}"; do
  dir=tests/render/$name
  [[ -f $dir/case.toml ]] || { echo "update-refs: no case $dir/case.toml" >&2; exit 2; }
  echo "== $name"
  # Known-answer/twin failures are printed but do not stop the update (the references record what
  # the filters render now); a render failure or a validation message does.
  if ! "$runner" "$dir" --update --out "build/tests/render/$name" | grep -E '^(CHANGED|NEW|FAIL|unchanged|case|SKIP:|NOTICE:|device:)'; then
    status=1
  fi
done
echo
echo "changed references (git):"
git status --short -- tests/render/*/ref || true
du -ch tests/render/*/ref/*.exr 2>/dev/null | tail -1 | sed 's/^/total size of the references: /'
exit $status
