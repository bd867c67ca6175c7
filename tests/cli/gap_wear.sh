#!/usr/bin/env bash
# `railwear gap` on wear outcomes (issue 9): `gap synth` of a mission writes Sh, Sd, qR of every wheel
# at workshop visits (new S1002 values at 0 km, no trace of the effect), the diagnosis refuses a wear
# file against a case and a track file against a mission (exit 2), and one diagnosis of a wear
# campaign whose "measured" history was made with lubricated flanges (flange friction 0.2 instead of
# the mission's 0.36) places the gap on the flanges and names friction first, significant, with the
# fitted flange friction near the withheld one and the held-out (later) wear predicted.
set -u
pass=0; fail=0
ok() { pass=$((pass+1)); }
bad() { fail=$((fail+1)); echo "FAIL: $*"; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
mission="$RW_SOURCE_DIR/tests/data/gap/wear-mission.yaml"
case_short="$RW_SOURCE_DIR/tests/data/gap/loco-r183-short.yaml"

# synth with no effect and no noise: the file format, and at 0 km the new S1002 values of every wheel
# (EN 15313 / UIC 510-2 nominal S1002: Sh 28 mm, Sd 32.5 mm, qR 10.8 mm)
"$RAILWEAR" gap synth --case "$mission" --noise 0 --visit-km 100 --out "$tmp/w0.csv" > "$tmp/s0.out" 2> "$tmp/err" \
  && ok || bad "synth of the mission failed: $(cat "$tmp/err")"
python3 - "$tmp/w0.csv" <<'PY' && ok || bad "wear synth file"
import statistics, sys
lines = open(sys.argv[1]).read().splitlines()
assert lines[0] == '# railwear-measured 1', lines[0]
rows = [l.split(',') for l in lines if not l.startswith('#')]
hdr, rows = rows[0], rows[1:]
assert hdr[0] == 'distance_km' and len(hdr) == 1 + 24, hdr
for k in range(1, 5):
    for s in ('left', 'right'):
        for p in ('Sh', 'Sd', 'qR'):
            assert 'ws%d_%s_%s_mm' % (k, s, p) in hdr, (k, s, p)
assert [float(r[0]) for r in rows] == [100.0 * i for i in range(7)], [r[0] for r in rows]
first = dict(zip(hdr, rows[0]))
for p, ref in (('Sh', 28.0), ('Sd', 32.5), ('qR', 10.8)):
    v = [float(first[c]) for c in hdr if c.endswith('_%s_mm' % p) and first[c] != '']
    assert len(v) >= 6 and abs(statistics.median(v) - ref) < 0.05, (p, v)
# the leading outer wheel of right-hand curves (ws1 left) loses flange thickness
sd = [float(r[hdr.index('ws1_left_Sd_mm')]) for r in rows if r[hdr.index('ws1_left_Sd_mm')] != '']
assert sd[-1] < sd[0] - 0.3, sd
PY

# bad combinations: exit 2 with a message naming the file, no output directory left
"$RAILWEAR" gap --measured "$tmp/w0.csv" --case "$case_short" --out "$tmp/o1" 2> "$tmp/err"; rc=$?
[ $rc -eq 2 ] && grep -q "must be a mission" "$tmp/err" && [ ! -e "$tmp/o1" ] && ok || bad "wear file vs case: rc $rc $(cat "$tmp/err")"
printf '# railwear-measured 1\ns_m,ws0L_Y_N\n1,2\n2,3\n' > "$tmp/track.csv"
"$RAILWEAR" gap --measured "$tmp/track.csv" --case "$mission" --out "$tmp/o2" 2> "$tmp/err"; rc=$?
[ $rc -eq 2 ] && grep -q "must be a dynamics case" "$tmp/err" && [ ! -e "$tmp/o2" ] && ok || bad "track file vs mission: rc $rc $(cat "$tmp/err")"
printf '# railwear-measured 1\ndistance_km,ws5_left_Sh_mm\n0,28\n100,28.1\n' > "$tmp/col.csv"
"$RAILWEAR" gap --measured "$tmp/col.csv" --case "$mission" --out "$tmp/o3" 2> "$tmp/err"; rc=$?
[ $rc -eq 2 ] && grep -q "col.csv.*unknown wear outcome 'ws5_left_Sh_mm'" "$tmp/err" && [ ! -e "$tmp/o3" ] && ok \
  || bad "unknown wear column: rc $rc $(cat "$tmp/err")"
"$RAILWEAR" gap synth --case "$case_short" --distance 100 --out "$tmp/x.csv" 2> "$tmp/err"; rc=$?
[ $rc -eq 2 ] && grep -q "for a mission" "$tmp/err" && [ ! -e "$tmp/x.csv" ] && ok || bad "--distance with a case: rc $rc $(cat "$tmp/err")"

# flange friction withheld: the file keeps no trace of it
"$RAILWEAR" gap synth --case "$mission" --effect friction=0.36,0.2 --noise 0.03 --seed 12 --out "$tmp/wf.csv" \
  > "$tmp/s1.out" 2> "$tmp/err" && grep -q "friction.mu_flange=0.2" "$tmp/s1.out" && ok || bad "synth friction: $(cat "$tmp/err")"
if grep -qiE "friction|mu_flange|effect|synth" "$tmp/wf.csv"; then bad "the measured file carries a trace of the effect"; else ok; fi
# the diagnosis (two candidates: each run is a wear campaign; the full library is in docs/gap.md)
"$RAILWEAR" gap --measured "$tmp/wf.csv" --case "$mission" --out "$tmp/diag" --json --threads 2 --effects friction,traction \
  > "$tmp/diag.json" 2> "$tmp/err" && ok || bad "wear diagnosis failed: $(tail -5 "$tmp/err")"
python3 - "$tmp/diag.json" "$tmp/diag" <<'PY' && ok || bad "wear diagnosis result: $(head -c 3000 "$tmp/diag.json")"
import csv, gzip, json, os, sys
s = json.load(open(sys.argv[1]))
assert s['data'] == 'wear_outcomes' and s['alignment']['lag_m'] == 0
assert s['significant'] is True
top = s['ranking'][0]
assert top['effect'] == 'friction' and top['fitted'], top
assert top['shrink'] >= 0.5, top['shrink']
assert abs(top['params']['mu_flange'] - 0.2) <= 0.04 and abs(top['params']['mu'] - 0.36) <= 0.04, top['params']
zones = {z['zone']: z['share'] for z in s['where_by_zone']}
assert zones.get('flange root', 0) + zones.get('flange flank', 0) >= 0.7, zones
assert s['where'][0]['zone'] in ('flange root', 'flange flank'), s['where'][0]
tr = list(csv.DictReader(gzip.open(os.path.join(sys.argv[2], 'traces.csv.gz'), 'rt')))
d = [float(r['distance_km']) for r in tr]
held = [int(r['heldout']) for r in tr]
assert all(h == (x > 0.5 * d[-1]) for x, h in zip(d, held)), list(zip(d, held))
for f in ('summary.json', 'traces.csv.gz', 'gap.svg', 'gap.png'):
    assert os.path.getsize(os.path.join(sys.argv[2], f)) > 0, f
PY
"$RAILWEAR" report "$tmp/diag" > /dev/null 2> "$tmp/err" && grep -q "wear outcomes against distance" "$tmp/diag/report.html" \
  && grep -q 'id="svg-gap_traces"' "$tmp/diag/report.html" && ok || bad "wear gap report: $(cat "$tmp/err")"
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
