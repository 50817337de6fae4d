#!/usr/bin/env bash
# ctest's entry PlannerThread.TestsPassUnderThreadSanitizer: builds test_planner with
# ThreadSanitizer in BUILD_DIR (configured on first use, then incremental) and runs it;
# a data race stops it (halt_on_error) and fails the entry.
#   run_tsan_planner_tests.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
source_dir=$1
build_dir=$2
if [[ ! -f "$build_dir/CMakeCache.txt" ]]; then
  cmake -S "$source_dir" -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHAS_TSAN=ON \
    -DHAS_BUILD_BENCHMARKS=OFF >/dev/null
fi
cmake --build "$build_dir" -j2 --target test_planner >/dev/null
TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1" "$build_dir/tests/planner/test_planner"
