#!/usr/bin/env bash
# hot_reload.sh TEXFILTER CHECK_IMAGE WORK_DIR DISPLAY_BASE
# The viewer's hot reload, end to end, on a copy of shaders/ (TEXFILTER_SHADER_SOURCE_DIR):
#   1. hardware.frag is rewritten to include a new probe.glsl that has a syntax error: the
#      viewer must print "probe.glsl:<line>: error" and keep the previous shader running;
#   2. probe.glsl is fixed (it paints everything red): "hardware.frag recompiled and swapped in";
#   3. SIGTERM ends the viewer cleanly (exit 0, no validation message) and its last frame, the
#      --screenshot, must be red: the reloaded shader is the one that ran.
# Exit 77 (skipped) without xvfb-run or without a usable Vulkan device. Run from the source
# tree's root.
set -u
texfilter=$1 check=$2 work=$3 display=$4
source "$(dirname "$0")/common.sh"
rm -rf "$work"
mkdir -p "$work"
cp -r shaders "$work/shaders"
export TEXFILTER_SHADER_SOURCE_DIR="$work/shaders"
export TEXFILTER_TEST_WORK="$work" TEXFILTER_TEST_EXE="$texfilter"

xvfb-run -a -n "$display" -s "-screen 0 1280x1024x24" bash -c '
  set -u
  work=$TEXFILTER_TEST_WORK
  "$TEXFILTER_TEST_EXE" view --scene scenes/plane.toml --width 320 --height 180 --filter hw-trilinear \
    --screenshot "$work/final.png" > "$work/out.log" 2> "$work/err.log" &
  pid=$!
  fail() { echo "FAIL: $*"; kill -TERM $pid 2>/dev/null; wait $pid; echo 1 > "$work/rc"; exit 1; }
  exited() { # the viewer ended by itself: 77 (no usable device) is passed on as a skip
    wait $pid; code=$?
    if [[ $code == 77 ]]; then echo 77 > "$work/rc"; exit 77; fi
    fail "the viewer exited early (exit $code) waiting for \"$1\""
  }
  wait_for() { # pattern file: up to 60 s
    for _ in $(seq 600); do
      grep -q -- "$1" "$2" 2>/dev/null && return 0
      kill -0 $pid 2>/dev/null || exited "$1"
      sleep 0.1
    done
    fail "timed out waiting for \"$1\" in $2"
  }
  wait_for "hot reload on" "$work/out.log"
  sleep 0.5 # let it draw with the built SPIR-V first

  # 1. a compile error in an included file
  printf "// probe.glsl: the hot-reload test s include\nvec4 probeColor() { return vec4(1.0, 0.0, 0.0, 1.0) }\n" \
    > "$work/shaders/probe.glsl"
  { printf "#version 460\n#extension GL_GOOGLE_include_directive : require\n#include \"harness.glsl\"\n";
    printf "#include \"probe.glsl\"\nvoid main() { outColor = probeColor(); outStats = vec2(0.0, kNoLod); }\n"; } \
    > "$work/shaders/hardware.frag.new"
  mv "$work/shaders/hardware.frag.new" "$work/shaders/hardware.frag"
  wait_for "probe.glsl:2: error" "$work/err.log"
  wait_for "hardware.frag failed to compile; the previous shader keeps running" "$work/err.log"
  sleep 0.5 # frames keep coming with the previous shader

  # 2. fixed
  sed -i "s/1.0) }/1.0); }/" "$work/shaders/probe.glsl"
  wait_for "hardware.frag recompiled and swapped in" "$work/out.log"
  sleep 0.5

  # 3. clean exit with the last frame saved
  kill -TERM $pid
  wait $pid
  echo $? > "$work/rc"
'
rc=$(cat "$work/rc" 2>/dev/null || echo none)
echo "--- viewer stdout"; cat "$work/out.log" 2>/dev/null
echo "--- viewer stderr"; cat "$work/err.log" 2>/dev/null
if [[ "$rc" == 77 ]]; then echo "SKIP: no usable Vulkan device"; exit 77; fi
if [[ "$rc" != 0 ]]; then echo "FAIL: texfilter view exited with $rc"; exit 1; fi
exec "$check" "$work/final.png" --size 320x180 --red
