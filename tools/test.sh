#!/usr/bin/env bash
# The README's test command: set up, build, and run every test with validation on.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
tools/build.sh
source tools/env.sh
export TEXFILTER_VALIDATION=1
# Without a usable Vulkan device (or without the validation layer) every GPU test would skip and
# the run would still go green: fail here instead. (`ctest -L unit` needs no device.)
device=()
if [[ -n "${TEXFILTER_DEVICE:-}" ]]; then device=(--device "$TEXFILTER_DEVICE"); fi
rc=0
build/texfilter info "${device[@]}" >/dev/null || rc=$?
if [[ $rc -ne 0 ]]; then
  echo "test.sh: 'texfilter info' failed (exit $rc): no usable Vulkan device, or the validation" \
       "layer is missing (Debian: mesa-vulkan-drivers, vulkan-validationlayers); the GPU tests" \
       "cannot run. For the device-free tests only: ctest --preset unit" >&2
  exit 1
fi
ctest --preset default -j2 "$@"

# The same host built with AddressSanitizer + UndefinedBehaviorSanitizer (preset asan, build-asan/,
# without the viewer: docs/testing.md, "Sanitizers"): its unit and command-line tests, the fuzz
# test with fewer mutants. Only what those tests run is built.
echo "test.sh: sanitizer build (preset asan): unit and command-line tests" >&2
cmake --preset asan >/dev/null
cmake --build --preset asan --target texfilter texfilter_unit_tests texfilter_command_tests texfilter_fuzz_cli \
  texfilter_gpu_tests
ctest --preset asan -j2
