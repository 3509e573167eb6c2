#!/usr/bin/env bash
# Installs what sinew needs, from Debian's packages, by purpose:
#   install-deps.sh run    building sinew (libraries and the sinew tool) and running the viewer
#   install-deps.sh test   that, and the tools the tests check against (the default)
#   install-deps.sh fuzz   building sinew, and clang with libFuzzer's runtime (scripts/fuzz.sh)
#   install-deps.sh list run|test|fuzz   prints the packages instead
# `make run` calls the first, `make test` (and `make asan`, `make bench`) the second. Idempotent:
# packages already present are skipped, and apt is not touched at all when nothing is missing.
set -euo pipefail

run_packages=(
  build-essential cmake ninja-build pkg-config
  # the libraries: glm (public), pugixml and nlohmann-json (io), epoxy (render)
  libglm-dev libpugixml-dev nlohmann-json3-dev libepoxy-dev
  # the sinew tool: its options, headless EGL pictures, PNG, video and GIF output
  libcli11-dev libegl1-mesa-dev libgl1-mesa-dri libegl-mesa0 libpng-dev ffmpeg
  # the viewer: window and UI
  libglfw3-dev libimgui-dev libstb-dev
)
test_packages=(
  libgtest-dev libgmock-dev libbenchmark-dev
  xvfb xauth  # the X server the viewer's smoke test runs under
  # exports and the tools that check them; python3-venv and python3-pip also put MuJoCo (PyPI)
  # into the build tree for the cross-check (tests/mujoco/install_mujoco.sh) and bench/mujoco
  libtinygltf-dev blender python3 python3-numpy python3-venv python3-pip
  nodejs  # runs the glTF validator; npm comes with it or from scripts/install-export-tools.sh
  # packaging tests: FetchContent's clone, cpack's .deb (file and dpkg-shlibdeps) and its checks
  git file dpkg-dev
)
fuzz_packages=(clang libclang-rt-14-dev)  # libFuzzer, ASan and UBSan for clang 14

usage() { echo "usage: install-deps.sh [run|test|fuzz] | install-deps.sh list run|test|fuzz" >&2; exit 2; }
packages_for() {
  case "$1" in
    run) packages=("${run_packages[@]}") ;;
    test) packages=("${run_packages[@]}" "${test_packages[@]}") ;;
    fuzz) packages=("${run_packages[@]}" "${fuzz_packages[@]}") ;;
    *) usage ;;
  esac
}

if [ "${1:-}" = list ]; then
  [ $# -eq 2 ] || usage
  packages_for "$2"
  printf '%s\n' "${packages[@]}"
  exit 0
fi
[ $# -le 1 ] || usage
purpose=${1:-test}
packages_for "$purpose"

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages for '$purpose' present"
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  sudo="sudo"
fi

echo "install-deps: installing for '$purpose': ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
# Wait for another apt (a second build, an unattended upgrade) instead of failing on its lock.
apt=(apt-get -o DPkg::Lock::Timeout=900 -qq)
$sudo "${apt[@]}" update
$sudo "${apt[@]}" install -y --no-install-recommends "${missing[@]}"
