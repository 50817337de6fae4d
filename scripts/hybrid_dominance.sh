#!/usr/bin/env bash
# Plans each given scenario with all three actuator sets (the file otherwise as it is)
# and prints the hybrid's cost over the cheaper single set's: above 1 would break the
# guarantee that the hybrid is never worse (docs/optimality.md, 2026-12-20).
#   bash scripts/hybrid_dominance.sh OUT CASE.json...
# The suite's cases: build/bench/optimality_suite --out DIR --first K --count 1 writes
# DIR/cases/random-2011-K.json first (then certifies it; stop it once the file is there).
set -euo pipefail
(($# >= 2)) || { echo "usage: $0 OUT CASE.json..." >&2; exit 2; }
out=$1
shift
studio=${HYBRID_STUDIO:-build/app/hybrid-studio}
mkdir -p "$out"
for case in "$@"; do
  name=$(basename "$case" .json)
  for set in hybrid motor pneumatic; do
    python3 -c 'import json, sys; s = json.load(open(sys.argv[1])); s["actuators"] = sys.argv[2]; json.dump(s, open(sys.argv[3], "w"))' \
      "$case" "$set" "$out/$name-$set.json"
    "$studio" plan "$out/$name-$set.json" --out "$out/$name-$set" > "$out/$name-$set.log" 2>&1
  done
  python3 - "$out" "$name" <<'PY'
import json, sys
out, name = sys.argv[1], sys.argv[2]
plan = {s: json.load(open(f"{out}/{name}-{s}/summary.json")) for s in ("hybrid", "motor", "pneumatic")}
single = min(plan["motor"]["cost"], plan["pneumatic"]["cost"])
print(f"{name} hybrid {plan['hybrid']['cost']:.10g} motor {plan['motor']['cost']:.10g} "
      f"pneumatic {plan['pneumatic']['cost']:.10g} hybrid/single {plan['hybrid']['cost'] / single:.6f} "
      f"hybrid_ms {plan['hybrid']['solve_ms']:.0f}")
PY
done
