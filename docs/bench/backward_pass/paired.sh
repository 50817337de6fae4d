#!/bin/bash
# The engine's and the MPC's benchmarks with two builds, alternating (before, after,
# before, after), one process at a time, each run to its own JSON, `uptime` between.
# Usage, from the repository root:
#   bash docs/bench/backward_pass/paired.sh BEFORE_BENCH_DIR AFTER_BENCH_DIR OUT_DIR
# where each BENCH_DIR holds bench_engine and bench_studio (build/bench). ENGINE and MPC
# (benchmark filters) and REPETITIONS change what runs; the defaults are this folder's run.
set -euo pipefail
before=$1; after=$2; out=$3
engine=${ENGINE:-'BM_BackwardPass/analytic|BM_Iteration/|BM_IterationWall/pooled/mujoco|BM_Plan/analytic'}
mpc=${MPC:-Mpc}
repetitions=${REPETITIONS:-3}
mkdir -p "$out"
uptime > "$out/uptime.log"
for round in 1 2; do
  for side in before after; do
    dir=$before; [ $side = after ] && dir=$after
    "$dir/bench_engine" --benchmark_filter="$engine" --benchmark_repetitions="$repetitions" \
        --benchmark_out="$out/engine_${side}_$round.json" --benchmark_out_format=json > /dev/null
    env -u DISPLAY "$dir/bench_studio" --benchmark_filter="$mpc" --benchmark_repetitions="$repetitions" \
        --benchmark_out="$out/mpc_${side}_$round.json" --benchmark_out_format=json > /dev/null
    echo "$side $round: $(uptime)" >> "$out/uptime.log"
  done
done
