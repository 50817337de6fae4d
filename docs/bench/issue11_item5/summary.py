# Tables of paired bench_studio passes: DIR holds WHICH_PASS.json for three builds.
#   python3 summary.py [DIR [BASE MID NEW]]
# defaults: this folder with before, head, after (the first measurement of item 5);
# solve_with_factor/ holds before, prefix, fixed (the gains' substitution).
import json, glob, statistics, re, sys
folder = sys.argv[1] if len(sys.argv) > 1 else 'docs/bench/issue11_item5'
base, mid, new = sys.argv[2:5] if len(sys.argv) > 4 else ('before', 'head', 'after')
runs, units = {}, {}
for f in glob.glob(f'{folder}/*_*.json'):
    which, p = re.match(r'.*/(\w+)_(\d+)\.json', f).groups()
    for b in json.load(open(f))['benchmarks']:
        if b.get('run_type') != 'iteration': continue
        runs.setdefault((b['run_name'], which, int(p)), []).append(b)
        units[b['run_name']] = b['time_unit']
names = sorted({k[0] for k in runs}, key=lambda n: (not n.startswith('BM_MpcClosed'), n))
passes = sorted({k[2] for k in runs})
def med(name, which, p, key):
    v = [b[key] for b in runs.get((name, which, p), [])]
    return statistics.median(v) if v else None
for key in ['cpu_time', 'real_time']:
    print(f'\n## {key}: min over passes of the median of 3 repetitions; per-pass ratios')
    print(f'| benchmark | {base} | {mid} | {new} | {mid}/{base} per pass | {new}/{base} per pass '
          f'| {new}/{mid} per pass | median {new}/{base} | median {new}/{mid} |')
    print('|---|---|---|---|---|---|---|---|---|')
    for n in names:
        row = {w: [med(n, w, p, key) for p in passes] for w in [base, mid, new]}
        if any(x is None for w in row for x in row[w]): continue
        r = lambda a, b: [row[a][i] / row[b][i] for i in range(len(passes))]
        hb, ab, ah = r(mid, base), r(new, base), r(new, mid)
        f = lambda xs: ', '.join(f'{x:.2f}' for x in xs)
        u = units[n]
        print(f"| `{n}` | {min(row[base]):.3g} {u} | {min(row[mid]):.3g} {u} | {min(row[new]):.3g} {u} "
              f"| {f(hb)} | {f(ab)} | {f(ah)} | {statistics.median(ab):.2f} | {statistics.median(ah):.2f} |")
