#!/usr/bin/env bash
# Fuzzes sinew's readers with libFuzzer under AddressSanitizer and UBSan (tests/fuzz: a target a
# reader, each asserting its invariants), seeded with the bundled files (tests/fuzz/seeds.txt)
# and the format's dictionary (tests/fuzz/TARGET.dict). Builds with clang in build/fuzz,
# installing clang and libFuzzer's runtime when missing (install-deps.sh fuzz).
#   scripts/fuzz.sh TARGET [SECONDS]   one target for SECONDS (default 60), jobs as given by
#                                      FUZZ_JOBS (default 1); its corpus grows in build/fuzz/corpus
#   scripts/fuzz.sh --smoke [RUNS]     every target for RUNS inputs (default 50000), seed 1: CI
#   scripts/fuzz.sh --list             the targets
# TARGET: skeleton, clip, scene, script. A crash or broken invariant leaves its input in
# build/fuzz/artifacts/TARGET/ and exits non-zero: save it as tests/fuzz/regressions/TARGET/NAME
# (replayed by ctest's fuzz.replay.TARGET in every build) once fixed.
set -euo pipefail
cd "$(dirname "$0")/.."
targets=(skeleton clip scene script)
usage() { echo "usage: scripts/fuzz.sh TARGET [SECONDS] | --smoke [RUNS] | --list   (TARGET: ${targets[*]})" >&2; exit 2; }
[ $# -ge 1 ] || usage
case "$1" in
  --list) printf '%s\n' "${targets[@]}"; exit 0 ;;
  --smoke) mode=smoke; runs=${2:-50000}; run_targets=("${targets[@]}") ;;
  -*) usage ;;
  *) mode=long; seconds=${2:-60}; run_targets=("$1")
     printf '%s\n' "${targets[@]}" | grep -qx "$1" || { echo "fuzz.sh: no target '$1'" >&2; usage; } ;;
esac
[ $# -le 2 ] || usage

bash scripts/install-deps.sh fuzz
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
# One configure and build at a time: two runs side by side share build/fuzz.
mkdir -p build/fuzz
exec 9>build/fuzz/.build-lock
flock 9
cmake -S . -B build/fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  "${launcher[@]}" -DSINEW_FUZZ=ON -DSINEW_BUILD_TESTS=OFF -DSINEW_BUILD_BENCH=OFF >/dev/null
cmake --build build/fuzz -j"$(nproc)" --target "${run_targets[@]/#/sinew_fuzz_}"
flock -u 9

# The target's seeds, as tests/fuzz/seeds.txt lists them, into a fresh folder (libFuzzer adds
# what it finds to the first corpus folder, never to the sources).
seed_corpus() {
  local target=$1 dir=$2 t glob
  rm -rf "$dir" && mkdir -p "$dir"
  while read -r t glob; do
    [ "$t" = "$target" ] || continue
    for f in $glob; do [ -f "$f" ] && cp "$f" "$dir/$(echo "$f" | tr / _)"; done
  done < <(grep -v '^#' tests/fuzz/seeds.txt)
}

# The options both modes share: ASan's and UBSan's reports end the run (halt_on_error), leaks too.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
common=(-max_len=8192 -timeout=10 -rss_limit_mb=2048 -print_final_stats=1)

status=0
for target in "${run_targets[@]}"; do
  seeds=build/fuzz/seeds/$target corpus=build/fuzz/corpus/$target artifacts=build/fuzz/artifacts/$target
  seed_corpus "$target" "$seeds"
  mkdir -p "$corpus" "$artifacts"
  dict=(); [ -f "tests/fuzz/$target.dict" ] && dict=(-dict="tests/fuzz/$target.dict")
  exe=build/fuzz/tests/fuzz/sinew_fuzz_$target
  if [ "$mode" = smoke ]; then
    # Deterministic: seed 1, a fixed number of inputs, a corpus of the seeds alone.
    rm -rf "$corpus" && mkdir -p "$corpus"
    log=build/fuzz/$target.log
    echo "fuzz.sh: $target, $runs inputs (log: $log)"
    if "$exe" "${common[@]}" "${dict[@]}" -seed=1 -runs="$runs" -artifact_prefix="$artifacts/" \
        "$corpus" "$seeds" >"$log" 2>&1; then
      grep -E '^#[0-9]+[[:space:]]+(INITED|DONE)|^stat::(number_of_executed_units|average_exec_per_sec)' "$log" || true
    else
      tail -n 60 "$log" >&2
      echo "fuzz.sh: $target FAILED; the input is in $artifacts/" >&2
      status=1
    fi
  else
    jobs=${FUZZ_JOBS:-1}
    echo "fuzz.sh: $target for $seconds s ($jobs job(s)); corpus $corpus"
    "$exe" "${common[@]}" "${dict[@]}" -max_total_time="$seconds" -artifact_prefix="$artifacts/" \
      $([ "$jobs" -gt 1 ] && echo "-fork=$jobs") "$corpus" "$seeds" || status=1
  fi
done
exit $status
