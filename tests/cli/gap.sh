#!/usr/bin/env bash
# `railwear gap` (issue 9): the effect list, the measured-data reader's errors (exit 2, file:line),
# `gap synth` (no trace of the effect in the file; bad effects refused), and one diagnosis with the
# rail roll withheld on a short R = 183 m case: the gap is placed in the curve body, rail roll is
# ranked first, significant, and the held-out gap shrinks by at least half.
set -u
pass=0; fail=0
ok() { pass=$((pass+1)); }
bad() { fail=$((fail+1)); echo "FAIL: $*"; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
case_short="$RW_SOURCE_DIR/tests/data/gap/loco-r183-short.yaml"

# effect list: the names the issue asks for, each with bounded parameters
"$RAILWEAR" gap --list-effects --json > "$tmp/effects.json" && python3 - "$tmp/effects.json" <<'PY' && ok || bad "list-effects"
import json, sys
e = {x['name']: x for x in json.load(open(sys.argv[1]))['effects']}
for n in ('rail_roll', 'gauge_offset', 'friction', 'traction', 'cog_offset', 'worn_rail', 'rail_inclination',
          'creep_saturation', 'irregularity'):
    assert n in e, n
    for p in e[n]['params']:
        assert p['min'] < p['max'] and p['min'] <= p['probe'] <= p['max'], (n, p)
PY

# bad effect arguments: exit 2 with a message
"$RAILWEAR" gap synth --case "$case_short" --effect nosuch --out "$tmp/x.csv" 2> "$tmp/err"; rc=$?
[ $rc -eq 2 ] && grep -q "unknown effect" "$tmp/err" && [ ! -e "$tmp/x.csv" ] && ok || bad "unknown effect: rc $rc $(cat "$tmp/err")"
"$RAILWEAR" gap synth --case "$case_short" --effect gauge_offset=20 --out "$tmp/x.csv" 2> "$tmp/err"; rc=$?
[ $rc -eq 2 ] && grep -q "outside" "$tmp/err" && [ ! -e "$tmp/x.csv" ] && ok || bad "out-of-bounds value: rc $rc $(cat "$tmp/err")"
"$RAILWEAR" gap synth --case "$case_short" --effect friction=0.3 --out "$tmp/x.csv" 2> "$tmp/err"; rc=$?
[ $rc -eq 2 ] && grep -q "expected 2" "$tmp/err" && ok || bad "missing friction value: rc $rc $(cat "$tmp/err")"

# malformed measured files: exit 2 naming file and line, no output directory left
bad_file() { # name expected-line expected-text content
    printf '%b' "$4" > "$tmp/$1.csv"
    "$RAILWEAR" gap --measured "$tmp/$1.csv" --case "$case_short" --out "$tmp/out_$1" 2> "$tmp/err"; local rc=$?
    if [ $rc -eq 2 ] && grep -q "$1.csv:$2: .*$3" "$tmp/err" && [ ! -e "$tmp/out_$1" ]; then ok
    else bad "$1: rc $rc, expected line $2 '$3': $(cat "$tmp/err")"; fi
}
bad_file noheader 1 "railwear-measured" 's_m,ws0L_Y_N\n1,2\n'
bad_file badaxis 3 "expected the axis" '# railwear-measured 1\n# case: x\ntime,ws0L_Y_N\n1,2\n2,3\n'
bad_file decreasing 5 "does not increase" '# railwear-measured 1\ns_m,ws0L_Y_N\n1,2\n2,3\n1.5,4\n'
bad_file nan 4 "not a finite number" '# railwear-measured 1\ns_m,ws0L_Y_N\n1,2\n2,nan\n'
bad_file fields 3 "fields; expected 3" '# railwear-measured 1\ns_m,ws0L_Y_N,ws0R_Y_N\n1,2\n'
bad_file dupmeta 3 "given twice" '# railwear-measured 1\n# case: a\n# case: b\ns_m,ws0L_Y_N\n1,2\n2,3\n'
printf '# railwear-measured 1\ns_m,ws0L_Z_N\n1,2\n2,3\n' > "$tmp/chan.csv"
"$RAILWEAR" gap --measured "$tmp/chan.csv" --case "$case_short" --out "$tmp/out_chan" 2> "$tmp/err"; rc=$?
[ $rc -eq 2 ] && grep -q "unknown channel 'ws0L_Z_N'" "$tmp/err" && ok || bad "unknown channel: rc $rc $(cat "$tmp/err")"

# synth: rail roll on; the file names no effect and has gaps
"$RAILWEAR" gap synth --case "$case_short" --effect rail_roll --seed 5 --out "$tmp/rr.csv" > "$tmp/synth.out" 2> "$tmp/err" \
  && ok || bad "synth failed: $(cat "$tmp/err")"
grep -q "rail_roll.pad_k_roll_kNm_per_rad=" "$tmp/synth.out" && ok || bad "synth does not say what it drew: $(cat "$tmp/synth.out")"
# (channel names such as ws0L_rail_roll_mrad are data, not a trace)
if sed 's/rail_roll_mrad//g' "$tmp/rr.csv" | grep -qiE "rail_roll|pad_k|effect|synth|flexib"; then
    bad "the measured file carries a trace of the effect"; else ok; fi
python3 - "$tmp/rr.csv" <<'PY' && ok || bad "synth file content"
import sys
lines = open(sys.argv[1]).read().splitlines()
assert lines[0] == '# railwear-measured 1'
hdr = [l for l in lines if not l.startswith('#')][0].split(',')
rows = [l.split(',') for l in lines if not l.startswith('#')][1:]
assert hdr[0] == 's_m' and 'ws0_gauge_dyn_mm' in hdr and 'ws0L_Y_N' in hdr, hdr[:5]
assert len(rows) > 150, len(rows)
missing = sum(f == '' for r in rows for f in r[1:])
assert missing > 0, 'no missing values'
PY

# diagnosis with rail roll withheld (full library; under the sanitizers, which make it several times
# slower, four candidates are enough to exercise every code path)
lib=()
if grep -q __asan_init "$RAILWEAR" 2>/dev/null; then lib=(--effects rail_roll,gauge_offset,worn_rail,friction); fi
"$RAILWEAR" gap --measured "$tmp/rr.csv" --case "$case_short" --out "$tmp/diag" --json --threads 2 "${lib[@]}" > "$tmp/diag.json" 2> "$tmp/err" \
  && ok || bad "diagnosis failed: $(cat "$tmp/err")"
python3 - "$tmp/diag.json" "$tmp/diag" <<'PY' && ok || bad "diagnosis result: $(head -c 3000 "$tmp/diag.json")"
import json, os, sys
s = json.load(open(sys.argv[1]))
assert s['significant'] is True
top = s['ranking'][0]
assert top['effect'] == 'rail_roll' and top['fitted'], top
assert top['shrink'] >= 0.5, top['shrink']
assert s['where_by_zone'][0]['zone'].startswith('curve'), s['where_by_zone'][:2]
chans = [w['channel'] for w in s['where_by_channel'][:5]]
assert 'gauge_dyn_mm' in chans and ('Y_N' in chans or 'Q_N' in chans), chans
assert abs(s['alignment']['lag_m']) <= 2.5 and s['alignment']['missing'] > 0
for f in ('summary.json', 'traces.csv.gz', 'gap.svg', 'gap.png'):
    assert os.path.getsize(os.path.join(sys.argv[2], f)) > 0, f
PY
# the report of the gap directory: summary table first with the summary's ranking, the where bars
# and the traces plot, whose data are the traces file's columns
"$RAILWEAR" report "$tmp/diag" > "$tmp/rep.out" 2> "$tmp/err" && grep -q "gap report" "$tmp/rep.out" && ok \
  || bad "gap report failed: $(cat "$tmp/err")"
python3 - "$tmp/diag" <<'PY' && ok || bad "gap report.html"
import csv, gzip, json, re, sys
d = sys.argv[1]
text = open(d + '/report.html', encoding='utf-8').read()
s = json.load(open(d + '/summary.json'))
assert text.index('id="summary"') < text.index('<svg'), 'summary table not first'
top = s['ranking'][0]
m = re.search(r'<th>1\. ([a-z_]+)</th><td>held-out RMS ([0-9.]+) -&gt; ([0-9.]+), shrink ([0-9.]+) %', text)
assert m and m.group(1) == top['effect'], m and m.groups()
assert abs(float(m.group(4)) - 100 * top['shrink']) < 0.06, (m.groups(), top['shrink'])
for fig in ('svg-gap_where', 'svg-gap_traces'): assert 'id="%s"' % fig in text, fig
assert 'explained by rail_roll' in text
# the plotted measured trace of the first panel is a traces.csv.gz column, point for point
rows = [r for r in csv.reader(l for l in open(d + '/plots/gap_traces.csv') if not l.startswith('#'))][1:]
first = [r for r in rows if r[0] == '1' and r[1] == 'line' and r[2] == 'measured']
tr = {round(float(t['s_m']), 3): t for t in csv.DictReader(gzip.open(d + '/traces.csv.gz', 'rt'))}
cols = [c for c in next(iter(tr.values())) if c.endswith('_measured')]
def same(c):
    for a in first:
        t = tr.get(round(float(a[3]), 3))
        if t is None or abs(float(a[4]) - float(t[c])) > 1e-6 * max(1.0, abs(float(t[c]))): return False
    return True
assert len(first) > 0.9 * len(tr), (len(first), len(tr))
assert any(same(c) for c in cols), 'plotted measured trace is no traces.csv.gz column'
PY
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
