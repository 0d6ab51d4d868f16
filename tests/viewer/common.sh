# common.sh — sourced by the viewer test scripts (run_view.sh, hot_reload.sh): exit 77 (CTest:
# skipped) without xvfb-run, else lavapipe (tools/env.sh) with the validation layer on.
# Sets $here to tests/viewer.
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
if ! command -v xvfb-run >/dev/null 2>&1; then
  echo "SKIP: xvfb-run not found (Debian: apt-get install xvfb xauth): the viewer test needs an X server"
  exit 77
fi
source "$here/../../tools/env.sh"
export TEXFILTER_VALIDATION=1
