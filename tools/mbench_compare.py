#!/usr/bin/env python3
"""Manchester contact benchmark, case A-2.2: runs `railwear patch` for every case of
../shared/reference/mbench/a22_reference.csv (both wheels) and compares with CONTACT's reference
solution. Criteria (issue 3): contact position y_track within 1.0 mm, contact angle within 0.02 rad,
total lateral and longitudinal forces on the rail within 15 % or 300 N, whichever is larger.

usage: mbench_compare.py RAILWEAR SHARED_DIR [--markdown FILE] [--plot-csv FILE] [--known side:y:quantity ...]
--plot-csv writes the comparison as plot data for `railwear plot FILE --out BASE --grid 3x2`.
Exit 1 if a criterion fails, except for the documented known deviations given with --known."""
import csv, json, subprocess, sys

def main():
    args = sys.argv[1:]
    if len(args) < 2:
        print(__doc__); return 2
    exe, shared = args[0], args[1]
    md_path, plot_csv, known = None, None, set()
    i = 2
    while i < len(args):
        if args[i] == '--markdown': md_path = args[i + 1]; i += 2
        elif args[i] == '--plot-csv': plot_csv = args[i + 1]; i += 2
        elif args[i] == '--known':
            i += 1
            while i < len(args) and not args[i].startswith('--'): known.add(args[i]); i += 1
        else: print('unknown argument', args[i]); return 2
    ref_path = f'{shared}/reference/mbench/a22_reference.csv'
    lines = [l for l in open(ref_path) if not l.startswith('#')]
    rows = list(csv.DictReader(lines))
    wheel = f'{shared}/reference/mbench/MBench_S1002_v3.prw'
    rail = f'{shared}/reference/mbench/MBench_UIC60_v3.prr'
    cache, failures, table, passed = {}, [], [], 0
    for r in rows:
        key = (r['y_mm'], r['yaw_rad'], r['roll_rad'])
        if key not in cache:
            cmd = [exe, 'patch', '--wheel', wheel, '--rail', rail, '--y', r['y_mm'], '--yaw', r['yaw_rad'],
                   '--roll', r['roll_rad'], '--fz', r['fz_N'], '--speed', r['vx_mm_s'],
                   '--pitch-rate', r['vpitch_rad_s'], '--mu', '0.3', '--G', '82000', '--nu', '0.28', '--json']
            p = subprocess.run(cmd, capture_output=True, text=True)
            if p.returncode:
                print('railwear patch failed:', ' '.join(cmd), p.stderr); return 1
            cache[key] = json.loads(p.stdout)
        side = cache[key][r['side']]
        # the patch carrying most of the load is compared with CONTACT's single patch
        pt = max(side['patches'], key=lambda q: q['fn_N'])
        dy = pt['y_track_mm'] - float(r['ycp_tr'])
        dd = pt['contact_angle_rad'] - float(r['deltcp'])
        fx, fy = side['fx_track_N'], side['fy_track_N']
        rfx, rfy = float(r['tot_fx']), float(r['tot_fy'])
        tol = lambda ref: max(0.15 * abs(ref), 300.0)
        checks = {'y': abs(dy) <= 1.0, 'angle': abs(dd) <= 0.02,
                  'fx': abs(fx - rfx) <= tol(rfx), 'fy': abs(fy - rfy) <= tol(rfy)}
        notes = []
        for q, ok in checks.items():
            tag = f"{r['side']}:{float(r['y_mm']):g}:{q}"
            if ok: passed += 1
            elif tag in known: notes.append(f'{q} outside (known, documented)')
            else: failures.append(tag); notes.append(f'{q} FAILS')
        table.append((r['side'], float(r['y_mm']), len(side['patches']), pt['y_track_mm'], float(r['ycp_tr']), dy,
                      pt['contact_angle_rad'], float(r['deltcp']), fx, rfx, fy, rfy, '; '.join(notes) or 'ok'))
    hdr = ('| side | y mm | patches | y_track mm | ref | Δ mm | angle rad | ref | Fx N | ref | Fy N | ref | result |\n'
           '|---|---|---|---|---|---|---|---|---|---|---|---|---|\n')
    body = ''.join('| %s | %.0f | %d | %.2f | %.2f | %+.2f | %.4f | %.4f | %.0f | %.0f | %.0f | %.0f | %s |\n' % t
                   for t in table)
    if plot_csv:
        with open(plot_csv, 'w') as f:
            f.write('# Manchester benchmark A-2.2 (S1002 on UIC60 1:40, 10 kN): railwear vs CONTACT\n')
            panels = [('contact position y_track [mm]', 3, 4), ('total Fx on the rail [N]', 8, 9),
                      ('total Fy on the rail [N]', 10, 11)]
            for k, (lab, _, _) in enumerate(panels):
                for j, side in enumerate(('left', 'right')):
                    f.write('# panel %d: %s wheel: %s; x = lateral shift y [mm]; y = %s\n' % (2 * k + j + 1, side,
                            lab.split(' [')[0], lab))
            f.write('panel,kind,series,x,y\n')
            for k, (_, ci, ri) in enumerate(panels):
                for j, side in enumerate(('left', 'right')):
                    for name, col, kind in (('railwear', ci, 'line'), ('reference (CONTACT)', ri, 'markers')):
                        for t in table:
                            if t[0] == side: f.write('%d,%s,%s,%g,%g\n' % (2 * k + j + 1, kind, name, t[1], t[col]))
    if md_path:
        open(md_path, 'w').write(hdr + body)
    else:
        sys.stdout.write(hdr + body)
    for f in failures: print('FAIL', f)
    print(f'{passed} passed, {len(failures)} failed')
    return 1 if failures else 0

sys.exit(main())
