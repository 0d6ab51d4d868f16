#!/usr/bin/env bash
# hostile.sh TEXFILTER SOURCE_DIR — the command line against hostile input (docs/testing.md,
# "Hostile input"): every case must end within seconds with its documented exit code, a message
# naming the input, and no file or folder left behind. Exit 77 (skipped) without a Vulkan device.
set -uo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

work=$(mktemp -d "${TMPDIR:-/tmp}/texfilter-hostile.XXXXXX")
trap 'rm -rf "$work"' EXIT
failures=0

# expect CODE PATTERN ARGS...: runs texfilter ARGS (20 s at most, or $limit s), wants exit CODE and
# PATTERN (an extended regex) in what it printed.
expect() {
  local want=$1 pattern=$2
  shift 2
  local out code
  out=$(timeout "${limit:-20}" "$exe" "$@" 2>&1)
  code=$?
  if [[ $code -ne $want ]] || ! grep -Eq -- "$pattern" <<<"$out"; then
    echo "FAIL: texfilter $* -> exit $code (want $want, output matching '$pattern'):"
    echo "$out" | sed 's/^/    /'
    failures=$((failures + 1))
  else
    echo "ok: exit $code: $(head -n1 <<<"$out")"
  fi
}

# absent PATH...: nothing may exist there (no partial file, no empty folder).
absent() {
  for p in "$@"; do
    if [[ -e $p ]]; then
      echo "FAIL: $p was left behind"
      failures=$((failures + 1))
    fi
  done
}

# A PNG of 69 bytes whose header (with a valid CRC) claims W x H RGB pixels (crc32: ISO 3309, as
# PNG specifies; IDAT holds 4 zero bytes).
be32() { printf '\\x%02x\\x%02x\\x%02x\\x%02x' $(($1 >> 24 & 255)) $(($1 >> 16 & 255)) $(($1 >> 8 & 255)) $(($1 & 255)); }
crc32() { # of the bytes on stdin
  local crc=$((0xFFFFFFFF)) byte k
  for byte in $(od -An -tu1 -v); do
    crc=$((crc ^ byte))
    for k in 1 2 3 4 5 6 7 8; do crc=$(((crc >> 1) ^ (0xEDB88320 & -(crc & 1)))); done
  done
  echo $((crc ^ 0xFFFFFFFF))
}
chunk() { # TYPE DATA-ESCAPES LENGTH
  local body="$1$2"
  printf "$(be32 "$3")%s$2$(be32 "$(printf "$body" | crc32)")" "$1"
}
png_claiming() {
  local ihdr="$(be32 "$1")$(be32 "$2")\\x08\\x02\\x00\\x00\\x00"
  printf '\x89PNG\r\n\x1a\n'
  chunk IHDR "$ihdr" 13
  chunk IDAT '\x78\x9c\x63\x60\x60\x60\x00\x00\x00\x04\x00\x01' 12
  chunk IEND '' 0
}

# A scene on a texture file PATH (relative to the scene), written to $work/NAME.toml.
texture_scene() {
  sed -e '/^\[texture\]/,/^\[\[mesh\]\]/{/^kind = /c kind = "file"\npath = "'"$2"'"
/^size = /d;/^squares = /d}' "$src/scenes/magnify.toml" >"$work/$1.toml"
}
small=(--width 32 --height 18)

echo "== images whose header claims a huge size (checked before allocating)"
png_claiming 100000 100000 >"$work/huge.png"
[[ $(stat -c %s "$work/huge.png") -eq 69 ]] || { echo "FAIL: huge.png is not 69 bytes"; failures=$((failures + 1)); }
texture_scene huge huge.png
expect 2 "huge.png: the header describes a 100000 x 100000 image" \
  render --scene "$work/huge.toml" --filter hw-trilinear "${small[@]}" --out "$work/huge-out.png"
absent "$work/huge-out.png"
png_claiming 30000 30000 >"$work/big.png"
texture_scene big big.png
expect 2 "big.png: the header describes a 30000 x 30000 image.*1 to 8192 pixels" \
  render --scene "$work/big.toml" --filter hw-trilinear "${small[@]}" --out "$work/big-out.png"
# compare fails on the texture after the scene loaded: no DIR, not even an empty one.
expect 2 "huge.png: the header describes" \
  compare --scene "$work/huge.toml" "${small[@]}" --spp 1 --filters hw-nearest --out "$work/cmp-huge/sub"
absent "$work/cmp-huge"

echo "== special files as scene or texture (refused before opening: a FIFO would block)"
mkfifo "$work/fifo.toml" "$work/fifo.png"
expect 2 "fifo.toml: is a FIFO \(named pipe\), not a scene file" \
  render --scene "$work/fifo.toml" --filter hw-nearest --out "$work/x.png"
expect 2 "^texfilter: /dev/zero: is a device, not a scene file" \
  render --scene /dev/zero --filter hw-nearest --out "$work/x.png"
expect 2 "$work: is a folder, not a scene file" \
  render --scene "$work" --filter hw-nearest --out "$work/x.png"
texture_scene fifo-texture fifo.png
expect 2 "fifo-texture.toml:[0-9]+: \[texture\] path = \"fifo.png\": .*fifo.png: is a FIFO" \
  render --scene "$work/fifo-texture.toml" --filter hw-nearest --out "$work/x.png"
texture_scene dev-texture /dev/zero
expect 2 "dev-texture.toml:[0-9]+: \[texture\] path = \"/dev/zero\": /dev/zero: is a device, not a texture file" \
  render --scene "$work/dev-texture.toml" --filter hw-nearest --out "$work/x.png"
mkdir "$work/folder.png"
texture_scene dir-texture folder.png
expect 2 "folder.png: is a folder, not a texture file" \
  render --scene "$work/dir-texture.toml" --filter hw-nearest --out "$work/x.png"
