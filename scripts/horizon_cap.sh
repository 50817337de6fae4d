#!/usr/bin/env bash
# Regenerates the README's horizon-cap table: Case 1 hybrid (assets/scenarios/case1.json)
# stretched to a 10 s horizon at dt 0.01, 0.001 and 1e-4 (1,000 to 100,000 steps, the
# last the scenario's cap), each planned with `plan --budget BUDGET`, its peak resident
# memory and wall time taken from /usr/bin/time -v (Debian's `time` package).
#   bash scripts/horizon_cap.sh [BUDGET [OUT]]     default: 30 s into out/horizon_cap
set -euo pipefail
cd "$(dirname "$0")/.."
budget=${1:-30}
out=${2:-out/horizon_cap}
[[ -x /usr/bin/time ]] || { echo "horizon_cap: needs /usr/bin/time (apt-get install time)" >&2; exit 2; }
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j2 --target hybrid-studio
mkdir -p "$out"
echo "horizon_cap: budget ${budget} s, load before $(cut -d' ' -f1-3 /proc/loadavg), $(date -u '+%F %H:%M UTC')"
echo
echo "| steps | peak memory | wall time with \`--budget ${budget}\` |"
echo "|---|---|---|"
for dt in 0.01 0.001 0.0001; do
  name="cap_dt${dt}"
  python3 - "$dt" "$out/$name.json" <<'EOF'
import json, sys
s = json.load(open("assets/scenarios/case1.json"))
s["name"], s["dt"], s["horizon_s"] = "horizon_cap", float(sys.argv[1]), 10.0
json.dump(s, open(sys.argv[2], "w"), indent=2)
EOF
  rc=0
  /usr/bin/time -v -o "$out/$name.time" build/app/hybrid-studio plan "$out/$name.json" \
    --out "$out/$name" --budget "$budget" > "$out/$name.log" 2>&1 || rc=$?
  [[ $rc == 0 ]] || { echo "horizon_cap: plan failed at dt $dt (exit $rc), see $out/$name.log" >&2; exit 1; }
  kb=$(awk -F': ' '/Maximum resident set size/ {print $2}' "$out/$name.time")
  wall=$(awk -F': ' '/Elapsed \(wall clock\)/ {print $2}' "$out/$name.time")
  how=$(python3 -c 'import json,sys; s=json.load(open(sys.argv[1])); print("the budget ended it" if s.get("budget_exhausted") else s.get("termination", "?"))' "$out/$name/summary.json")
  steps=$(python3 -c "print(f'{round(10.0 / $dt):,}')")
  echo "| $steps (dt $dt) | $((kb / 1024)) MB | $wall (m:s), $how |"
done
echo
echo "horizon_cap: load after $(cut -d' ' -f1-3 /proc/loadavg)"
