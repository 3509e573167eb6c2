#!/usr/bin/env bash
# Fuzzes the XML readers with libFuzzer under AddressSanitizer and UBSan, seeded with the
# bundled models and clips. Usage: scripts/fuzz.sh [SECONDS]   (default 60)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
bash scripts/install-deps.sh
need=()
for p in clang libclang-rt-14-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || need+=("$p")
done
if [ ${#need[@]} -gt 0 ]; then
  sudo=""; [ "$(id -u)" -ne 0 ] && sudo=sudo
  $sudo apt-get update -qq && $sudo apt-get install -y -qq --no-install-recommends "${need[@]}"
fi
cmake -S . -B build/fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DSINEW_FUZZ=ON -DSINEW_BUILD_TESTS=OFF -DSINEW_BUILD_BENCH=OFF >/dev/null
cmake --build build/fuzz --target sinew_fuzz_xml
corpus=build/fuzz/corpus
mkdir -p "$corpus"
cp models/*.xml models/clips/*.xml tests/cli/data/*.xml "$corpus"/
build/fuzz/sinew_fuzz_xml -max_total_time="$seconds" -max_len=8192 -timeout=5 "$corpus"
