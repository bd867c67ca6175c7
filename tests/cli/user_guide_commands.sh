#!/usr/bin/env bash
# Every command documented in docs/user-guide.md is run by a test. The guide's synopsis lines (lines
# that start with `railwear ` inside ``` blocks) are parsed into command forms: the command words
# before the first placeholder or option ("profile info", "sim", ...); when several synopses share
# the same words, the first option tells them apart ("conicity --dr", "conicity --wheel"). Each form
# must have an example below (ex_<words>[_<option>]), built from shipped data, that exits 0 and whose
# output is checked (JSON keys and values, files written, CSV columns). The test fails if the guide
# documents a form without an example, if an example's form is no longer documented, if `railwear`
# lists a command the guide does not document, or if a form's --help has no usage line with the
# guide's command words or does not mention an option of the guide's synopsis.
set -u
: "${RAILWEAR:?path of the railwear binary}" "${RW_SOURCE_DIR:?source dir}"
GUIDE="$RW_SOURCE_DIR/docs/user-guide.md"
SRC="$RW_SOURCE_DIR"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0
fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*" >&2; }

# run NAME command...: stdout -> $tmp/NAME.out, stderr -> $tmp/NAME.err; exit code 0 expected.
run() {
    local name=$1; shift
    "$@" > "$tmp/$name.out" 2> "$tmp/$name.err"
    local rc=$?
    if [ "$rc" -eq 0 ]; then ok; return 0; fi
    bad "$name: '$*' exited $rc: $(head -c 600 "$tmp/$name.err")"
    return 1
}
# pycheck DESCRIPTION ARGS... <<'PY' ... PY: a python3 check, its assertion message on failure.
pycheck() {
    local what=$1; shift
    if python3 - "$@" > "$tmp/py.out" 2>&1; then ok; else bad "$what: $(tail -n 3 "$tmp/py.out")"; fi
}
nonempty() { # nonempty DESCRIPTION FILE...
    local what=$1 f; shift
    for f in "$@"; do [ -s "$f" ] && ok || bad "$what: ${f#"$tmp"/} missing or empty"; done
}

[ -f "$GUIDE" ] || { echo "FAIL: $GUIDE not found"; exit 1; }

# ---- the guide's synopses -> forms ---------------------------------------------------------------
# One line per form: form <TAB> command words <TAB> distinguishing option or "-" <TAB> the options of
# the synopsis (continuation lines included).
python3 - "$GUIDE" > "$tmp/forms" <<'PY' || { echo "FAIL: cannot parse the guide's synopses"; exit 1; }
import re, sys
lines = open(sys.argv[1], encoding='utf-8').read().split('\n')
syn, fence, cur = [], False, None
for ln in lines:
    if ln.lstrip().startswith('```'):
        fence = not fence; cur = None; continue
    if not fence:
        continue
    if ln.startswith('railwear '):
        cur = [ln]; syn.append(cur)
    elif cur is not None and ln[:1] in (' ', '\t') and ln.strip().startswith('['):
        cur.append(ln)          # continuation of the synopsis above
    else:
        cur = None
forms = []
for s in syn:
    toks = s[0].split()[1:]
    words = []
    for t in toks:
        if re.fullmatch(r'[a-z][a-z0-9-]*', t): words.append(t)
        else: break
    if not words:
        sys.exit('synopsis without command words: ' + s[0])
    nxt = toks[len(words)] if len(toks) > len(words) else ''
    opts = sorted(set(re.findall(r'(?<![\w-])--[a-z][a-z0-9-]*', ' '.join(s))))
    forms.append([' '.join(words), nxt, opts])
count = {}
for w, _, _ in forms: count[w] = count.get(w, 0) + 1
seen = set()
for w, nxt, opts in forms:
    form = w
    if count[w] > 1:
        if not nxt.startswith('--'):
            sys.exit('two synopses of "%s" not told apart by a leading option' % w)
        form = w + ' ' + nxt
    if form in seen:
        sys.exit('form "%s" documented twice' % form)
    seen.add(form)
    print('%s\t%s\t%s\t%s' % (form, w, nxt if count[w] > 1 else '-', ' '.join(opts)))
PY
nforms=$(wc -l < "$tmp/forms")
[ "$nforms" -ge 1 ] && ok || bad "no synopsis found in the guide"
echo "documented forms: $(cut -f1 "$tmp/forms" | paste -sd, -)"

