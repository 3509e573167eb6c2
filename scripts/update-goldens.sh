#!/usr/bin/env bash
# Re-renders the golden images of tests/golden/cases.txt with the release build's sinew, and
# records which OpenGL renderer made them. Run after a change meant to alter the pictures; look
# at each image before committing it.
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
