# common.sh — sourced by hostile.sh and full_disk.sh with TEXFILTER SOURCE_DIR as $1 $2: sets $exe
# and $src, selects lavapipe with the validation layer on (tools/env.sh), and exits 77 (CTest:
# skipped) when texfilter finds no usable Vulkan device.
exe=$1
src=$2
source "$src/tools/env.sh"
export TEXFILTER_VALIDATION=1
if ! "$exe" info >/dev/null 2>&1; then
  echo "SKIP: 'texfilter info' failed: no usable Vulkan device"
  exit 77
fi