# ---- examples, one per form --------------------------------------------------------------------

ex_profile_info() {
    run pi "$RAILWEAR" profile info s1002 --json || return
    pycheck "profile info s1002 --json (the guide's example values)" "$tmp/pi.out" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
assert j['kind'] == 'wheel', j
for k, want in (('Sh', 28.000), ('Sd', 32.500), ('qR', 10.794)):
    assert abs(j[k] - want) < 5e-4, (k, j[k], want)
assert 60 < j['flange_angle_deg'] < 80, j
PY
    run pit "$RAILWEAR" profile info s1002 || return
    grep -q "Sh" "$tmp/pit.out" && grep -q "28.000" "$tmp/pit.out" && ok || bad "profile info text output: $(cat "$tmp/pit.out")"
    # a rail file against its own built-in: no wear
    run pir "$RAILWEAR" profile info "$SRC/profiles/60e1_1in40.prr" --ref 60e1 --incline 1/40 --json || return
    pycheck "profile info rail --ref --incline --json" "$tmp/pir.out" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
assert j['kind'] == 'rail', j
assert abs(j['head_width'] - 72) < 0.5, j['head_width']
for k in ('W1', 'W3', 'worn_area_mm2'):
    assert abs(j[k]) < 1e-3, (k, j[k])
PY
}

ex_profile_gen() {
    run pg "$RAILWEAR" profile gen 60e1 --incline 1/40 --step 0.5 --out "$tmp/g.prr" || return
    nonempty "profile gen" "$tmp/g.prr"
    grep -q "point" "$tmp/g.prr" && ok || bad "profile gen .prr: no SIMPACK point block"
    run pgi "$RAILWEAR" profile info "$tmp/g.prr" --incline 1/40 --json || return
    pycheck "profile gen output read back" "$tmp/pgi.out" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
assert j['kind'] == 'rail' and abs(j['head_width'] - 72) < 0.5, j
PY
    run pgz "$RAILWEAR" profile gen s1002 --out "$tmp/w.csv.gz" || return
    if gzip -t "$tmp/w.csv.gz" 2> /dev/null && gzip -dc "$tmp/w.csv.gz" | grep -q '^-70'; then ok
    else bad "profile gen .csv.gz: not a gzip CSV starting at the flange back y = -70"; fi
}

ex_contact() {
    run ct "$RAILWEAR" contact --wheel s1002 --rail 60e1 --gauge 1435 --b2b 1360 --incline 1/40 --r0 460 \
        --y -2:2:0.5 --yaw 0 --gap-max 1 --out "$tmp/ct.csv" || return
    nonempty "contact" "$tmp/ct.csv"
    pycheck "contact table columns and rows" "$tmp/ct.csv" <<'PY'
import csv, sys
cols = ('y_mm yaw_rad roll_rad z_axle_mm dr_mm side point primary gap_mm x_track_mm y_track_mm '
        'z_track_mm y_wheel_mm z_wheel_mm y_rail_mm z_rail_mm rolling_radius_mm contact_angle_rad '
        'curv_wheel_per_mm curv_rail_per_mm A_per_mm B_per_mm').split()
rows = list(csv.DictReader(open(sys.argv[1])))
missing = [c for c in cols if c not in rows[0]]
assert not missing, 'documented columns missing: %s' % missing
ys = sorted({round(float(r['y_mm']), 6) for r in rows})
for y in (-2, -1.5, -1, -0.5, 0, 0.5, 1, 1.5, 2):
    assert y in ys, ('no row for y', y)
    for side in ('left', 'right'):
        assert any(float(r['y_mm']) == y and r['side'] == side and r['primary'] == '1' for r in rows), (y, side)
assert all(float(r['gap_mm']) <= 1 + 1e-9 for r in rows)
PY
    run ctl "$RAILWEAR" contact --wheel s1002 --rail 60e1 --y -1:1:0.5 --level --out "$tmp/ctl.csv" || return
    pycheck "contact --level holds roll at 0" "$tmp/ctl.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert rows and all(float(r['roll_rad']) == 0 for r in rows)
PY
}

