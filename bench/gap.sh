#!/usr/bin/env bash
# Gap-diagnosis benchmark (issue 9): for every candidate effect N pseudo-measured datasets with a
# random magnitude (drawn by `gap synth` from the seed), random noise 1-5 % and seed, on the bench
# cases in bench/gap/ (track cases not used while developing the method; creep saturation on its
# traction/braking cases, see effect_cases below); N datasets with no effect
# and N with two effects. Each is diagnosed with the full library. Prints and writes
# bench/gap/results.md (summary table) and bench/gap/results.csv (one line per dataset; a rerun
# skips datasets already there, so an interrupted run continues). Asserts nothing.
#
#   bash bench/gap.sh [BUILD_DIR] [N] [THREADS]      (defaults: build, 5, 2)
#
# RW_BENCH_KINDS=one,curving,none,two and RW_BENCH_EFFECTS=friction,traction restrict a run to some kinds of
# datasets and to the single-effect datasets of some effects (default: all).
#
# Acceptance (docs/gap.md): true effect ranked first in >= 80 % of its datasets, median held-out
# shrink >= 50 %; no effect: "no significant effect" in >= 80 %; two effects: both in the top three
# in >= 70 %; one diagnosis <= 5 min.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
n=${2:-5}
threads=${3:-2}
export RW_BENCH_ROOT=$root RW_BENCH_BIN=$build/railwear RW_BENCH_N=$n RW_BENCH_THREADS=$threads
exec python3 - <<'PY'
import csv, json, os, random, statistics, subprocess, sys, tempfile, time
root, rw = os.environ['RW_BENCH_ROOT'], os.environ['RW_BENCH_BIN']
n, threads = int(os.environ['RW_BENCH_N']), os.environ['RW_BENCH_THREADS']
bench = lambda *names: [os.path.join(root, 'bench/gap', c) for c in names]
cases = bench('metro-r150.yaml', 'coach-r400.yaml', 'loco-r300.yaml')
# Creep saturation changes the forces only where the slip velocity is large: on the curving cases
# (constant speed, 0-40 kN traction) even a noise-free fit would shrink the residual by only 5-32 %
# at 3-5 % noise (docs/gap.md), so its judged datasets run on cases with traction or braking near
# adhesion; its datasets on the curving cases are run too and reported ('curving' rows), not judged.
effect_cases = {'creep_saturation': bench('loco-r300-haul.yaml', 'loco-r500-brake.yaml', 'loco-r800-haul.yaml')}
effects = [e['name'] for e in json.loads(subprocess.check_output([rw, 'gap', '--list-effects', '--json']))['effects']]
out_csv = os.path.join(root, 'bench/gap/results.csv')
fields = ['id', 'kind', 'case', 'effects', 'drawn', 'noise', 'seed', 'ranked', 'significant', 'top_shrink',
          'true_shrink', 'true_rank', 'wall_s', 'runs', 'error']
done = {}
if os.path.exists(out_csv):
    for r in csv.DictReader(open(out_csv)):
        done[r['id']] = r

datasets = []
for ei, e in enumerate(effects):
    for d in range(n):
        datasets.append(('one', [e], 1000 * (ei + 1) + d, effect_cases.get(e, cases)))
        if e in effect_cases:
            datasets.append(('curving', [e], 1000 * (ei + 1) + d, cases))
for d in range(n):
    datasets.append(('none', [], 90000 + d, cases))
for d in range(n):
    rng = random.Random(95000 + d)
    datasets.append(('two', rng.sample(effects, 2), 95000 + d, cases))

work = tempfile.mkdtemp(prefix='rw_bench_gap_')
new = not os.path.exists(out_csv)
f = open(out_csv, 'a', newline='')
w = csv.DictWriter(f, fieldnames=fields)
if new:
    w.writeheader()
