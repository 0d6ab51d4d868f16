#!/usr/bin/env bash
# The README's test command: set up, build, and run every test with validation on.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
tools/build.sh
source tools/env.sh
export TEXFILTER_VALIDATION=1
ctest --preset default -j2 "$@"
