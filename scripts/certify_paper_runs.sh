#!/usr/bin/env bash
# Certifies the paper's six runs under both Wu orders (docs/certificate.md): writes
# the twelve scenario files and runs `hybrid-studio certify` on each, into OUT
# (default out/certify_paper), one folder per run; prints the command's result lines.
# Usage: scripts/certify_paper_runs.sh [BUILD_DIR] [OUT]
set -euo pipefail
build=${1:-build}
out=${2:-out/certify_paper}
exe="$build/app/hybrid-studio"
[[ -x "$exe" ]] || { echo "certify_paper_runs: $exe not built" >&2; exit 1; }
mkdir -p "$out"
for order in default printed; do
  if [[ $order == default ]]; then wu="[0.1, 0.1, 0.0001]"; else wu="[0.0001, 0.1, 0.1]"; fi
  for case in 1 2; do
    if [[ $case == 1 ]]; then x0="[-0.7, 0, 0, 0, 0]"; else x0="[-1.0, 1.7, 0, 0, 0]"; fi
    for set in motor pneumatic hybrid; do
      name="wu_${order}_case${case}_${set}"
      cat >"$out/$name.json" <<JSON
{"name": "$name", "x0": $x0, "Wu": $wu, "actuators": "$set", "slack": "hard", "scheme": "euler"}
JSON
      echo "== $name"
      "$exe" certify "$out/$name.json" --out "$out/$name" | head -1
    done
  done
done