ex_conicity_dr() {
    local dr="$SRC/tests/data/en15302/dr_E1.csv" ref="$SRC/tests/data/en15302/ref_conicity_E1.csv"
    run cd1 "$RAILWEAR" conicity --dr "$dr" --amplitude 3 --r0 460 --json || return
    pycheck "conicity --dr --amplitude --json" "$tmp/cd1.out" "$ref" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
for k in ('amplitude_mm', 'conicity', 'y0_mm', 'y1_mm', 'y2_mm', 'wavelength_m', 'e_r0_mm2'):
    assert k in j, k
ref = [l.split(',') for l in open(sys.argv[2]) if l[:1].isdigit()]
r = [float(x[1]) for x in ref if abs(float(x[0]) - 3) < 1e-9][0]
assert j['amplitude_mm'] == 3 and abs(j['conicity'] - r) < 0.005, (j['conicity'], r)
PY
    run cd2 "$RAILWEAR" conicity --dr "$dr" --json || return
    pycheck "conicity --dr table" "$tmp/cd2.out" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
for k in ('source', 'max_amplitude_mm', 'table'):
    assert k in j, k
a = [t['amplitude_mm'] for t in j['table']]
assert len(a) >= 5 and all(abs(y - x - 0.5) < 1e-9 for x, y in zip(a, a[1:])), a
assert a[-1] <= j['max_amplitude_mm'] + 1e-9 and all('conicity' in t for t in j['table'])
PY
}

ex_conicity_wheel() {
    run cw1 "$RAILWEAR" conicity --wheel s1002 --rail 60e1 --gauge 1435 --b2b 1360 --incline 1/40 --r0 460 \
        --amplitude 3 --json || return
    pycheck "conicity --wheel --rail --amplitude --json" "$tmp/cw1.out" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
for k in ('amplitude_mm', 'conicity', 'y0_mm', 'y1_mm', 'y2_mm', 'wavelength_m', 'e_r0_mm2'):
    assert k in j, k
assert j['amplitude_mm'] == 3 and 0.05 < j['conicity'] < 0.5, j   # S1002/60E1 1:40 ~ 0.17
PY
    run cw2 "$RAILWEAR" conicity --wheel "$SRC/profiles/s1002.prw" --rail "$SRC/profiles/60e1_1in40.prr" \
        --roll-free --json || return
    pycheck "conicity --wheel FILE --rail FILE --roll-free table" "$tmp/cw2.out" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
assert 'table' in j and len(j['table']) >= 3 and 'max_amplitude_mm' in j, j
assert all(0 < t['conicity'] < 5 for t in j['table']), j['table']    # flange contact: > 1 at large y
c3 = [t['conicity'] for t in j['table'] if t['amplitude_mm'] == 3]
assert c3 and 0.05 < c3[0] < 0.5, c3
PY
}

ex_patch() {
    run pa "$RAILWEAR" patch --wheel "$SRC/profiles/s1002.prw" --rail "$SRC/profiles/60e1_1in40.prr" \
        --y 1 --yaw 0.001 --roll 0 --fz 50000 --speed 2000 --mu 0.3 --G 82000 --nu 0.28 --creep fastsim \
        --gauge 1435 --b2b 1360 --r0 460 --json || return
    pycheck "patch --json: per side patches and totals" "$tmp/pa.out" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
keys = ('y_track_mm z_track_mm y_wheel_mm y_rail_mm contact_angle_rad penetration_mm a_mm b_mm creep_long '
        'creep_lat spin_per_mm fn_N fx_N fs_N pmax_MPa').split()
for side in ('left', 'right'):
    s = j[side]
    assert s['patches'], side
    for p in s['patches']:
        missing = [k for k in keys if k not in p]
        assert not missing, (side, missing)
        assert p['a_mm'] > 0 and p['b_mm'] > 0 and p['pmax_MPa'] > 0, p
    for k in ('fx_track_N', 'fy_track_N', 'fz_track_N'):
        assert k in s, (side, k)
    assert abs(s['fz_track_N'] - 50000) < 50, (side, s['fz_track_N'])   # pressed in until Fz = --fz
PY
}

