#!/usr/bin/env python3
"""Wear-rate conservation of a campaign run directory: for every wheel and rail and wear step k, the
cross-section area between the profile files of steps k-1 and k (shoelace on the closed polygon of the
two polylines, whose unworn ends coincide) against step_km x the sum over curve classes of the rates
of profiles/stepNNNN_wear_rates.csv.gz x the 0.2 mm cell width. Both measure the material the step
removed: one from the profiles after smoothing and update, one from the dynamics' contact patches.

usage: wear_conservation.py RUN_DIR [--plot-csv FILE]
Prints one line per profile and step; with --plot-csv writes the comparison as plot data for
`railwear plot FILE --out BASE`. Used by tests/cli/report_campaign.sh and tools/validation-figures.sh."""
import csv, gzip, sys

CELL_MM = 0.2  # wear-rate cell width (pipeline/campaign.c DIST_DS_MM)


def profile_points(path):
    """(y, z) points of a .prw/.prr file written by railwear (SIMPACK spline point block)."""
    out, on = [], False
    for line in open(path):
        t = line.split('!')[0].strip()
        if t.startswith('point.begin'):
            on = True
            continue
        if t.startswith('point.end'):
            on = False
            continue
        if on and t:
            a = t.split()
            out.append((float(a[0]), float(a[1])))
    return out


def area_between(a, b):
    poly = a + b[::-1]
    s = 0.0
    for i in range(len(poly)):
        (y1, z1), (y2, z2) = poly[i], poly[(i + 1) % len(poly)]
        s += y1 * z2 - y2 * z1
    return abs(s) / 2


def checks(run_dir):
    """[(step, profile, area_mm2, rate_integral_mm2)] over every step and profile with wear."""
    hist = list(csv.DictReader(open(run_dir + '/history.csv')))
    out = []
    for k in range(1, len(hist)):
        km = float(hist[k]['step_km'])
        rows = list(csv.DictReader(gzip.open(run_dir + '/profiles/step%04d_wear_rates.csv.gz' % k, 'rt')))
        for prof in sorted({r['profile'] for r in rows}):
            ext = 'prw' if prof.startswith('ws') else 'prr'
            rate = sum(float(r['rate_mm_per_km']) for r in rows if r['profile'] == prof) * CELL_MM * km
            before = profile_points(run_dir + '/profiles/step%04d_%s.%s' % (k - 1, prof, ext))
            after = profile_points(run_dir + '/profiles/step%04d_%s.%s' % (k, prof, ext))
            out.append((k, prof, area_between(before, after), rate))
    return out


def write_plot_csv(rows, path):
    hi = max(max(a, r) for _, _, a, r in rows) * 1.05
    with open(path, 'w') as f:
        f.write("# Wear-rate conservation: area removed per step from the profile files vs the dynamics' wear rates\n")
        f.write('# panel 1: every profile and wear step of the campaign; x = area between the profiles of steps k-1 '
                'and k [mm2]; y = step_km x sum of rate x cell width [mm2]\n')
        f.write('panel,kind,series,x,y\n')
        f.write('1,line,reference (equal areas),0,0\n1,line,reference (equal areas),%g,%g\n' % (hi, hi))
        for group, is_wheel in (('wheels', True), ('rails', False)):
            for _, prof, a, r in rows:
                if prof.startswith('ws') == is_wheel:
                    f.write('1,markers,%s,%.6g,%.6g\n' % (group, a, r))


def main():
    if len(sys.argv) < 2:
        print(__doc__)
        return 2
    rows = checks(sys.argv[1])
    for k, prof, a, r in rows:
        print('step %d %-16s area %.6g mm2, rates %.6g mm2, ratio %.5f' % (k, prof, a, r, a / r if r else float('nan')))
    if '--plot-csv' in sys.argv:
        write_plot_csv(rows, sys.argv[sys.argv.index('--plot-csv') + 1])
    return 0


if __name__ == '__main__':
    sys.exit(main())
