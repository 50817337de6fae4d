#!/usr/bin/env bash
# Regenerates docs/optimality.md's table: the default plan against the IPOPT
# certificate on the seeded random suite (bench/optimality_suite.cpp), one part per
# core (IPOPT solves take turns inside a process), then the summary of all parts.
#   bash scripts/optimality.sh [COUNT [OUT [REFERENCE]]]   default: 200 scenarios into out/optimality
# With REFERENCE (an earlier run's OUT folder) the plans only are run, each against the
# best cost recorded in its part*/results.csv: a search change checked without the
# certificate's hour.
set -euo pipefail
cd "$(dirname "$0")/.."
count=${1:-200}
out=${2:-out/optimality}
reference=()
if (($# >= 3)); then
  shopt -s nullglob
  recorded=("$3"/part*/results.csv)
  ((${#recorded[@]} > 0)) || { echo "optimality: no part*/results.csv in $3" >&2; exit 1; }
  reference=(--reference "${recorded[@]}")
fi
jobs=$(nproc)
bash scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DHAS_BUILD_BENCHMARKS=ON >/dev/null
cmake --build build -j2 --target optimality_suite
echo "optimality: $count scenarios in $jobs parts into $out (load: $(cut -d' ' -f1-3 /proc/loadavg))"
mkdir -p "$out"
per=$(( (count + jobs - 1) / jobs ))
pids=()
parts=()
for ((j = 0; j < jobs; ++j)); do
  first=$((j * per))
  n=$(( count - first < per ? count - first : per ))
  ((n > 0)) || continue
  build/bench/optimality_suite --out "$out/part$j" --first "$first" --count "$n" "${reference[@]}" > "$out/part$j.log" 2>&1 &
  pids+=($!)
  parts+=("$out/part$j/results.csv")
done
for pid in "${pids[@]}"; do wait "$pid"; done
build/bench/optimality_suite --out "$out" --summarise "${parts[@]}"
echo "optimality: load at the end $(cut -d' ' -f1-3 /proc/loadavg); table in $out/optimality.md"
