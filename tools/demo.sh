#!/usr/bin/env bash
# The README's demo command: set up, build, and compare every filter on the default scene.
# TEXFILTER_DEVICE=NAME runs on the Vulkan device whose name contains NAME instead of lavapipe.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
tools/build.sh
source tools/env.sh
scene="${1:-scenes/plane.toml}"
name="$(basename "$scene" .toml)"
device=()
if [[ -n "${TEXFILTER_DEVICE:-}" ]]; then device=(--device "$TEXFILTER_DEVICE"); fi
build/texfilter "${device[@]}" compare --scene "$scene" --out "out/$name" --filters all
echo "demo: wrote out/$name; open the report in a browser (it works from the file system, no network):" >&2
echo "$(pwd)/out/$name/index.html"
