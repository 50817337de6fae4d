#!/usr/bin/env bash
# Regenerates docs/optimality.md's table: the default plan against the IPOPT
# certificate on the seeded random suite (bench/optimality_suite.cpp), in parts of ten
# scenarios, one process per core (IPOPT solves take turns inside a process), then the
# summary of all parts.
#   bash scripts/optimality.sh [COUNT [OUT [REFERENCE...]]]   default: 200 scenarios into out/optimality
# SCENARIOS="0 4 95 ..." runs those scenario indices only (one part each; COUNT is ignored).
# With REFERENCE (earlier runs' OUT folders or results.csv files, such as
# docs/bench/optimality/results.csv, the last full run's) the plans only are run, each
# against the cheapest cost recorded there for its scenario: a search change checked
# without the certificate's hours (only a plan that beats its record is certified).
set -euo pipefail
cd "$(dirname "$0")/.."
count=${1:-200}
out=${2:-out/optimality}
reference=()
if (($# >= 3)); then
  shopt -s nullglob
  recorded=()
  for ref in "${@:3}"; do
    if [[ -f "$ref" ]]; then found=("$ref"); else found=("$ref"/part*/results.csv); fi
    ((${#found[@]} > 0)) || { echo "optimality: no part*/results.csv in $ref" >&2; exit 1; }
    recorded+=("${found[@]}")
  done
  reference=(--reference "${recorded[@]}")
fi
jobs=$(nproc)
bash scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DHAS_BUILD_BENCHMARKS=ON >/dev/null
cmake --build build -j2 --target optimality_suite
# Parts of ten scenarios, $jobs at a time: a part ends when its scenarios do, so one
# slow scenario holds up one part, not half of the suite.
per=10
if [[ -n "${SCENARIOS:-}" ]]; then
  read -r -a part_ids <<<"$SCENARIOS"
  for i in "${part_ids[@]}"; do
    [[ "$i" =~ ^[0-9]+$ ]] || { echo "optimality: SCENARIOS holds '$i', not a scenario index" >&2; exit 1; }
  done
  per=1
  # One scenario per part: count only has to lie past the largest index (run_part's n).
  count=$(( $(printf '%s\n' "${part_ids[@]}" | sort -n | tail -1) + 1 ))
else
  part_ids=()
  for ((j = 0; j < (count + per - 1) / per; ++j)); do part_ids+=("$j"); done
fi
echo "optimality: ${#part_ids[@]} parts of up to $per scenarios, $jobs at a time, into $out (load: $(cut -d' ' -f1-3 /proc/loadavg))"
mkdir -p "$out"
parts=()
for j in "${part_ids[@]}"; do parts+=("$out/part$j/results.csv"); done
run_part() {  # PART [--reference FILE...]
  local j=$1 first=$(($1 * per))
  local n=$(( count - first < per ? count - first : per ))
  build/bench/optimality_suite --out "$out/part$j" --first "$first" --count "$n" "${@:2}" > "$out/part$j.log" 2>&1 ||
    { echo "optimality: part $j failed, see $out/part$j.log" >&2; return 1; }
}
export -f run_part
export count per out
printf '%s\n' "${part_ids[@]}" | xargs -P "$jobs" -I{} bash -c 'run_part "$@"' _ {} "${reference[@]}" ||
  { echo "optimality: a part failed; no table written" >&2; exit 1; }
build/bench/optimality_suite --out "$out" --summarise "${parts[@]}"
echo "optimality: load at the end $(cut -d' ' -f1-3 /proc/loadavg); table in $out/optimality.md"