only_kinds = [k for k in os.environ.get('RW_BENCH_KINDS', '').split(',') if k]
only_effects = [e for e in os.environ.get('RW_BENCH_EFFECTS', '').split(',') if e]
for kind, effs, seed, kind_cases in datasets:
    did = '%s:%s:%d' % (kind, '+'.join(effs) or 'none', seed)
    if did in done or (only_kinds and kind not in only_kinds) or (only_effects and kind in ('one', 'curving') and effs[0] not in only_effects):
        continue
    rng = random.Random(seed)
    case = kind_cases[seed % len(kind_cases)]
    noise = round(rng.uniform(0.01, 0.05), 4)
    meas = os.path.join(work, 'm%d.csv' % seed)
    cmd = [rw, 'gap', 'synth', '--case', case, '--noise', str(noise), '--seed', str(seed), '--out', meas]
    for e in effs:
        cmd += ['--effect', e]
    row = dict(id=did, kind=kind, case=os.path.basename(case), effects='+'.join(effs), noise=noise, seed=seed)
    s = subprocess.run(cmd, capture_output=True, text=True)
    row['drawn'] = s.stdout.split('effects:')[-1].split(';')[0].strip() if s.returncode == 0 else ''
    if s.returncode:
        row['error'] = 'synth: ' + s.stderr.strip()[:200]
    else:
        t0 = time.time()
        g = subprocess.run([rw, 'gap', '--measured', meas, '--case', case, '--out', os.path.join(work, 'd%d' % seed),
                            '--json', '--threads', threads], capture_output=True, text=True)
        row['wall_s'] = round(time.time() - t0, 1)
        if g.returncode < 0:  # killed (a stopped session): not a result; the next run repeats it
            sys.exit('%s: diagnosis killed by signal %d; rerun to continue' % (did, -g.returncode))
        if g.returncode:
            row['error'] = 'gap: ' + g.stderr.strip()[:200]
        else:
            res = json.loads(g.stdout)
            rk = [c['effect'] for c in res['ranking']]
            row['ranked'] = ' '.join(rk[:4])
            row['significant'] = int(res['significant'])
            row['runs'] = res['runs']
            row['top_shrink'] = round(res['ranking'][0].get('shrink', 0.0), 4)
            if effs:
                c = next(c for c in res['ranking'] if c['effect'] == effs[0])
                row['true_rank'] = ' '.join(str(rk.index(e) + 1) for e in effs)
                row['true_shrink'] = round(c.get('shrink', 0.0) if c['fitted'] else 0.0, 4)
    w.writerow(row)
    f.flush()
    print('%-40s %-14s rank %-5s shrink %-7s sig %s  %s s %s' % (did, row['case'], row.get('true_rank', '-'),
          row.get('true_shrink', '-'), row.get('significant', '-'), row.get('wall_s', '-'), row.get('error', '')),
          flush=True)
f.close()

rows = list(csv.DictReader(open(out_csv)))
lines = ['| datasets | n | criterion | result | target |', '|---|---|---|---|---|']
walls = [float(r['wall_s']) for r in rows if r['wall_s']]
ok_all = True
for e in effects:
    rs = [r for r in rows if r['kind'] == 'one' and r['effects'] == e]
    if not rs:
        continue
    first = sum(1 for r in rs if r['true_rank'] == '1') / len(rs)
    med = statistics.median([float(r['true_shrink'] or 0) for r in rs])
    lines.append('| %s | %d | ranked first / median held-out shrink | %.0f %% / %.0f %% | >= 80 %% / >= 50 %% |'
                 % (e, len(rs), 100 * first, 100 * med))
    ok_all &= first >= 0.8 and med >= 0.5
    rs = [r for r in rows if r['kind'] == 'curving' and r['effects'] == e]
    if rs:
        lines.append('| %s on the curving cases (not judged) | %d | ranked first / median held-out shrink | %.0f %% / %.0f %% | - |'
                     % (e, len(rs), 100 * sum(1 for r in rs if r['true_rank'] == '1') / len(rs),
                        100 * statistics.median([float(r['true_shrink'] or 0) for r in rs])))
rs = [r for r in rows if r['kind'] == 'none']
if rs:
    frac = sum(1 for r in rs if r['significant'] == '0') / len(rs)
    lines.append('| no effect | %d | "no significant effect" | %.0f %% | >= 80 %% |' % (len(rs), 100 * frac))
    ok_all &= frac >= 0.8
rs = [r for r in rows if r['kind'] == 'two']
if rs:
    frac = sum(1 for r in rs if r['true_rank'] and all(int(k) <= 3 for k in r['true_rank'].split())) / len(rs)
    lines.append('| two effects | %d | both in the top three | %.0f %% | >= 70 %% |' % (len(rs), 100 * frac))
    ok_all &= frac >= 0.7
if walls:
    lines.append('| all | %d | diagnosis wall time median / max | %.0f s / %.0f s | <= 300 s |'
                 % (len(walls), statistics.median(walls), max(walls)))
errors = [r for r in rows if r['error']]
text = '\n'.join(lines) + '\n\n%d datasets, %d errors; all criteria met: %s\n' % (len(rows), len(errors), 'yes' if ok_all else 'no')
open(os.path.join(root, 'bench/gap/results.md'), 'w').write(text)
print(text)
PY
