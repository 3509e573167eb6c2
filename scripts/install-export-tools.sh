#!/usr/bin/env bash
# Installs the tools the export tests check against that Debian does not package: the Khronos
# glTF validator from npm, into the folder given (the build tree), once.
#   bash scripts/install-export-tools.sh build/release/tools
set -euo pipefail
dest=${1:?usage: install-export-tools.sh DIR}
version=2.0.0-dev.3.10
if [ -f "$dest/node_modules/gltf-validator/package.json" ] &&
   grep -q "\"version\": \"$version\"" "$dest/node_modules/gltf-validator/package.json"; then
  exit 0
fi
if ! command -v npm >/dev/null; then
  # Debian's nodejs ships without npm (NodeSource's includes it).
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  DEBIAN_FRONTEND=noninteractive $sudo apt-get -o DPkg::Lock::Timeout=900 -qq install -y --no-install-recommends npm >&2
fi
mkdir -p "$dest"
npm install --no-audit --no-fund --prefix "$dest" "gltf-validator@$version" >&2
