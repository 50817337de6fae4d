#!/bin/bash
# Plans the given random-suite scenarios with two builds, one after the other (one
# process at a time, before then after for each scenario), and writes paired.csv.
# Usage, from the repository root:
#   bash docs/bench/joined_polish/paired.sh BEFORE_BIN_DIR AFTER_BIN_DIR OUT_DIR INDEX...
# where each BIN_DIR holds an optimality_suite binary (build/bench/optimality_suite).
set -euo pipefail
before=$1; after=$2; out=$3; shift 3
ref=docs/bench/optimality/plans_2026-12-21_ownmodes.csv
mkdir -p "$out"
uptime > "$out/uptime.log"
for n in "$@"; do
  for side in before after; do
    bin=$before; [ $side = after ] && bin=$after
    "$bin/optimality_suite" --out "$out/$side/s$n" --first "$n" --count 1 --reference "$ref" > /dev/null
  done
  uptime >> "$out/uptime.log"
done
python3 - "$out" <<'PY'
import csv, glob, sys
out = sys.argv[1]
w = csv.writer(open(out + '/paired.csv', 'w'))
w.writerow(['scenario', 'actuators', 'slack', 'backend', 'plan_cost_before', 'plan_cost_after', 'plan_start_before',
            'plan_start_after', 'plan_ms_before', 'plan_ms_after'])
for d in sorted(glob.glob(out + '/before/s*'), key=lambda p: int(p.split('/s')[-1])):
    b = next(csv.DictReader(open(d + '/results.csv')))
    a = next(csv.DictReader(open(d.replace('/before/', '/after/') + '/results.csv')))
    w.writerow([b['scenario'], b['actuators'], b['slack'], b['backend'], b['plan_cost'], a['plan_cost'],
                b['plan_start'], a['plan_start'], b['plan_ms'], a['plan_ms']])
PY
