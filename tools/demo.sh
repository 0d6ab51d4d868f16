#!/usr/bin/env bash
# The README's demo command: set up, build, and compare every filter on the default scene.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
tools/build.sh
source tools/env.sh
scene="${1:-scenes/plane.toml}"
name="$(basename "$scene" .toml)"
build/texfilter compare --scene "$scene" --out "out/$name" --filters all
echo "demo: wrote out/$name (open out/$name/sheet.png)" >&2
