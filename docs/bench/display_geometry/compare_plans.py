"""Two suite runs' plans row by row: are the costs and winning starts the same, and
how did the plan times move, per back-end (p50, p95, max and the median ratio).

Usage: python3 docs/bench/display_geometry/compare_plans.py BEFORE.csv AFTER.csv
(each a results.csv of scripts/optimality.sh, or the concatenation of its parts').
"""
import csv
import math
import statistics
import sys


def rows(path):
    return {r["scenario"]: r for r in csv.DictReader(open(path)) if r.get("scenario", "").startswith("random")}


def quantile(values, q):  # bench/optimality_suite.cpp's percentile: the ceil(q n)-th smallest
    values = sorted(values)
    return values[min(len(values) - 1, math.ceil(q * len(values)) - 1)]


before, after = rows(sys.argv[1]), rows(sys.argv[2])
common = sorted(set(before) & set(after))
same_cost = sum(before[s]["plan_cost"] == after[s]["plan_cost"] for s in common)
same_start = sum(before[s]["plan_start"] == after[s]["plan_start"] for s in common)
print(f"{len(common)} scenarios in both: {same_cost} with the same plan cost (as printed), "
      f"{same_start} with the same winning start")
for s in common:
    if before[s]["plan_cost"] != after[s]["plan_cost"]:
        print(f"  {s}: {before[s]['plan_cost']} -> {after[s]['plan_cost']}")
print("| back-end | rows | before p50 / p95 / max (s) | after p50 / p95 / max (s) | median after / before |")
print("|---|---|---|---|---|")
for backend in ("analytic", "mujoco"):
    names = [s for s in common if after[s]["backend"] == backend]
    if not names:
        continue
    b = [float(before[s]["plan_ms"]) / 1000 for s in names]
    a = [float(after[s]["plan_ms"]) / 1000 for s in names]
    ratio = statistics.median(x / y for x, y in zip(a, b))
    fmt = lambda v: f"{quantile(v, 0.5):.2f} / {quantile(v, 0.95):.1f} / {max(v):.1f}"
    print(f"| {backend} | {len(names)} | {fmt(b)} | {fmt(a)} | {ratio:.2f} |")
