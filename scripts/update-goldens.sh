#!/usr/bin/env bash
# Re-renders the golden images of tests/golden/cases.txt with the release build's sinew, and
# records which OpenGL renderer made them; and records each bundled scene's state hash after a
# second with each solver (tests/golden/scene_hashes.txt). Run after a change meant to alter the
# pictures or the motion; look at each image, and the scenes, before committing.
set -euo pipefail
cd "$(dirname "$0")/.."
sinew=build/release/apps/sinew/sinew
[ -x "$sinew" ] || { echo "update-goldens: build first (make build)" >&2; exit 1; }
renderer=""
while IFS='|' read -r name args; do
  case "$name" in ''|'#'*) continue ;; esac
  # shellcheck disable=SC2086  # the arguments are words
  renderer=$(cd models && "../$sinew" render $args -o "../tests/golden/$name.png" --verbose 2>&1 >/dev/null)
  echo "update-goldens: tests/golden/$name.png"
done < tests/golden/cases.txt
echo "${renderer#sinew: OpenGL: }" > tests/golden/RENDERER
echo "update-goldens: made with $(cat tests/golden/RENDERER)"
hashes=tests/golden/scene_hashes.txt
{
  echo "# Each bundled scene's state hash after 1 s (sinew simulate SCENE --time 1 --solver S --hash),"
  echo "# checked by tests/physics/scene_test.cpp. Regenerate with scripts/update-goldens.sh."
  for solver in xpbd articulated; do
    for scene in models/scenes/*.xml; do
      echo "$solver $(basename "$scene" .xml) $("$sinew" simulate "$scene" --time 1 --solver "$solver" --hash)"
    done
  done
} > "$hashes.new"
mv "$hashes.new" "$hashes"
echo "update-goldens: $hashes"
