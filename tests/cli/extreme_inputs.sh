#!/usr/bin/env bash
# Extreme but legal inputs (issue 8, docs/reliability.md): each run either exits 0 with every number in
# every output finite (summary.json, the .csv.gz and .csv files, profiles, checkpoint, plots, report),
# or, where a solver limit is documented, exits 1 with the message that says what to change — never
# hangs (each run under `timeout`), crashes or writes NaN. Inputs in tests/data/extreme/ (README there).
#   sim:      R = 50 m at 25 km/h (leading outer wheel in flange contact); 0.5 km/h (with 0.1 m output
#             intervals: runs, simulated time = distance / speed; with the case's 0.5 m: runs or the
#             CV_TOO_MUCH_WORK message with its hint); mu = 0.05 (every patch's tangential force within
#             mu N) and mu = 0.6 (default rtol: runs or the CV_CONV_FAILURE message with its hint;
#             rtol 2e-5: runs); a flange worn past the limits (qR 5.7 mm); a very worn measured wheel
#             (Car7813, MiniProf) on new 60E1, which is in two-point contact on both wheels of the
#             leading wheelset at every sample of the run (>= 2 patches per wheel in contacts.csv.gz).
#   campaign: R 50 m; 5 mm step thresholds (the step is limited by the wheel at 5 mm depth, max_steps 1
#             ends it: message and stopped_by); 1e-4 mm thresholds (stops at max_steps 3 with the
#             message, long before the distance); wheels past the qR limit at the start (interval 0 km
#             on ws1_left); the worn measured wheel.
#   bounds:   R 49 m in a mission and speed 0 in a case are outside the legal range: exit 2 naming them.
# Timeout per run RW_EXTREME_TIMEOUT (default 300 s; the ASan stage runs ~5x slower).
set -u
: "${RAILWEAR:?path of the railwear binary}"
: "${RW_SOURCE_DIR:?source tree}"
: "${RW_SHARED_DIR:?shared reference data}"
D="$RW_SOURCE_DIR/tests/data/extreme"
MEASURED="$RW_SHARED_DIR/reference/measured/Car7813_0001r.whl"
TO=${RW_EXTREME_TIMEOUT:-300}
pass=0
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
ok() { pass=$((pass + 1)); }
ko() { fail=$((fail + 1)); echo "FAIL: $*" >&2; }

# run NAME ARGS...: railwear under timeout; sets rc, out and err files $tmp/NAME.{stdout,stderr}
run() {
    local name=$1
    shift
    local t0=$SECONDS
    timeout "$TO" "$RAILWEAR" "$@" >"$tmp/$name.stdout" 2>"$tmp/$name.stderr"
    rc=$?
    echo "  $name: exit $rc in $((SECONDS - t0)) s"
    if [ "$rc" -eq 124 ]; then ko "$name: no result within $TO s (hang?)"; fi
    if [ "$rc" -gt 128 ]; then ko "$name: killed by signal $((rc - 128)): $(tail -c 600 "$tmp/$name.stderr")"; fi
}

# finite DIR: every number in every output file is finite (JSON refuses NaN/Infinity literals; text
# files must not hold nan/inf as a word, which is how printf writes them)
finite() {
    python3 - "$1" <<'PY'
import gzip, json, os, re, sys
bad = re.compile(rb"(?<![A-Za-z_])[-+]?(nan|inf|infinity)(?![A-Za-z_])", re.I)
n = 0
for root, _, files in os.walk(sys.argv[1]):
    for fn in files:
        p = os.path.join(root, fn)
        if fn.endswith(".png"):
            continue
        data = gzip.open(p).read() if fn.endswith(".gz") else open(p, "rb").read()
        if fn.endswith(".json"):
            def refuse(c):
                raise ValueError("non-finite literal " + c)
            json.loads(data, parse_constant=refuse)
        m = bad.search(data)
        if m:
            print("%s: non-finite value %r near byte %d" % (p, m.group(0), m.start()), file=sys.stderr)
            sys.exit(1)
        n += 1
if n < 3:
    print("only %d output files in %s" % (n, sys.argv[1]), file=sys.stderr)
    sys.exit(1)
PY
}

