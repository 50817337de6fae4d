#!/bin/bash
# Plans each scenario with two builds of hybrid-studio and says whether the written
# trajectories are the same bytes, with each plan's own time (summary.json solve_ms).
# Usage, from the repository root:
#   bash docs/bench/exact_speedups/same_plans.sh BEFORE_APP_DIR AFTER_APP_DIR OUT_DIR SCENARIO.json...
# where each APP_DIR holds hybrid-studio (build/app). With PAPER=1 the scenarios are
# the paper's twelve runs instead (assets/scenarios/case1.json and case2.json, each
# with the three sets and both Wu orders), written to OUT_DIR/paper/.
set -euo pipefail
before=$1; after=$2; out=$3; shift 3
mkdir -p "$out"
scenarios=("$@")
if [[ "${PAPER:-0}" == 1 ]]; then
  mkdir -p "$out/paper"
  python3 - "$out/paper" <<'PY'
import json, sys
for case in ("case1", "case2"):
    base = json.load(open(f"assets/scenarios/{case}.json"))
    for actuators in ("hybrid", "motor", "pneumatic"):
        for order, wu in (("default", [0.1, 0.1, 0.0001]), ("printed", [0.0001, 0.1, 0.1])):
            s = dict(base, actuators=actuators, Wu=wu, name=f"{case}_{actuators}_{order}")
            json.dump(s, open(f"{sys.argv[1]}/{s['name']}.json", "w"), indent=1)
PY
  scenarios=("$out"/paper/*.json)
fi
solve_ms() { python3 -c "import json, sys; print(round(json.load(open(sys.argv[1]))['solve_ms']))" "$1"; }
for f in "${scenarios[@]}"; do
  n=$(basename "$f" .json)
  "$before/hybrid-studio" plan "$f" --out "$out/before_$n" --no-figure --budget 600 > /dev/null
  "$after/hybrid-studio" plan "$f" --out "$out/after_$n" --no-figure --budget 600 > /dev/null
  same=different
  cmp -s "$out/before_$n/trajectory.csv" "$out/after_$n/trajectory.csv" && same=same
  echo "$n $same before $(solve_ms "$out/before_$n/summary.json") ms after $(solve_ms "$out/after_$n/summary.json") ms"
done