ex_sim() {
    local d="$tmp/sim"
    run sim "$RAILWEAR" sim "$SRC/missions/cases/metro-r100.yaml" --out "$d" --json --start 90 --distance 20 || return
    nonempty "sim" "$d/timeseries.csv.gz" "$d/contacts.csv.gz" "$d/summary.json"
    ls -d "$d".tmp-* > /dev/null 2>&1 && bad "sim left its DIR.tmp-XXXXXX behind" || ok
    pycheck "sim outputs" "$d" "$tmp/sim.out" <<'PY'
import csv, gzip, json, sys
d = sys.argv[1]
out = json.load(open(sys.argv[2]))            # --json: exactly one JSON object on stdout
summ = json.load(open(d + '/summary.json'))
assert out == summ, 'stdout JSON differs from summary.json'
for k in ('max_YQ', 'max_sumY_N', 'nadal_limit', 'sim_time_s', 'wall_time_s', 'real_time_factor', 'wheels'):
    assert k in summ, k
assert abs(summ['distance_m'] - 20) < 1e-6, summ['distance_m']
ts = list(csv.DictReader(gzip.open(d + '/timeseries.csv.gz', 'rt')))
for c in ('t_s', 's_m', 'v_kmh', 'ws0_s_m', 'ws0_y_mm', 'ws0_aoa_mrad', 'ws0_sumY_N', 'ws0L_Y_N', 'ws0L_Q_N',
          'ws0L_YQ', 'ws0R_y_wheel_mm', 'ws0R_contact_angle_deg', 'ws3L_flange'):
    assert c in ts[0], 'timeseries column %s missing' % c
assert len(ts) >= 10 and abs(float(ts[0]['s_m']) - 90) < 15, (len(ts), ts[0]['s_m'])
assert sum(1 for _ in gzip.open(d + '/contacts.csv.gz', 'rt')) > len(ts)
PY
}

ex_campaign() {
    local d="$tmp/camp"
    run camp "$RAILWEAR" campaign "$SRC/tests/data/missions/tiny.yaml" --out "$d" --threads 1 --distance 1 --json \
        || return
    nonempty "campaign" "$d/history.csv" "$d/summary.json" "$d/checkpoint.txt" "$d/report.html" \
        "$d/profiles/step0000_ws1_left.prw" "$d/profiles/step0001_ws4_right.prw"
    ls "$d"/profiles/step0001_*.prr > /dev/null 2>&1 && ok || bad "campaign: no rail profiles of step 1"
    pycheck "campaign history and summary" "$d" "$tmp/camp.out" <<'PY'
import csv, json, sys
d = sys.argv[1]
out = json.load(open(sys.argv[2]))
summ = json.load(open(d + '/summary.json'))
for k in ('reprofiling_interval_km', 'limiting_parameter', 'limiting_wheel', 'distance_km', 'steps', 'cases',
          'wear_law', 'wall_s', 'threads', 'mpi_ranks', 'versions', 'inputs'):
    assert k in summ and k in out, k
if isinstance(summ['reprofiling_interval_km'], str):
    for k in ('projected_interval_km', 'projected_limiting_parameter', 'projected_limiting_wheel',
              'projection_basis_km'):
        assert k in summ, k
assert summ['distance_km'] == 1 and summ['steps'] >= 1 and summ['wear_law'] == 'usfd', summ
rows = list(csv.DictReader(open(d + '/history.csv')))
assert list(rows[0])[:4] == ['step', 'distance_km', 'step_km', 'limited_by'], list(rows[0])[:4]
assert rows[0]['limited_by'] == 'start' and len(rows) == summ['steps'] + 1, rows[0]
for c in ('ws1_left_Sh_mm', 'ws1_left_Sd_mm', 'ws1_left_qR_mm', 'ws1_left_depth_mm', 'ws4_right_Sd_mm'):
    assert c in rows[0], c
assert any(c.endswith('_W1_mm') for c in rows[0]) and any(c.endswith('_area_mm2') for c in rows[0])
PY
    # --resume of a finished run: nothing left to do, same result
    run campr "$RAILWEAR" campaign "$SRC/tests/data/missions/tiny.yaml" --out "$d" --resume --distance 1 --json \
        || return
    pycheck "campaign --resume of a finished run" "$tmp/campr.out" "$d" <<'PY'
import json, sys
a = json.load(open(sys.argv[1]))
assert a['steps'] == json.load(open(sys.argv[2] + '/summary.json'))['steps'] >= 1, a['steps']
PY
}

