#!/bin/bash
# Plans each random-suite scenario whose recorded plan time is at most 40 s (144 of 200)
# with two builds, one after the other (one process at a time), and writes
# suite_paired.csv-style rows. Usage, from the repository root:
#   bash docs/bench/same_plans/paired.sh BEFORE_BIN_DIR AFTER_BIN_DIR OUT_DIR
# where each BIN_DIR holds an optimality_suite binary (build/bench/optimality_suite).
set -euo pipefail
before=$1; after=$2; out=$3
ref=docs/bench/optimality/plans_2026-12-21_ownmodes.csv
mkdir -p "$out"
uptime > "$out/uptime.log"
for n in $(python3 -c "import csv; print(' '.join(str(int(r['scenario'][-3:])) for r in csv.DictReader(open('$ref')) if float(r['plan_ms']) <= 40000))"); do
  for side in before after; do
    bin=$before; [ $side = after ] && bin=$after
    "$bin/optimality_suite" --out "$out/$side/s$n" --first "$n" --count 1 --reference "$ref" > /dev/null
  done
done
uptime >> "$out/uptime.log"
python3 - "$out" <<'PY'
import csv, glob, sys
out = sys.argv[1]
w = csv.writer(open(out + '/suite_paired.csv', 'w'))
w.writerow(['scenario', 'actuators', 'slack', 'backend', 'plan_cost_before', 'plan_cost_after', 'plan_start',
            'plan_ms_before', 'plan_ms_after'])
for d in sorted(glob.glob(out + '/before/s*'), key=lambda p: int(p.split('/s')[-1])):
    b = next(csv.DictReader(open(d + '/results.csv')))
    a = next(csv.DictReader(open(d.replace('/before/', '/after/') + '/results.csv')))
    w.writerow([b['scenario'], b['actuators'], b['slack'], b['backend'], b['plan_cost'], a['plan_cost'],
                a['plan_start'], b['plan_ms'], a['plan_ms']])
PY
