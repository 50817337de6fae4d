#!/bin/bash
# Where a MuJoCo step's time went before the planning copy skipped the display work:
# the share of samples under each stage (children included), for a bench_engine built
# at 39d8ff1. Usage: bash docs/bench/display_geometry/profile_step_before.sh BEFORE/build/bench/bench_engine
# Output of the run quoted in docs/benchmarks.md: profile_step_before.txt.
set -euo pipefail
data=$(mktemp)
perf record --call-graph dwarf -o "$data" "$1" --benchmark_filter='BM_Step/mujoco' --benchmark_min_time=0.3 > /dev/null 2>&1
perf report -i "$data" --children --percent-limit 5 --stdio 2> /dev/null | grep -E '^ +[0-9]' |
  grep -E 'mj_step|mj_forwardSkip|mj_fwdPosition|mj_tendon|mj_kinematics|mj_local2Global|mj_fwdVelocity|mj_fwdActuation'
rm -f "$data"
