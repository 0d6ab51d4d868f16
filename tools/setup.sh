#!/usr/bin/env bash
# Installs the Debian packages texfilter needs (docs/architecture.md, "Dependencies").
# Non-interactive and idempotent: runs apt-get only when a package is missing.
set -euo pipefail

PACKAGES=(
  cmake ninja-build g++ pkg-config
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers vulkan-tools
  glslang-tools glslc glslang-dev
  libglfw3-dev xvfb xauth
  libglm-dev
  libopenimageio-dev openimageio-tools fonts-dejavu-core
  libtomlplusplus-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev
  python3
  python3-matplotlib
  chromium
  libassimp-dev assimp-testmodels
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  SUDO=""
  if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all packages present" >&2
fi
