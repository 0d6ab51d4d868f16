#!/usr/bin/env bash
# full_disk.sh TEXFILTER SOURCE_DIR — outputs on a full file system (a 256 KiB tmpfs mounted for
# the test): render's PNG and EXR and compare's and sequence's DIR must fail with exit 1 and a
# message naming the file (in DIR, not in the staging folder) and "No space left on device",
# leaving no file, no temporary and no folder behind.
# Exit 77 (skipped) where the test may not mount (not root, or no mount namespace: unshare -m).
set -uo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
# The mount lives in a private mount namespace (unshare -m), so it vanishes with the test even if
# it is killed; re-run this script inside it.
if [[ -z ${TEXFILTER_IN_MOUNT_NS:-} ]]; then
  if [[ $(id -u) -ne 0 ]] || ! unshare -m true 2>/dev/null; then
    echo "SKIP: mounting a small tmpfs needs root and 'unshare -m' (util-linux); running as uid $(id -u)"
    exit 77
  fi
  TEXFILTER_IN_MOUNT_NS=1 exec unshare -m --propagation private bash "$0" "$@"
fi
disk=$(mktemp -d "${TMPDIR:-/tmp}/texfilter-full.XXXXXX")
trap 'umount "$disk" 2>/dev/null; rmdir "$disk"' EXIT
if ! mount -t tmpfs -o size=256k tmpfs "$disk"; then
  echo "SKIP: cannot mount a tmpfs at $disk"
  exit 77
fi
failures=0
# 256 KiB holds the compare report but not a 1280 x 720 PNG of the tunnel scene (about 1 MiB).
scene="$src/scenes/tunnel.toml"
check() { # NAME CODE OUTPUT PATH...
  local name=$1 code=$2 out=$3
  shift 3
  if [[ $code -ne 1 ]] || ! grep -q "No space left on device" <<<"$out" || ! grep -q "^texfilter: $disk/" <<<"$out"; then
    echo "FAIL: $name: exit $code (want 1 and 'No space left on device'):"
    echo "$out" | sed 's/^/    /'
    failures=$((failures + 1))
  else
    echo "ok: exit $code: $(head -n1 <<<"$out")"
  fi
  if grep -q "staging" <<<"$out"; then
    echo "FAIL: $name: the message names a temporary instead of the path asked for:"
    echo "$out" | sed 's/^/    /'
    failures=$((failures + 1))
  fi
  left=$(find "$disk" -mindepth 1 | tr '\n' ' ')
  if [[ -n $left ]]; then
    echo "FAIL: $name left on the full disk: $left"
    failures=$((failures + 1))
    rm -rf "${disk:?}"/* "$disk"/.[!.]* 2>/dev/null
  fi
}
for ext in png exr; do
  out=$(timeout 60 "$exe" render --scene "$scene" --filter hw-trilinear --out "$disk/image.$ext" 2>&1)
  check "$disk/image.$ext" $? "$out"
done
out=$(timeout 120 "$exe" compare --scene "$scene" --width 640 --height 360 --spp 2 --filters hw-trilinear --quiet \
  --out "$disk/cmp" 2>&1)
check "$disk/cmp" $? "$out"
grep -q "^texfilter: $disk/cmp/" <<<"$out" || { echo "FAIL: compare's message does not name a file in $disk/cmp"; failures=$((failures + 1)); }
out=$(timeout 120 "$exe" sequence --scene "$scene" --spp 2 --frames 2 --filters hw-trilinear --quiet --out "$disk/seq" 2>&1)
check "$disk/seq" $? "$out"
grep -q "^texfilter: $disk/seq/" <<<"$out" || { echo "FAIL: sequence's message does not name a file in $disk/seq"; failures=$((failures + 1)); }
[[ $failures -eq 0 ]] || { echo "$failures case(s) failed"; exit 1; }
echo "all full-disk cases passed"
