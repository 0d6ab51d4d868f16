#!/usr/bin/env bash
# run_view.sh TEXFILTER CHECK_IMAGE OUT.png DISPLAY_BASE [view arguments...]
# Runs `texfilter view ... --screenshot OUT.png` under Xvfb with lavapipe and validation on, then
# checks that the screenshot is not blank. Exit 77 (CTest: skipped) without xvfb-run or without a
# usable Vulkan device. Run from the source tree's root (scene paths are relative to it).
set -u
texfilter=$1 check=$2 out=$3 display=$4
shift 4
source "$(dirname "$0")/common.sh"
mkdir -p "$(dirname "$out")"
rm -f "$out" "$out.rc"
# xvfb-run's own exit status also reports its cleanup; keep the viewer's in a file.
xvfb-run -a -n "$display" -s "-screen 0 1280x1024x24" \
  bash -c '"$@"; echo $? > "'"$out.rc"'"' view "$texfilter" view "$@" --screenshot "$out"
rc=$(cat "$out.rc" 2>/dev/null || echo "none")
rm -f "$out.rc"
if [[ "$rc" == 77 ]]; then echo "SKIP: no usable Vulkan device"; exit 77; fi
if [[ "$rc" != 0 ]]; then echo "FAIL: texfilter view exited with $rc"; exit 1; fi
# CHECK_ARGS (environment): extra checks, e.g. "--size 320x180".
exec "$check" "$out" ${CHECK_ARGS:-}