# expect_ok NAME DIR: exit 0, no temporary directory, outputs finite
expect_ok() {
    if [ "$rc" -ne 0 ]; then
        ko "$1: exit $rc: $(head -c 800 "$tmp/$1.stderr")"
        return 1
    fi
    ok
    if ls -d "$2".tmp-* >/dev/null 2>&1; then ko "$1: temporary directory left"; else ok; fi
    if finite "$2"; then ok; else ko "$1: non-finite output"; fi
}

# expect_ok_or_msg NAME DIR PATTERN: exit 0 with finite outputs, or exit 1 with PATTERN (grep -E) in
# the message, a hint line, and no output directory
expect_ok_or_msg() {
    if [ "$rc" -eq 0 ]; then
        expect_ok "$1" "$2"
        return
    fi
    if [ "$rc" -eq 1 ] && grep -Eq "$3" "$tmp/$1.stderr" && grep -q "hint:" "$tmp/$1.stderr"; then ok; else
        ko "$1: exit $rc without the expected message /$3/ and hint: $(head -c 800 "$tmp/$1.stderr")"
    fi
    if [ -e "$2" ] || ls -d "$2".tmp-* >/dev/null 2>&1; then ko "$1: a failed run left an output directory"; else ok; fi
}

# pycheck NAME SCRIPT ARGS...: python assertions on a run's outputs
pycheck() {
    local name=$1 script=$2
    shift 2
    if python3 -c "$script" "$@" 2>"$tmp/$name.py.err"; then ok; else ko "$name: $(tail -5 "$tmp/$name.py.err")"; fi
}

PY_CONTACTS='
import collections, csv, gzip, sys
rows = list(csv.DictReader(gzip.open(sys.argv[1] + "/contacts.csv.gz", "rt")))
'

echo "sim: R = 50 m"
run r50 sim "$D/sim-r50.yaml" --out "$tmp/r50" --start 55 --distance 15
expect_ok r50 "$tmp/r50" &&
    pycheck r50 "$PY_CONTACTS"'
# leading outer (left) wheel in flange contact (contact angle > 0.6 rad) on >= 80 % of the samples
ts = sorted({r["t_s"] for r in rows}, key=float)
fl = {r["t_s"] for r in rows if r["wheelset"] == "0" and r["side"] == "L" and float(r["contact_angle_rad"]) > 0.6}
assert len(ts) >= 20 and len(fl) >= 0.8 * len(ts), (len(fl), len(ts))
' "$tmp/r50"

echo "sim: speed near 0"
run slow sim "$D/sim-slow.yaml" --out "$tmp/slow" --start 90 --distance 1
expect_ok slow "$tmp/slow" &&
    pycheck slow '
import json, sys
s = json.load(open(sys.argv[1] + "/summary.json"))
want = 1.0 / (0.5 / 3.6)
assert abs(s["sim_time_s"] - want) < 0.01 * want, (s["sim_time_s"], want)
' "$tmp/slow"
printf 'include: %s\noutput: {interval_m: 0.5}\n' "$D/sim-slow.yaml" >"$tmp/slow-coarse.yaml"
run slow_coarse sim "$tmp/slow-coarse.yaml" --out "$tmp/slow_coarse" --start 90 --distance 1
expect_ok_or_msg slow_coarse "$tmp/slow_coarse" "CV_TOO_MUCH_WORK.*t = .* s, s = .* m"

echo "sim: friction mu = 0.05 and 0.6"
run mu_low sim "$D/sim-mu-low.yaml" --out "$tmp/mu_low" --start 115 --distance 15
expect_ok mu_low "$tmp/mu_low" &&
    pycheck mu_low "$PY_CONTACTS"'
