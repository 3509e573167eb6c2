#!/usr/bin/env bash
# Installs what sinew needs to build and test, from Debian's packages. Idempotent: packages
# already present are skipped, and apt is not touched at all when nothing is missing.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libpugixml-dev libglm-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev
  libepoxy-dev libegl1-mesa-dev libgl1-mesa-dri libegl-mesa0 libpng-dev ffmpeg
  # viewer: window, UI and the X server its smoke test runs under
  libglfw3-dev libimgui-dev libstb-dev xvfb xauth
  # exports and the tools that check them
  libtinygltf-dev blender python3-numpy python3-venv python3-pip
  nodejs  # runs the glTF validator; npm comes with it or from scripts/install-export-tools.sh
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  sudo="sudo"
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
# Wait for another apt (a second build, an unattended upgrade) instead of failing on its lock.
apt=(apt-get -o DPkg::Lock::Timeout=900 -qq)
$sudo "${apt[@]}" update
$sudo "${apt[@]}" install -y --no-install-recommends "${missing[@]}"
