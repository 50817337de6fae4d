"""The fastest of each benchmark's runs per side in paired.sh's JSON, and after/before.

Usage: python3 docs/bench/exact_speedups/summary.py DIR   (the OUT_DIR of paired.sh)
"""
import collections
import glob
import json
import sys

times = collections.defaultdict(lambda: collections.defaultdict(list))
units = {}
for path in sorted(glob.glob(f"{sys.argv[1]}/*.json")):
    side = "before" if "_before_" in path else "after"
    for b in json.load(open(path))["benchmarks"]:
        if b.get("run_type") == "aggregate":  # mean, median, ... of repetitions: the runs are here
            continue
        times[b["name"]][side].append(b["real_time"])
        units[b["name"]] = b["time_unit"]
print("| benchmark | before | after | after / before |")
print("|---|---|---|---|")
for name, sides in times.items():
    before, after = min(sides["before"]), min(sides["after"])
    print(f"| `{name}` | {before:.1f} {units[name]} | {after:.1f} {units[name]} | {after / before:.2f} |")
