#!/usr/bin/env python3
"""EN 15302 Annex D profiles -> railwear's own delta-r -> equivalent conicity, compared with the
Annex E reference curves (cases E1-E4: wheels A, B, H, I on rail A, gauge 1435.16 mm).
The reference profile files have z up for rails and z < 0 toward the flange tip for wheels: they are
converted to railwear's canonical frame (z down) here. Criterion: inside the reference file's
tolerance band at every tabulated amplitude.

usage: en15302_profiles.py RAILWEAR SHARED_DIR [--markdown FILE] [--plot-csv FILE] [--known E:AMPLITUDE ...]
--plot-csv writes the comparison as plot data for `railwear plot FILE --out BASE --grid 2x2`
(one panel per case: railwear from the profiles, the Annex E reference, the tolerance band)."""
import csv, json, os, subprocess, sys, tempfile

def rows(path):
    return [r for r in csv.reader(l for l in open(path) if not l.startswith('#'))][1:]

def main():
    a = sys.argv[1:]
    exe, shared = a[0], a[1]
    md, plot_csv, known, i = None, None, set(), 2
    while i < len(a):
        if a[i] == '--markdown': md = a[i + 1]; i += 2
        elif a[i] == '--plot-csv': plot_csv = a[i + 1]; i += 2
        elif a[i] == '--known':
            i += 1
            while i < len(a) and not a[i].startswith('--'): known.add(a[i]); i += 1
        else: print('unknown argument', a[i]); return 2
    ref = f'{shared}/reference/en15302'
    tmp = tempfile.mkdtemp()
    def convert(name):
        out = os.path.join(tmp, name + '.csv')
        with open(out, 'w') as f:
            f.write('# converted from %s: z negated (canonical z down)\n' % name)
            for y, z in rows(f'{ref}/profile_{name}.csv'): f.write('%s,%.6f\n' % (y, -float(z)))
        return out
    rail = convert('SUIC519A')
    passed, failed, lines, plot = 0, [], [], []
    for k, (case, w) in enumerate( (('E1', 'A'), ('E2', 'B'), ('E3', 'H'), ('E4', 'I'))):
        wheel = convert('RUIC519' + w)
        worst = 0.0
        outside = []
        for r in rows(f'{ref}/ref_conicity_{case}.csv'):
            amp, tref, up, lo = (float(x) for x in r[:4])
            p = subprocess.run([exe, 'conicity', '--wheel', wheel, '--rail', rail, '--gauge', '1435.16',
                                '--amplitude', r[0], '--json'], capture_output=True, text=True)
            if p.returncode:
                failed.append(f'{case}:{r[0]} error {p.stderr.strip()}'); continue
            c = json.loads(p.stdout)['conicity']
            for series, v in (('railwear (profiles)', c), ('reference (EN 15302 Annex E)', tref),
                              ('tolerance upper', up), ('tolerance lower', lo)):
                plot.append((k + 1, series, amp, v))
            worst = max(worst, abs(c - tref))
            if lo - 1e-9 <= c <= up + 1e-9: passed += 1
            else:
                tag = f'{case}:{amp:g}'
                outside.append(f'{amp:g} mm: {c:.3f} vs {tref:.3f} [{lo:.3f}, {up:.3f}]')
                if tag not in known: failed.append(tag)
        at = {}
        for amp in ('2.000', '3.000', '4.000'):
            p = subprocess.run([exe, 'conicity', '--wheel', wheel, '--rail', rail, '--gauge', '1435.16',
                                '--amplitude', amp, '--json'], capture_output=True, text=True)
            at[amp] = json.loads(p.stdout)['conicity']
        refs = {r[0]: float(r[1]) for r in rows(f'{ref}/ref_conicity_{case}.csv')}
        lines.append('| %s | %s/%s/A | %s | %s | %s | %.3f | %s |' % (
            case, w, w, *('%.3f (%.3f)' % (at[k], refs[k]) for k in ('2.000', '3.000', '4.000')), worst,
            '; '.join(outside) if outside else 'all inside'))
    table = ('| case | wheels/rail | 2 mm (ref) | 3 mm (ref) | 4 mm (ref) | max abs diff | outside the band |\n'
             '|---|---|---|---|---|---|---|\n' + '\n'.join(lines) + '\n')
    if md: open(md, 'w').write(table)
    if plot_csv:
        with open(plot_csv, 'w') as f:
            f.write('# EN 15302 Annex D profiles: railwear conicity vs the Annex E reference and its band\n')
            for k, (case, w) in enumerate((('E1', 'A'), ('E2', 'B'), ('E3', 'H'), ('E4', 'I'))):
                f.write('# panel %d: %s (wheels %s/%s, rail A, gauge 1435.16 mm); x = amplitude [mm]; y = tan gamma_e [-]\n'
                        % (k + 1, case, w, w))
            f.write('panel,kind,series,x,y\n')
            for series in ('railwear (profiles)', 'reference (EN 15302 Annex E)', 'tolerance upper', 'tolerance lower'):
                kind = 'markers' if series.startswith('reference') else 'line'
                for panel, s_, x, y in plot:
                    if s_ == series: f.write('%d,%s,%s,%g,%g\n' % (panel, kind, series, x, y))
    else: sys.stdout.write(table)
    for f in failed: print('FAIL', f)
    print(f'{passed} passed, {len(failed)} failed')
    return 1 if failed else 0

sys.exit(main())