ex_demo() {
    local d="$tmp/demo"
    RAILWEAR_DATA_DIR="$SRC" run demo "$RAILWEAR" demo --distance 1 --out "$d" --threads 1 || return
    grep -q "reprofiling interval" "$tmp/demo.out" && ok || bad "demo: no reprofiling-interval line: $(cat "$tmp/demo.out")"
    nonempty "demo" "$d/history.csv" "$d/summary.json" "$d/report.html"
    pycheck "demo summary" "$d/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
assert s['distance_km'] == 1 and s['inputs']['mission_file'].endswith('missions/demo.yaml'), s
PY
}

ex_report() {
    local d="$tmp/sim"
    if [ ! -s "$d/summary.json" ]; then
        run rsim "$RAILWEAR" sim "$SRC/missions/cases/metro-r100.yaml" --out "$d" --start 90 --distance 20 || return
    fi
    rm -f "$d/report.html"
    run rep "$RAILWEAR" report "$d" || return
    nonempty "report" "$d/report.html" "$d/plots/sim_forces.svg" "$d/plots/sim_forces.png" "$d/plots/sim_forces.csv"
    grep -q '<svg' "$d/report.html" && grep -q 'id="summary"' "$d/report.html" && ! grep -q '<script' "$d/report.html" \
        && ok || bad "report.html: no summary table or inline SVG, or a script"
}

ex_plot() {
    # the Sh/Sd/qR plot of a campaign report rendered again from its CSV: same series, same points
    local d="$tmp/plotsrc"
    printf 'panel,kind,series,x,y\n' > "$d.bad.csv"
    printf '# title\n# panel 1: p; x = a [m]; y = b [N]\n# panel 2: q; x = c [m]; y = d [N]\npanel,kind,series,x,y\n' > "$d.csv"
    printf '1,line,one,0,1\n1,line,one,1,2\n1,markers,reference data,0.5,1.5\n2,hline,limit,,3\n2,line,two,0,4\n' >> "$d.csv"
    run plot "$RAILWEAR" plot "$d.csv" --out "$tmp/plotout" --grid 1x2 --size 900x400 || return
    nonempty "plot" "$tmp/plotout.svg" "$tmp/plotout.png" "$tmp/plotout.csv"
    pycheck "plot data round trip" "$d.csv" "$tmp/plotout.csv" <<'PY'
import sys
rows = lambda p: [l.strip() for l in open(p) if l.strip() and not l.startswith(('#', 'panel,'))]
a, b = rows(sys.argv[1]), rows(sys.argv[2])
norm = lambda r: [f if i < 3 else ('%g' % float(f) if f else '') for i, f in enumerate(r.split(','))]
assert sorted(map(norm, a)) == sorted(map(norm, b)), (a, b)
PY
    "$RAILWEAR" plot "$d.bad.csv" --out "$tmp/plotbad" > /dev/null 2> "$tmp/plotbad.err"
    [ $? -eq 2 ] && grep -q "plotsrc.bad.csv" "$tmp/plotbad.err" && grep -q "no data rows" "$tmp/plotbad.err" && ok \
        || bad "plot of a file without rows: $(cat "$tmp/plotbad.err")"
    printf 'panel,kind,series,x,y\n1,bars,a,1,2\n' > "$d.bad.csv"
    "$RAILWEAR" plot "$d.bad.csv" --out "$tmp/plotbad" > /dev/null 2> "$tmp/plotbad.err"
    [ $? -eq 2 ] && grep -q "plotsrc.bad.csv:2: kind 'bars'" "$tmp/plotbad.err" && [ ! -e "$tmp/plotbad.svg" ] && ok \
        || bad "plot of a bad kind: $(cat "$tmp/plotbad.err")"
}

GAP_CASE="$SRC/tests/data/gap/loco-r183-short.yaml"
ex_gap_list_effects() {
    run gle "$RAILWEAR" gap --list-effects --json || return
    pycheck "gap --list-effects --json" "$tmp/gle.out" <<'PY'
import json, sys
e = json.load(open(sys.argv[1]))['effects']
assert len(e) >= 9 and all(p['min'] < p['max'] for x in e for p in x['params']), e
PY
}

ex_gap_synth() {
    run gs "$RAILWEAR" gap synth --case "$GAP_CASE" --effect gauge_offset=3 --seed 2 --noise 0.01 --out "$tmp/gap.csv" \
        || return
    pycheck "gap synth output" "$tmp/gap.csv" <<'PY'
import sys
lines = open(sys.argv[1]).read().splitlines()
assert lines[0] == '# railwear-measured 1' and 'gauge' not in ' '.join(l for l in lines if l.startswith('#'))
hdr = [l for l in lines if not l.startswith('#')][0].split(',')
assert hdr[0] == 's_m' and len(hdr) == 49, hdr[:3]
PY
}

