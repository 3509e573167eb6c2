#!/usr/bin/env bash
# Exports every bundled model (its rest pose), every bundled clip (on the model it is written for)
# and every bundled scene (simulated) as .gltf and .glb, then runs the Khronos validator over them all.
# Further MODEL.xml CLIP.xml pairs after OUT_DIR are exported too: the model's rest pose and the
# clip on it.
#   validate.sh SINEW MODELS_DIR NODE_MODULES OUT_DIR [MODEL.xml CLIP.xml]...
set -euo pipefail
sinew=$1 models=$2 modules=$3 out=$4
shift 4
rm -rf "$out" && mkdir -p "$out"
files=()
while [ $# -ge 2 ]; do
  name=extra_$(basename "$1" .xml)
  for ext in gltf glb; do
    "$sinew" export "$1" -o "$out/$name.$ext" >/dev/null
    "$sinew" export "$1" --animation "$2" --fps 30 -o "$out/${name}_$(basename "$2" .xml).$ext" >/dev/null
    files+=("$out/$name.$ext" "$out/${name}_$(basename "$2" .xml).$ext")
  done
  shift 2
done
[ $# -eq 0 ] || { echo "validate.sh: a model without its clip: $1" >&2; exit 2; }
for model in "$models"/*.xml; do
  name=$(basename "$model" .xml)
  for ext in gltf glb; do
    "$sinew" export "$model" -o "$out/$name.$ext" >/dev/null
    files+=("$out/$name.$ext")
  done
done
for clip in "$models"/clips/*.xml; do
  name=$(basename "$clip" .xml)
  model=""
  for m in "$models"/*.xml; do
    if "$sinew" validate --skeleton "$m" "$clip" >/dev/null 2>&1; then model=$m; break; fi
  done
  [ -n "$model" ] || { echo "no bundled model takes clip $clip" >&2; exit 1; }
  for ext in gltf glb; do
    "$sinew" export "$model" --animation "$clip" --fps 30 -o "$out/$name.$ext" >/dev/null
    files+=("$out/$name.$ext")
  done
done
# Every bundled physics scene, simulated and exported (its first character).
for scene in "$models"/scenes/*.xml; do
  name=scene_$(basename "$scene" .xml)
  for ext in gltf glb; do
    "$sinew" export "$scene" --fps 30 -o "$out/$name.$ext" >/dev/null
    files+=("$out/$name.$ext")
  done
done
node "$(dirname "$0")/validate.js" "$modules" "${files[@]}"
