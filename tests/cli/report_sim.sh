#!/usr/bin/env bash
# railwear report of a sim run (issue 7): report.html with the summary table first, titled inline
# <svg> plots of the leading wheelset's forces and contact positions with data lines of one point per
# output sample; the plotted Y/Q is the time series' column and the limit line is the summary's Nadal
# limit; the rigid-track run says it has no dynamic gauge.
set -u
pass=0; fail=0
ok() { pass=$((pass+1)); }
bad() { fail=$((fail+1)); echo "FAIL: $*"; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
D="$tmp/s"
"$RAILWEAR" sim "$RW_SOURCE_DIR/missions/cases/metro-r100.yaml" --out "$D" --start 90 --distance 40 > /dev/null \
  || { echo "FAIL: sim run failed"; exit 1; }
"$RAILWEAR" report "$D" > "$tmp/out" && grep -q "sim report" "$tmp/out" && ok || bad "report failed"
for p in sim_forces sim_contact sim_contact_points sim_conicity; do
  for e in svg png csv; do [ -s "$D/plots/$p.$e" ] && ok || bad "missing plots/$p.$e"; done
done
# the run's conicity table is the one `railwear conicity` gives for the case's wheel/rail geometry
# (metro: S1002 on 60E1 1:40, gauge 1435, b2b 1360, r0 425; rigid wheelset free to roll)
"$RAILWEAR" conicity --wheel s1002 --rail 60e1 --roll-free --r0 425 --amplitude 3 --json > "$tmp/con.json" \
  && python3 - "$D/conicity.csv" "$tmp/con.json" <<'PY' && ok || bad "conicity.csv disagrees with railwear conicity"
import csv, json, sys
rows = [r for r in csv.DictReader(l for l in open(sys.argv[1]) if not l.startswith('#'))]
ref = json.load(open(sys.argv[2]))
r3 = [r for r in rows if r['amplitude_mm'] == '3.00']
assert r3 and abs(float(r3[0]['tan_gamma_e']) - ref['conicity']) < 1e-5, (r3, ref)
assert abs(float(r3[0]['wavelength_m']) - ref['wavelength_m']) < 2e-3, (r3, ref)
PY
python3 - "$D" <<'PY' && ok || bad "report.html structure / data"
import csv, gzip, html.parser, json, re, sys
d = sys.argv[1]
text = open(d + '/report.html', encoding='utf-8').read()
assert '<script' not in text and 'https://' not in text
class P(html.parser.HTMLParser):
    def __init__(s):
        super().__init__(); s.svgs = {}; s.cur = None; s.t = False; s.order = []; s.ids = []
    def handle_starttag(s, tag, a):
        a = dict(a)
        if 'id' in a: s.ids.append(a['id'])
        if tag == 'table' and a.get('id') == 'summary': s.order.append('summary')
        if tag == 'svg': s.order.append('svg'); s.cur = s.svgs.setdefault(a.get('id'), {'title': '', 'maxpts': 0})
        if tag == 'title' and s.cur is not None: s.t = True
        st = a.get('style', '')
        if tag == 'path' and s.cur is not None and 'fill:none' in st and 'stroke-linejoin:round' in st \
           and not re.search(r'[Cc]', a.get('d', '')):
            s.cur['maxpts'] = max(s.cur['maxpts'], len(re.findall(r'[-\d.]+', a['d'])) // 2)
    def handle_endtag(s, tag):
        if tag == 'svg': s.cur = None
        if tag == 'title': s.t = False
    def handle_data(s, x):
        if s.t and s.cur is not None: s.cur['title'] += x
p = P(); p.feed(text)
assert p.order[0] == 'summary', p.order[:3]
assert len(set(p.ids)) == len(p.ids), 'duplicate ids'
ts = list(csv.DictReader(gzip.open(d + '/timeseries.csv.gz', 'rt')))
for w in ('svg-sim_forces', 'svg-sim_contact'):
    assert w in p.svgs and len(p.svgs[w]['title']) > 20, w
for w in ('svg-sim_forces',):
    assert p.svgs[w]['maxpts'] >= len(ts) >= 50, (w, p.svgs[w]['maxpts'], len(ts))
summ = json.load(open(d + '/summary.json'))
rows = [r for r in csv.reader(l for l in open(d + '/plots/sim_forces.csv') if not l.startswith('#'))][1:]
yq = [float(r[4]) for r in rows if r[0] == '3' and r[1] == 'line' and r[2] == 'left wheel']
ref = [float(r['ws0L_YQ']) for r in ts]
assert len(yq) == len(ref) and all(abs(a - b) < 1e-6 * max(1, abs(b)) for a, b in zip(yq, ref)), 'Y/Q differs'
nad = [float(r[4]) for r in rows if r[0] == '3' and r[1] == 'hline']
assert nad and abs(nad[0] - summ['nadal_limit']) < 1e-6, nad
assert 'no dynamic gauge' in text
assert re.search(r'<th>Nadal limit Y/Q</th><td>1\.2', text)
PY
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