import json, math
assert json.load(open(sys.argv[1] + "/summary.json"))["mu"] == 0.05
n = 0
for r in rows:
    mu, N = float(r["mu"]), float(r["N_N"])
    T = math.hypot(float(r["Fx_N"]), float(r["Fy_N"]))
    assert mu <= 0.05 + 1e-9 and T <= mu * N * 1.001 + 1.0, (mu, N, T)
    n += 1
assert n > 100, n
' "$tmp/mu_low"
run mu_high sim "$D/sim-mu-high.yaml" --out "$tmp/mu_high" --start 90 --distance 40
expect_ok_or_msg mu_high "$tmp/mu_high" "CV_CONV_FAILURE.*t = .* s, s = .* m"
printf 'include: %s\nsolver: {rtol: 2.0e-5}\n' "$D/sim-mu-high.yaml" >"$tmp/mu-high-tight.yaml"
run mu_high_tight sim "$tmp/mu-high-tight.yaml" --out "$tmp/mu_high_tight" --start 90 --distance 40
expect_ok mu_high_tight "$tmp/mu_high_tight" &&
    pycheck mu_high_tight 'import json, sys; assert json.load(open(sys.argv[1] + "/summary.json"))["mu"] == 0.6' \
        "$tmp/mu_high_tight"

echo "sim: flange worn past the limits"
pycheck flange_profile 'import json, sys; p = json.loads(sys.stdin.read()); assert p["qR"] < 6.5, p' \
    < <("$RAILWEAR" profile info "$D/s1002_flange_worn.csv" --json)
run flange sim "$D/sim-flange-worn.yaml" --out "$tmp/flange" --start 115 --distance 15
expect_ok flange "$tmp/flange" &&
    pycheck flange '
import json, sys
w = json.load(open(sys.argv[1] + "/summary.json"))["wheels"]
assert all(x["flange_angle_deg"] > 80 for x in w), [x["flange_angle_deg"] for x in w]
' "$tmp/flange"

echo "sim: very worn measured wheel, two-point contact for the whole run"
if [ ! -f "$MEASURED" ]; then
    ko "missing $MEASURED"
else
    printf 'include: %s\nvehicle:\n  include: %s\n  wheelset: {profile: %s}\n' "$D/sim-worn-measured.yaml" \
        "$RW_SOURCE_DIR/missions/vehicles/metro.yaml" "$MEASURED" >"$tmp/worn.yaml"
    run worn sim "$tmp/worn.yaml" --out "$tmp/worn" --start 115 --distance 40
    expect_ok worn "$tmp/worn" &&
        pycheck worn "$PY_CONTACTS"'
cnt = collections.Counter((r["t_s"], r["wheelset"], r["side"]) for r in rows)
ts = sorted({r["t_s"] for r in rows}, key=float)
assert len(ts) >= 70, len(ts)
for side in "LR":
    one = [t for t in ts if cnt[(t, "0", side)] < 2]
    assert not one, "wheelset 0 %s: fewer than 2 patches at t = %s" % (side, one[:5])
' "$tmp/worn"
fi

echo "campaign: R = 50 m, huge and tiny wear steps, worn wheels"
run c_r50 campaign "$D/mission-r50.yaml" --out "$tmp/c_r50" --distance 2 --threads 2
expect_ok c_r50 "$tmp/c_r50"
run c_huge campaign "$D/mission-step-huge.yaml" --out "$tmp/c_huge" --distance 1000 --threads 2
expect_ok c_huge "$tmp/c_huge" &&
    pycheck c_huge '
