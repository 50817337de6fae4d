import json, glob, statistics, re, sys
runs = {}
for f in glob.glob('docs/bench/issue11_item5/*_*.json'):
    which, p = re.match(r'.*/(\w+)_(\d+)\.json', f).groups()
    d = json.load(open(f))
    for b in d['benchmarks']:
        if b.get('run_type') != 'iteration': continue
        runs.setdefault((b['run_name'], which, int(p)), []).append(b)
names = sorted({k[0] for k in runs}, key=lambda n: (not n.startswith('BM_MpcClosed'), n))
passes = sorted({k[2] for k in runs})
def med(name, which, p, key):
    v = [b[key] for b in runs.get((name, which, p), [])]
    return statistics.median(v) if v else None
unit = lambda n: 'ms' if 'Closed' in n else 'us'
for key in ['cpu_time', 'real_time']:
    print(f'\n## {key}: min over passes of the median of 3 repetitions; per-pass ratios')
    print('| benchmark | before | head | after | head/before per pass | after/before per pass | after/head per pass | median after/before | median after/head |')
    print('|---|---|---|---|---|---|---|---|---|')
    for n in names:
        row = {w: [med(n, w, p, key) for p in passes] for w in ['before', 'head', 'after']}
        if any(x is None for w in row for x in row[w]): continue
        r = lambda a, b: [row[a][i] / row[b][i] for i in range(len(passes))]
        hb, ab, ah = r('head', 'before'), r('after', 'before'), r('after', 'head')
        f = lambda xs: ', '.join(f'{x:.2f}' for x in xs)
        u = unit(n)
        print(f"| `{n}` | {min(row['before']):.3g} {u} | {min(row['head']):.3g} {u} | {min(row['after']):.3g} {u} | {f(hb)} | {f(ab)} | {f(ah)} | {statistics.median(ab):.2f} | {statistics.median(ah):.2f} |")
