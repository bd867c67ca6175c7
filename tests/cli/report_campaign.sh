#!/usr/bin/env bash
# railwear report of a campaign (issue 7): runs the short campaign, writes report.html, checks its
# structure (summary table first, one titled inline <svg> per expected plot, each with a data path of
# many points, ids unique across the page), that the plots' CSV data are the run's own history and
# that a reached reprofiling interval is marked; then renders the page in headless Chromium and checks
# that every plot region of the screenshot is drawn (non-white and plot-coloured pixels inside each
# <svg>'s box, the boxes measured by the browser itself on a copy of the page with a small script).
set -u
pass=0; fail=0
ok() { pass=$((pass+1)); }
bad() { fail=$((fail+1)); echo "FAIL: $*"; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
D="$tmp/c"
"$RAILWEAR" campaign "$RW_SOURCE_DIR/tests/data/missions/short.yaml" --out "$D" --distance 4 > /dev/null \
  || { echo "FAIL: campaign run failed"; exit 1; }

# command-line contract
"$RAILWEAR" report --help > "$tmp/help" && grep -q "usage: railwear report DIR" "$tmp/help" && ok || bad "--help"
"$RAILWEAR" report "$tmp" > /dev/null 2> "$tmp/err"; rc=$?
[ $rc -eq 2 ] && grep -q "$tmp" "$tmp/err" && grep -q "not a railwear run directory" "$tmp/err" && ok \
  || bad "non-run directory: exit $rc, $(cat "$tmp/err")"
"$RAILWEAR" report "$tmp/missing" > /dev/null 2> "$tmp/err"; rc=$?
[ $rc -eq 2 ] && grep -q "$tmp/missing" "$tmp/err" && ok || bad "missing directory: exit $rc"

"$RAILWEAR" report "$D" > /dev/null || bad "report failed"
[ -s "$D/report.html" ] && ok || bad "no report.html"
for p in campaign_wheel_params campaign_wear_zones campaign_wheel_ws1_left campaign_wheel_ws1_right \
         campaign_wear_rates campaign_contact_points campaign_conicity; do
  for e in svg png csv; do [ -s "$D/plots/$p.$e" ] && ok || bad "missing plots/$p.$e"; done
done

# HTML structure and plot data against the run's files
python3 - "$D" <<'PY' && ok || bad "report.html structure / data"
import csv, html.parser, re, sys, json
d = sys.argv[1]
text = open(d + '/report.html', encoding='utf-8').read()
assert 'http://' not in text.replace('http://www.w3.org/', '') and 'https://' not in text, 'network reference'
assert '<script' not in text, 'script in report'
class P(html.parser.HTMLParser):
    def __init__(s):
        super().__init__(); s.svgs = []; s.cur = None; s.in_title = False; s.ids = []; s.order = []
    def handle_starttag(s, tag, a):
        a = dict(a)
        if 'id' in a: s.ids.append(a['id'])
        if tag == 'table' and a.get('id') == 'summary': s.order.append('summary')
        if tag == 'svg':
            s.order.append('svg'); s.cur = {'id': a.get('id'), 'title': '', 'maxpts': 0, 'paths': 0}; s.svgs.append(s.cur)
        if tag == 'title' and s.cur is not None: s.in_title = True
        if tag == 'path' and s.cur is not None and 'd' in a:
            s.cur['paths'] += 1
            # data lines: unfilled, round-joined strokes (grid, frame, legend and glyphs are not)
            st = a.get('style', '')
            if 'fill:none' in st and 'stroke-linejoin:round' in st and not re.search(r'[Cc]', a['d']):
                s.cur['maxpts'] = max(s.cur['maxpts'], len(re.findall(r'[-\d.]+', a['d'])) // 2)
    def handle_endtag(s, tag):
        if tag == 'svg': s.cur = None
        if tag == 'title': s.in_title = False
    def handle_data(s, data):
        if s.in_title and s.cur is not None: s.cur['title'] += data
p = P(); p.feed(text)
assert p.order and p.order[0] == 'summary', p.order[:3]
dup = {i for i in p.ids if p.ids.count(i) > 1}
assert not dup, 'duplicate ids: %s' % sorted(dup)[:5]
want = ['svg-campaign_wheel_params', 'svg-campaign_wear_zones', 'svg-campaign_wheel_ws1_left', 'svg-campaign_wheel_ws1_right',
        'svg-campaign_wear_rates', 'svg-campaign_conicity']
got = {s['id']: s for s in p.svgs}
assert 'svg-campaign_contact_points' in got, 'missing contact points plot'
assert len(got['svg-campaign_contact_points']['title'].strip()) > 20
nhist = sum(1 for _ in open(d + '/history.csv')) - 1
for w in want:
    assert w in got, 'missing ' + w
    s = got[w]
    assert len(s['title'].strip()) > 20, (w, s['title'])
    # Sh/Sd/qR: one point per history row; profiles and depths: one per 0.25 mm of profile
    need = {'svg-campaign_wheel_params': nhist, 'svg-campaign_wear_rates': 20, 'svg-campaign_conicity': 20}.get(w, 200)
    assert nhist >= 3 and s['maxpts'] >= need, (w, 'longest data line has %d points, expected >= %d' % (s['maxpts'], need))
# the summary table reports what summary.json says
summ = json.load(open(d + '/summary.json'))
row = re.search(r'<th>reprofiling interval \[km\]</th><td>([^<]*)</td>', text).group(1)
if isinstance(summ['reprofiling_interval_km'], str): assert row.startswith('not reached'), row
else: assert abs(float(row) - summ['reprofiling_interval_km']) < 0.5, row
# the Sd curve of ws1_left is the history column, point for point
hist = list(csv.DictReader(open(d + '/history.csv')))
rows = [r for r in csv.reader(l for l in open(d + '/plots/campaign_wheel_params.csv') if not l.startswith('#'))]
pts = [(float(r[3]), float(r[4])) for r in rows[1:] if r[0] == '2' and r[1] == 'line' and r[2].startswith('ws1_left')]
ref = [(float(h['distance_km']), float(h['ws1_left_Sd_mm'])) for h in hist]
assert len(pts) == len(ref) and all(abs(a - c) < 1e-6 and abs(b - e) < 1e-6 for (a, b), (c, e) in zip(pts, ref)), (pts, ref)
lim = [r for r in rows[1:] if r[0] == '2' and r[1] == 'hline' and r[2].startswith('limit Sd')]
assert lim and abs(float(lim[0][4]) - 22.0) < 1e-9, lim
# wear depth of the leading wheels: the last step's peak is at least the largest single-step peak
# recorded in history.csv (depths accumulate) and at most their sum (+ smoothing/measuring slack)
zr = [r for r in csv.reader(l for l in open(d + '/plots/campaign_wear_zones.csv') if not l.startswith('#'))][1:]
for w in ('ws1_left', 'ws1_right'):
    dep = [float(r[4]) for r in zr if r[1] == 'line' and r[2].startswith(w + ':')]
    assert len(dep) > 100, (w, len(dep))
    steps = [float(h[w + '_depth_mm']) for h in hist]
    assert 0.8 * max(steps) <= max(dep) <= 1.2 * sum(steps) + 1e-4, (w, max(dep), steps)
PY

# wear-rate files: conservation of the worn area. For every wheel and rail and every step k, the
# cross-section area between the profiles of steps k-1 and k (shoelace on the closed polygon of the
# two polylines, whose unworn ends coincide) equals step_km x the sum over curve classes of the
# rates x cell width. The rates come from the dynamics' contact patches, the areas from the profile
# files after smoothing and the update: two different paths to the same removed material.
python3 - "$D" "$RW_SOURCE_DIR/tools" <<'PY' && ok || bad "wear rates do not add up to the removed area"
import sys
sys.path.insert(0, sys.argv[2])
from wear_conservation import checks
rows = checks(sys.argv[1])
for k, prof, a, rate in rows:
    assert rate > 0 and abs(a / rate - 1) < 0.01, (k, prof, a, rate)
print('wear-rate area checks:', len(rows))
assert len(rows) >= 4 * 12
PY

# contact geometry: the new wheelset on new rails is symmetric, so delta-r is odd in y and the left
# wheel's contact at shift y is the right wheel's at -y (the worn set after a right-hand curve is not)
python3 - "$D" <<'PY' && ok || bad "contact geometry of the new wheelset is not symmetric"
import csv, sys
d = sys.argv[1]
rows = [r for r in csv.DictReader(open(d + '/contact_geometry.csv')) if r['set'] == 'new' and r['primary'] == '1']
L = {round(float(r['y_mm']), 4): r for r in rows if r['side'] == 'left'}
R = {round(float(r['y_mm']), 4): r for r in rows if r['side'] == 'right'}
n = 0
for y in [round(-10 + 0.1 * i, 4) for i in range(201)]:
    if y not in L or -y not in R or -y not in L: continue
    assert abs(float(L[y]['dr_mm']) + float(L[-y]['dr_mm'])) < 1e-3, (y, L[y]['dr_mm'], L[-y]['dr_mm'])
    assert abs(float(L[y]['y_wheel_mm']) - float(R[-y]['y_wheel_mm'])) < 0.05, (y, L[y]['y_wheel_mm'], R[-y]['y_wheel_mm'])
    n += 1
assert n > 150, n
con = [r for r in csv.DictReader(l for l in open(d + '/conicity.csv') if not l.startswith('#'))]
sets = {r['set'] for r in con}
assert 'new' in sets and len(sets) == 2, sets
a3 = [float(r['tan_gamma_e']) for r in con if r['set'] == 'new' and r['amplitude_mm'] == '3.00']
assert a3 and 0.05 < a3[0] < 0.5, a3
PY

# rail limits: with W1_max 0.001 mm the first rail to reach it and the distance (linear between the
# two history rows that bracket it) are the ones the history itself gives
printf 'include: %s\nlimits: {W1_max_mm: 0.001, W3_max_mm: 25}\n' "$RW_SOURCE_DIR/tests/data/missions/short.yaml" > "$tmp/rl.yaml"
"$RAILWEAR" campaign "$tmp/rl.yaml" --out "$tmp/rl" --distance 4 > "$tmp/rl.out" 2>&1 || bad "rail-limit campaign failed"
python3 - "$tmp/rl" "$tmp/rl.out" <<'PY' && ok || bad "rail limit: $(grep 'rail limit' "$tmp/rl.out")"
import csv, json, re, sys
d = sys.argv[1]
hist = list(csv.DictReader(open(d + '/history.csv')))
best = None
for a, b in zip(hist, hist[1:]):
    for c in b:
        if c.endswith('_W1_mm') and float(b[c]) >= 0.001:
            x0, x1, w0, w1 = float(a['distance_km']), float(b['distance_km']), float(a[c]), float(b[c])
            km = x0 if w0 >= 0.001 else x0 + (x1 - x0) * (0.001 - w0) / (w1 - w0)
            if best is None or km < best[0]: best = (km, c[:-6])
    if best: break
assert best, 'no rail reached W1 0.001 mm in the history'
s = json.load(open(d + '/summary.json'))
assert s['limits']['W1_max_mm'] == 0.001 and s['rail_limit_parameter'] == 'W1', s
assert s['rail_limit_rail'] == best[1] and abs(s['rail_limit_km'] - best[0]) < 1e-3 * best[0] + 0.01, (s['rail_limit_km'], best)
out = open(sys.argv[2]).read()
assert re.search(r'rail limit: W1 of rail %s reaches its limit after %.0f km' % (best[1], best[0]), out), out
html = open(d + '/report.html').read()
assert '<th>rail limit reached [km]</th>' in html
PY

# a reached interval is marked in the parameter plot (summary edited as a campaign that hit Sd)
cp -r "$D" "$tmp/hit"
python3 - "$tmp/hit/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1])); s.update(reprofiling_interval_km=3.0, limiting_parameter='Sd', limiting_wheel='ws1_left')
json.dump(s, open(sys.argv[1], 'w'))
PY
"$RAILWEAR" report "$tmp/hit" > /dev/null || bad "report of the edited run failed"
n=$(grep -c '^[123],vline,reprofile at 3 km,3,' "$tmp/hit/plots/campaign_wheel_params.csv")
[ "$n" -eq 3 ] && ok || bad "reprofiling interval not marked in the 3 panels ($n)"
grep -q "Reprofile the wheels after 3 km: Sd of ws1_left" "$tmp/hit/report.html" && ok || bad "headline"

# headless Chromium
CHROME=$(command -v chromium || true)
if [ -z "$CHROME" ] && [ "$(id -u)" = 0 ]; then
  apt-get install -y chromium > "$tmp/apt.log" 2>&1 || true
  CHROME=$(command -v chromium || true)
fi
if [ -z "$CHROME" ]; then
  echo "SKIP: chromium not installed and cannot be installed (apt-get install chromium): browser check skipped"
else
  flags=(--headless --no-sandbox --disable-gpu --no-first-run --disable-background-networking
         --disable-component-update --disable-sync)
  # 1) the browser's own layout: a copy of the page that writes each svg's box into the DOM
  sed 's#</body>#<script>var o={H:document.documentElement.scrollHeight};document.querySelectorAll("svg.plot").forEach(function(s){var b=s.getBoundingClientRect();o[s.id]=[b.left,b.top+window.scrollY,b.width,b.height];});document.body.setAttribute("data-boxes",JSON.stringify(o));</script></body>#' \
    "$D/report.html" > "$D/report_boxes.html"
  "$CHROME" "${flags[@]}" --user-data-dir="$(mktemp -d -p "$tmp")" --window-size=1400,3000 --dump-dom \
    "file://$D/report_boxes.html" > "$tmp/dom.html" 2> /dev/null
  H=$(python3 -c "
import re,sys,json,html
m=re.search(r'data-boxes=\"([^\"]*)\"', open('$tmp/dom.html').read()); print(max(3000, int(json.loads(html.unescape(m.group(1)))['H'])+20) if m else 3000)")
  # 2) screenshots: the page as shipped (1400x3000) and the whole page (same layout) for the regions
  "$CHROME" "${flags[@]}" --user-data-dir="$(mktemp -d -p "$tmp")" --screenshot="$tmp/shot.png" \
    --window-size=1400,3000 "file://$D/report.html" > /dev/null 2>&1
  "$CHROME" "${flags[@]}" --user-data-dir="$(mktemp -d -p "$tmp")" --screenshot="$tmp/full.png" \
    --window-size=1400,$H "file://$D/report_boxes.html" > /dev/null 2>&1
  [ -s "$tmp/shot.png" ] && [ -s "$tmp/full.png" ] && ok || bad "no screenshot"
  [ -n "${RW_REPORT_SHOT:-}" ] && cp "$tmp/full.png" "$RW_REPORT_SHOT"
  python3 - "$tmp/dom.html" "$tmp/shot.png" "$tmp/full.png" <<'PY' && ok || bad "screenshot: a plot region is blank"
import html, json, re, struct, sys, zlib
def png(path):
    b = open(path, 'rb').read(); assert b[:8] == b'\x89PNG\r\n\x1a\n'
    i, idat, w = 8, b'', 0
    while i < len(b):
        n, t = struct.unpack('>I4s', b[i:i + 8]); c = b[i + 8:i + 8 + n]
        if t == b'IHDR': w, h, depth, ctype = struct.unpack('>IIBB', c[:10]); assert depth == 8 and ctype in (2, 6)
        if t == b'IDAT': idat += c
        i += 12 + n
    bpp = 3 if ctype == 2 else 4; raw = zlib.decompress(idat); stride = w * bpp
    rows, prev, k = [], bytearray(stride), 0
    for y in range(h):
        f = raw[k]; line = bytearray(raw[k + 1:k + 1 + stride]); k += 1 + stride
        if f == 1:
            for x in range(bpp, stride): line[x] = (line[x] + line[x - bpp]) & 255
        elif f == 2: line = bytearray((a + b) & 255 for a, b in zip(line, prev))
        elif f == 3:
            for x in range(stride): line[x] = (line[x] + ((line[x - bpp] if x >= bpp else 0) + prev[x]) // 2) & 255
        elif f == 4:
            for x in range(stride):
                a = line[x - bpp] if x >= bpp else 0; up = prev[x]; c = prev[x - bpp] if x >= bpp else 0
                p = a + up - c; pa, pb, pc = abs(p - a), abs(p - up), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else up if pb <= pc else c)) & 255
        rows.append(bytes(line)); prev = line
    return w, h, bpp, rows
m = re.search(r'data-boxes="([^"]*)"', open(sys.argv[1]).read()); assert m, 'no boxes from the browser'
boxes = json.loads(html.unescape(m.group(1)))
want = ['svg-campaign_wheel_params', 'svg-campaign_wear_zones', 'svg-campaign_wheel_ws1_left', 'svg-campaign_wheel_ws1_right',
        'svg-campaign_wear_rates', 'svg-campaign_contact_points', 'svg-campaign_conicity']
w, h, bpp, rows = png(sys.argv[2])
nonwhite = sum(1 for r in rows[::4] for x in range(0, w * bpp, bpp * 4) if r[x] < 240 or r[x + 1] < 240 or r[x + 2] < 240)
assert nonwhite > 2000, 'shipped-size screenshot nearly blank (%d)' % nonwhite
w, h, bpp, rows = png(sys.argv[3])
for name in want:
    assert name in boxes, 'browser did not lay out ' + name
    x0, y0, bw, bh = [int(v) for v in boxes[name]]
    assert bw > 300 and bh > 200 and y0 + bh <= h, (name, boxes[name], h)
    dark = blue = 0
    for y in range(y0, y0 + bh, 2):
        r = rows[y]
        for x in range(x0, x0 + bw, 2):
            R, G, B = r[x * bpp], r[x * bpp + 1], r[x * bpp + 2]
            if R + G + B < 300: dark += 1                                 # axes, text
            if B > 120 and R < 90 and B - R > 80: blue += 1               # palette blue (data lines)
            if R > 180 and G < 130 and B < 60: blue += 1                  # palette orange (data lines)
    assert dark > 500 and blue > 100, (name, 'dark', dark, 'data-coloured', blue)
    print(name, 'dark px', dark, 'data px', blue)
PY
fi
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