head -c $((2 * 1024 * 1024)) /dev/zero | tr '\0' '#' >"$work/long.toml"
expect 2 "long.toml: scene file larger than 1048576 bytes" \
  render --scene "$work/long.toml" --filter hw-nearest --out "$work/x.png"
absent "$work/x.png"

echo "== options and commands"
expect 2 "--lod-bias: nan: expected a finite number" \
  render --scene "$src/scenes/magnify.toml" --filter hw-nearest --lod-bias nan --out "$work/x.png"
expect 2 "--max-aniso: nan: expected a finite number" \
  render --scene "$src/scenes/magnify.toml" --filter hw-nearest --max-aniso nan --out "$work/x.png"
expect 2 "--max-aniso: inf: expected a finite number" \
  compare --scene "$src/scenes/magnify.toml" --max-aniso inf --out "$work/cmp-nan"
expect 2 "--ewa-radius: nan: expected a finite number" \
  render --scene "$src/scenes/magnify.toml" --filter ewa --ewa-radius nan --out "$work/x.png"
expect 2 "--ewa-radius: -1: expected a finite number in \[0.05" \
  compare --scene "$src/scenes/magnify.toml" --filters ewa --ewa-radius -1 --out "$work/cmp-nan"
expect 2 "--ema: nan: expected a finite number" \
  render --scene "$src/scenes/magnify.toml" --filter stf-bilinear --accumulate 2 --ema nan --out "$work/x.png"
expect 2 "unknown command 'rendr' \(commands: .*render.*compare" rendr --scene x
expect 2 "a command is required \(commands: .*render" --device lavapipe
absent "$work/x.png" "$work/cmp-nan"

echo "== cameras and geometry the renderer cannot use"
camera_scene() { # NAME SED-SCRIPT: plane.toml edited
  sed -e "$2" "$src/scenes/plane.toml" >"$work/$1.toml"
}
camera_scene close-eye 's/^eye = .*/eye = [1e-30, 0.0, 0.0]/;s/^target = .*/target = [0.0, 0.0, 0.0]/'
expect 2 "close-eye.toml:[0-9]+: \[camera\] target = .*does not normalise" \
  render --scene "$work/close-eye.toml" --filter hw-nearest "${small[@]}" --out "$work/x.png"
camera_scene tiny-fov 's/^fov_y_deg = .*/fov_y_deg = 1e-37/'
expect 2 "tiny-fov.toml:[0-9]+: \[camera\] fov_y_deg = .*scale 1 / tan\(fov_y_deg / 2\) is not a finite" \
  render --scene "$work/tiny-fov.toml" --filter hw-nearest "${small[@]}" --out "$work/x.png"
camera_scene huge-plane 's/^size = 160.0/size = 1e7/'
expect 2 "huge-plane.toml:[0-9]+: \[\[mesh]] #1 \(\"plane\"\): reaches 7.07e\+06 from the origin" \
  render --scene "$work/huge-plane.toml" --filter hw-nearest "${small[@]}" --out "$work/x.png"
# A camera that sees no mesh renders only the background: not a result.
camera_scene away 's/^target = .*/target = [0.0, 50.0, 0.0]/'
expect 2 "away.toml: no pixel shows the scene: the camera sees none of its meshes" \
  render --scene "$work/away.toml" --filter hw-trilinear "${small[@]}" --out "$work/x.png"
absent "$work/x.png"

echo "== device memory: a 16384 x 16384 image is said to be too large for this device, with sizes"
expect 2 "out of device memory: .*16384x16384.*(GiB|MiB).*(allows at most|the heap has)" \
  render --scene "$src/scenes/magnify.toml" --filter hw-nearest --width 16384 --height 16384 --out "$work/x.png"
absent "$work/x.png"

echo "== compare publishes all or nothing"
mkdir -p "$work/cmp/sheet.png"
echo "the user's" >"$work/cmp/notes.txt"
expect 2 "sheet.png: is a folder where a file is to be written; nothing was published" \
  compare --scene "$src/scenes/magnify.toml" "${small[@]}" --spp 1 --filters hw-nearest,nearest --quiet --out "$work/cmp"
left=$(cd "$work/cmp" && find . -mindepth 1 | sort | tr '\n' ' ')
if [[ $left != "./notes.txt ./sheet.png " ]]; then
  echo "FAIL: compare moved files in despite the folder in the way: $left"
  failures=$((failures + 1))
fi
# sequence publishes the same way: a folder named report.json in DIR stops it before anything moves.
# It fails only at the end, after its plots (python3-matplotlib: seconds, more on a loaded machine).
mkdir -p "$work/seq/report.json"
limit=120 expect 2 "report.json: is a folder where a file is to be written; nothing was published" \
  sequence --scene "$src/scenes/plane.toml" "${small[@]}" --spp 1 --frames 2 --filters hw-nearest --quiet --out "$work/seq"
left=$(cd "$work/seq" && find . -mindepth 1 | sort | tr '\n' ' ')
if [[ $left != "./report.json " ]]; then
  echo "FAIL: sequence moved files in despite the folder in the way: $left"
  failures=$((failures + 1))
fi
expect 2 "huge.png: the header describes" \
  sequence --scene "$work/huge.toml" "${small[@]}" --frames 2 --filters hw-nearest --out "$work/seq-huge/sub"
absent "$work/seq-huge"
# No device: nothing at DIR.
expect 77 "no usable Vulkan device" \
  compare --device no-such-device --scene "$src/scenes/magnify.toml" "${small[@]}" --out "$work/cmp-nodev"
absent "$work/cmp-nodev"

if [[ $failures -ne 0 ]]; then
  echo "$failures case(s) failed"
  exit 1
fi
echo "all hostile-input cases passed"
