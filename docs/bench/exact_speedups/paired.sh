#!/bin/bash
# The analytic engine's and the MPC's benchmarks with two builds, alternating (before,
# after, before, after), one process at a time, each run to its own JSON, `uptime`
# between. Usage, from the repository root:
#   bash docs/bench/exact_speedups/paired.sh BEFORE_BENCH_DIR AFTER_BENCH_DIR OUT_DIR
# where each BENCH_DIR holds bench_engine and bench_studio (build/bench).
set -euo pipefail
before=$1; after=$2; out=$3
engine='BM_Rollout/analytic|BM_BackwardPass/analytic|BM_Iteration/analytic|BM_Plan/analytic'
mkdir -p "$out"
uptime > "$out/uptime.log"
for round in 1 2; do
  for side in before after; do
    dir=$before; [ $side = after ] && dir=$after
    "$dir/bench_engine" --benchmark_filter="$engine" \
        --benchmark_out="$out/engine_${side}_$round.json" --benchmark_out_format=json > /dev/null
    env -u DISPLAY "$dir/bench_studio" --benchmark_filter='MpcReplan' \
        --benchmark_out="$out/mpc_${side}_$round.json" --benchmark_out_format=json > /dev/null
    echo "$side $round: $(uptime)" >> "$out/uptime.log"
  done
done
