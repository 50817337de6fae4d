#!/usr/bin/env bash
# Sets up, builds and runs every test: the README's second command and what CI runs.
# The planner-thread tests also run under ThreadSanitizer (build-tsan/); the full
# suite runs last, through ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHAS_TSAN=ON -DHAS_BUILD_BENCHMARKS=OFF
cmake --build build-tsan -j2 --target test_planner
TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1" ./build-tsan/tests/planner/test_planner
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DHAS_BUILD_TESTS=ON -DHAS_BUILD_BENCHMARKS=ON
cmake --build build -j2
ctest --test-dir build --output-on-failure -j2