ex_gap_measured() {
    [ -s "$tmp/gap.csv" ] || "$RAILWEAR" gap synth --case "$GAP_CASE" --effect gauge_offset=3 --seed 2 --noise 0.01 \
        --out "$tmp/gap.csv" > /dev/null
    run gm "$RAILWEAR" gap --measured "$tmp/gap.csv" --case "$GAP_CASE" --out "$tmp/gapd" --json --threads 2 \
        --effects gauge_offset,traction || return
    nonempty "gap" "$tmp/gapd/summary.json" "$tmp/gapd/traces.csv.gz" "$tmp/gapd/gap.svg"
    pycheck "gap diagnosis of a 3 mm gauge offset" "$tmp/gm.out" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
top = s['ranking'][0]
assert s['significant'] and top['effect'] == 'gauge_offset', top
assert abs(top['params']['offset_mm'] - 3) < 0.5, top['params']
for k in ('where', 'where_by_zone', 'where_by_channel', 'alignment'):
    assert k in s, k
PY
}

# ---- every documented form has an example, and every example a documented form -----------------
fn_of() { echo "ex_$(echo "$1" | sed 's/--//g; s/[^A-Za-z0-9]\{1,\}/_/g')"; }
while IFS=$'\t' read -r form words tok opts; do
    fn=$(fn_of "$form")
    if ! declare -F "$fn" > /dev/null; then
        bad "the guide documents 'railwear $form' but this test has no example ($fn)"
        continue
    fi
    ok
    echo "-- railwear $form"
    "$fn"
done < "$tmp/forms"
for fn in $(declare -F | awk '$3 ~ /^ex_/ { print $3 }'); do
    cut -f1 "$tmp/forms" | while read -r form; do [ "$(fn_of "$form")" = "$fn" ] && echo y; done | grep -q y \
        && ok || bad "example $fn has no synopsis in the guide (command removed from the guide?)"
done

# ---- the program's command list is documented -------------------------------------------------
"$RAILWEAR" > "$tmp/list" 2>&1
awk '/^commands:/ { on = 1; next } on && /^  [a-z]/ { print $1 }' "$tmp/list" > "$tmp/cmds"
[ -s "$tmp/cmds" ] && ok || bad "'railwear' alone lists no commands: $(cat "$tmp/list")"
while read -r c; do
    cut -f2 "$tmp/forms" | awk '{ print $1 }' | grep -qx "$c" && ok \
        || bad "'railwear' lists the command '$c' but the guide has no synopsis for it"
done < "$tmp/cmds"

# ---- --help: a usage line with the guide's command words; the synopsis' options mentioned --------
while IFS=$'\t' read -r form words tok opts; do
    # shellcheck disable=SC2086
    "$RAILWEAR" $words --help > "$tmp/help" 2>&1
    rc=$?
    if [ "$rc" -ne 0 ]; then bad "railwear $words --help: exit $rc: $(head -c 300 "$tmp/help")"; continue; fi
    pycheck "railwear $words --help vs the guide's 'railwear $form'" "$tmp/help" "$words" "$tok" "$opts" <<'PY'
import re, sys
text, words, tok, opts = open(sys.argv[1]).read(), sys.argv[2], sys.argv[3], sys.argv[4].split()
usages = []
for ln in text.split('\n'):
    m = re.match(r'\s*(?:usage:\s*)?railwear\s+(.*)', ln)
    if not m:
        continue
    toks = m.group(1).split()
    w = []
    for t in toks:
        if re.fullmatch(r'[a-z][a-z0-9-]*', t): w.append(t)
        else: break
    usages.append((' '.join(w), toks[len(w)] if len(toks) > len(w) else ''))
assert any(u[0] == words for u in usages), 'no usage line "railwear %s ..." in: %s' % (words, usages)
if tok != '-':
    assert (words, tok) in usages, 'no usage line "railwear %s %s ..." in: %s' % (words, tok, usages)
missing = [o for o in opts if not re.search(r'(?<![\w-])' + re.escape(o) + r'(?![\w-])', text)]
assert not missing, 'options of the guide not in --help: %s' % missing
PY
done < "$tmp/forms"

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