import csv, json, sys
rows = list(csv.DictReader(open(sys.argv[1] + "/history.csv")))
assert len(rows) == 2 and rows[1]["limited_by"] == "wheel", rows[1]["limited_by"]
depth = max(float(v) for k, v in rows[1].items() if k.endswith("_depth_mm"))
assert abs(depth - 5.0) < 0.05, depth
s = json.load(open(sys.argv[1] + "/summary.json"))
assert s["stopped_by"] == "max_steps" and s["steps"] == 1 and s["distance_km"] < 1000, s
' "$tmp/c_huge"
grep -q "stopped after max_steps = 1 wear steps" "$tmp/c_huge.stderr" && ok || ko "c_huge: no max_steps message"
run c_tiny campaign "$D/mission-step-tiny.yaml" --out "$tmp/c_tiny" --distance 100 --threads 2
expect_ok c_tiny "$tmp/c_tiny" &&
    pycheck c_tiny '
import csv, json, sys
rows = list(csv.DictReader(open(sys.argv[1] + "/history.csv")))
assert len(rows) == 4 and all(r["limited_by"] == "wheel" for r in rows[1:]), [r["limited_by"] for r in rows]
s = json.load(open(sys.argv[1] + "/summary.json"))
assert s["stopped_by"] == "max_steps" and s["steps"] == 3 and s["distance_km"] < 50, s
' "$tmp/c_tiny"
grep -q "stopped after max_steps = 3 wear steps at .* of 100.000 km" "$tmp/c_tiny.stderr" && ok ||
    ko "c_tiny: no max_steps message: $(cat "$tmp/c_tiny.stderr")"
run c_flange campaign "$D/mission-flange-worn.yaml" --out "$tmp/c_flange" --distance 1 --threads 2
expect_ok c_flange "$tmp/c_flange" &&
    pycheck c_flange '
import json, sys
s = json.load(open(sys.argv[1] + "/summary.json"))
assert s["reprofiling_interval_km"] == 0 and s["limiting_parameter"] == "qR" and s["limiting_wheel"] == "ws1_left", s
' "$tmp/c_flange"
grep -q "reprofiling interval: 0 km (limiting parameter qR on wheel ws1_left)" "$tmp/c_flange.stdout" && ok ||
    ko "c_flange: $(cat "$tmp/c_flange.stdout")"
if [ -f "$MEASURED" ]; then
    printf 'include: %s\nname: extreme-worn-measured\nwheel_profile: %s\n' "$D/mission-tangent.yaml" "$MEASURED" \
        >"$tmp/worn-mission.yaml"
    run c_worn campaign "$tmp/worn-mission.yaml" --out "$tmp/c_worn" --distance 1 --threads 2
    expect_ok c_worn "$tmp/c_worn" &&
        pycheck c_worn '
import csv, sys
r0 = list(csv.DictReader(open(sys.argv[1] + "/history.csv")))[0]
assert abs(float(r0["ws1_left_qR_mm"]) - 7.598) < 0.01, r0["ws1_left_qR_mm"]
' "$tmp/c_worn"
fi

echo "just outside the legal range: exit 2 naming the key"
sed 's/radius_m: 50,/radius_m: 49,/' "$D/mission-r50.yaml" >"$tmp/r49.yaml"
sed -i "s|\.\./\.\./\.\./missions/|$RW_SOURCE_DIR/missions/|" "$tmp/r49.yaml"
run r49 campaign "$tmp/r49.yaml" --out "$tmp/c_r49" --distance 1
[ "$rc" -eq 2 ] && grep -q "r49.yaml:[0-9][0-9]*: radius_m = 49 is out of range" "$tmp/r49.stderr" && [ ! -e "$tmp/c_r49" ] && ok ||
    ko "R 49 m: exit $rc: $(cat "$tmp/r49.stderr")"
printf 'include: %s\nspeed_kmh: 0\n' "$D/sim-slow.yaml" >"$tmp/v0.yaml"
run v0 sim "$tmp/v0.yaml" --out "$tmp/v0" --distance 1
[ "$rc" -eq 2 ] && grep -q "v0.yaml:[0-9][0-9]*: speed_kmh must be > 0" "$tmp/v0.stderr" && [ ! -e "$tmp/v0" ] && ok ||
    ko "speed 0: exit $rc: $(cat "$tmp/v0.stderr")"

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
