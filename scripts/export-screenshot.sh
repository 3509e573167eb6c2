#!/usr/bin/env bash
# Makes docs/images/export-blender.png: the bundled human 1.2 s into the bicep curl, exported to
# .glb by `sinew export`, imported and rendered by Blender (Cycles on the CPU). Run after a build.
#   bash scripts/export-screenshot.sh [SINEW]
set -euo pipefail
cd "$(dirname "$0")/.."
sinew=${1:-build/release/apps/sinew/sinew}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$sinew" export models/human.xml --animation models/clips/bicep_curl.xml --time 1.2 -o "$tmp/curl.glb"
blender -b --factory-startup --python-exit-code 3 --python scripts/blender_render_export.py -- \
  "$tmp/curl.glb" "$tmp/render.png" >"$tmp/blender.log" 2>&1 || { cat "$tmp/blender.log" >&2; exit 1; }
mkdir -p docs/images
mv "$tmp/render.png" docs/images/export-blender.png
echo "wrote docs/images/export-blender.png"
