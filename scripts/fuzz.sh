#!/usr/bin/env bash
# Builds the libFuzzer harnesses of tests/fuzz (clang-14, ASan + UBSan) in build-fuzz/
# and runs each for SECONDS (default 30); any finding (a crash, a sanitizer report, a
# broken invariant, a leak) fails the script and leaves its input in
# build-fuzz/findings/. The corpora grow in build-fuzz/corpus/, seeded from assets/,
# tests/data and the studio's session scripts. docs/testing.md says how to run longer.
#   bash scripts/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-30}
CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DHAS_ASAN=ON -DHAS_BUILD_FUZZERS=ON -DHAS_BUILD_TESTS=OFF -DHAS_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build-fuzz -j2 --target fuzz_scenario fuzz_session_script fuzz_mjcf

seed() {  # seed NAME FILE...: copies seeds into the corpus (keeping what it has grown)
  local corpus=build-fuzz/corpus/$1
  shift
  mkdir -p "$corpus"
  cp -n "$@" "$corpus"/
}
seed scenario assets/scenarios/*.json tests/data/*.json
seed session_script app/studio/sessions/*.txt
seed mjcf assets/ankle.xml
mkdir -p build-fuzz/findings

export ASAN_OPTIONS=detect_leaks=1
export LSAN_OPTIONS=suppressions=$PWD/tests/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
for name in scenario session_script mjcf; do
  dict=()
  [[ -f tests/fuzz/$name.dict ]] && dict=(-dict=tests/fuzz/$name.dict)
  echo "fuzz_$name: ${seconds} s"
  # -rss_limit_mb: MuJoCo allocates its model arena up front; a model that asks for
  # gigabytes is refused by MuJoCo, not a finding of ours.
  ./build-fuzz/tests/fuzz/fuzz_$name "${dict[@]}" -max_total_time="$seconds" -max_len=65536 \
    -rss_limit_mb=4096 -print_final_stats=1 -artifact_prefix=build-fuzz/findings/$name- \
    build-fuzz/corpus/$name 2>build-fuzz/fuzz_$name.log || {
    tail -n 60 build-fuzz/fuzz_$name.log
    echo "fuzz_$name: FINDING (input in build-fuzz/findings/, log build-fuzz/fuzz_$name.log)" >&2
    exit 1
  }
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" build-fuzz/fuzz_$name.log || true
done
echo "fuzzers: no findings"
