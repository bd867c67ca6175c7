#!/usr/bin/env bash
# railwear sim on every shipped case (missions/cases/*.yaml), shortened with --distance (and --start for
# metro-r100 and loco-r183-flex, to enter the curve) so that the test stays quick. Checks per case: exit 0; the three
# outputs exist, no temporary left; the .csv.gz files are valid gzip with the documented columns and at
# least one row; every number finite; summary.json parses, its numbers are finite and it has the
# documented keys; sim_time_s equals the requested distance / speed (the outputs do not decide it).
# Physics (metro-r100, R = 100 m at 20 km/h): the leading outer (left) wheel runs in flange contact in the
# curve body: contact angle above the flange threshold (0.6 rad = 34.4 deg: the flange flank side of the
# S1002 flange root, EN 13715) on at least 80 % of the samples and the flange flag set; the Nadal limit in the summary equals
# (tan 70deg - mu)/(1 + mu tan 70deg) computed here from the friction in use (1.200 for mu 0.36); the
# leading outer wheel's Y/Q stays below that limit (no flange climb at 20 km/h).
# loco-r183-flex: flexible-track columns present and the dynamic gauge under the leading wheelset
# is wider than the nominal one in the curve (the flange force pushes the outer rail outward).
set -u
: "${RAILWEAR:?path of the railwear binary}"
: "${RW_SOURCE_DIR:?source tree}"
pass=0
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
ok() { pass=$((pass + 1)); }
ko() { fail=$((fail + 1)); echo "FAIL: $*" >&2; }

DIST=12 # metres simulated per case
for f in "$RW_SOURCE_DIR"/missions/cases/*.yaml; do
    name=$(basename "$f" .yaml)
    out="$tmp/$name"
    args=(--distance "$DIST")
    case "$name" in
    # start on the tangent / in the transition and run into the curve body (quasi-static curve entry)
    metro-r100) args=(--start 90 --distance 75) ;;   # ws0 97 -> 172 m; curve body 120..220 m
    loco-r183-flex) args=(--start 160 --distance 40) ;; # ws0 166 -> 206 m; curve body 180..420 m
    esac
    "$RAILWEAR" sim "$f" --out "$out" --json "${args[@]}" >"$tmp/$name.stdout" 2>"$tmp/$name.stderr"
    rc=$?
    if [ "$rc" -ne 0 ]; then
        ko "$name: exit $rc: $(head -c 600 "$tmp/$name.stderr")"
        continue
    fi
    ok
    ls -d "$out".tmp-* >/dev/null 2>&1 && ko "$name: temporary directory left" || ok
    dist=${args[-1]}
    res=$(python3 - "$out" "$f" "$name" "$dist" "$tmp/$name.stdout" <<'PYEOF'
import csv, gzip, json, math, os, re, sys
# flange contact = contact angle above the flange threshold the model uses (dyn_contact_material
# flange_angle_rad = 0.6 rad, beyond the S1002 tread and flange root fillet)
FLANGE_DEG = math.degrees(0.6)
out, case_file, name, dist, stdout_file = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4]), sys.argv[5]
res = []
def check(cond, what):
    res.append("ok" if cond else "ko")
    if not cond:
        print("%s: %s" % (name, what), file=sys.stderr)

for fn in ("timeseries.csv.gz", "contacts.csv.gz", "summary.json"):
    check(os.path.isfile(os.path.join(out, fn)), "missing " + fn)

def read_csv(fn):
    try:
        with gzip.open(os.path.join(out, fn), "rt") as fh:
            rows = list(csv.reader(fh))
        return rows[0], rows[1:]
    except Exception as e:
        check(False, "%s is not a valid gzip CSV: %s" % (fn, e))
        return [], []

def finite_rows(head, rows, fn, skip=()):
    bad = 0
    for r in rows:
        if len(r) != len(head):
            bad += 1
            continue
        for h, v in zip(head, r):
            if h in skip:
                continue
            try:
                x = float(v)
                if not math.isfinite(x):
                    bad += 1
            except ValueError:
                bad += 1
    check(bad == 0, "%s: %d bad or non-finite fields" % (fn, bad))

try:
    summary = json.load(open(os.path.join(out, "summary.json")))
except Exception as e:
    summary = {}
    check(False, "summary.json does not parse: %s" % e)
try:
    printed = json.load(open(stdout_file))
    check(printed == summary, "--json output differs from summary.json")
except Exception as e:
    check(False, "--json output does not parse: %s" % e)

flex = bool(summary.get("flexible_track"))
head, rows = read_csv("timeseries.csv.gz")
want = ["t_s", "s_m", "v_kmh"]
for k in range(4):
    want += ["ws%d_%s" % (k, c) for c in ("s_m", "y_mm", "aoa_mrad", "sumY_N")]
    for s in "LR":
        want += ["ws%d%s_%s" % (k, s, c) for c in ("Y_N", "Q_N", "YQ", "y_wheel_mm", "y_rail_mm",
                 "contact_angle_deg", "xi", "eta", "phi_per_m", "Tgamma_N", "flange")]
        if flex:
            want += ["ws%d%s_rail_roll_mrad" % (k, s), "ws%d%s_rail_dy_mm" % (k, s)]
    if flex:
        want += ["ws%d_gauge_dyn_mm" % k, "ws%d_gauge_widening_mm" % k]
missing = [c for c in want if c not in head]
check(not missing, "timeseries columns missing: %s" % missing[:6])
check(len(rows) >= 5, "timeseries has %d rows" % len(rows))
finite_rows(head, rows, "timeseries.csv.gz")
chead, crows = read_csv("contacts.csv.gz")
cwant = ["t_s", "s_m", "wheelset", "side", "y_wheel_mm", "y_rail_mm", "N_N", "a_mm", "b_mm", "xi", "eta",
         "phi_per_mm", "Fx_N", "Fy_N", "V_mps", "contact_angle_rad", "mu"]
cmiss = [c for c in cwant if c not in chead]
check(not cmiss, "contacts columns missing: %s" % cmiss)
check(len(crows) > 0, "no contact records")
finite_rows(chead, crows, "contacts.csv.gz", skip=("side",))
if chead and "side" in chead:
    i = chead.index("side")
    check(all(r[i] in ("L", "R") for r in crows), "contacts side not L/R")

def numbers(x, path="summary"):
    if isinstance(x, bool):
        return
    if isinstance(x, (int, float)):
        check(math.isfinite(x), "%s is not finite" % path)
    elif isinstance(x, dict):
        for k, v in x.items():
            numbers(v, path + "." + k)
    elif isinstance(x, list):
        for i, v in enumerate(x):
            numbers(v, "%s[%d]" % (path, i))
numbers(summary)
for k in ("sim_time_s", "wall_time_s", "real_time_factor", "max_YQ", "max_sumY_N", "nadal_limit", "mu",
          "mu_flange", "speed_kmh", "wheels", "wheelsets"):
    check(k in summary, "summary lacks " + k)
wheels = summary.get("wheels", [])
check(len(wheels) == 8 and all(k in w for w in wheels for k in ("max_YQ", "max_Y_N", "max_Q_N", "max_dQQ",
      "nadal_limit", "flange_angle_deg")), "summary.wheels incomplete")
check(len(summary.get("wheelsets", [])) == 4, "summary.wheelsets incomplete")
v = summary.get("speed_kmh", 0) / 3.6
if v > 0:
    t = dist / v
    check(abs(summary.get("sim_time_s", 0) - t) <= 0.05 * t + 0.1,
          "sim_time_s %s, expected distance/speed = %.3f s" % (summary.get("sim_time_s"), t))

if name == "metro-r100":
    mu = summary.get("mu_flange", 0.36)
    tg = math.tan(math.radians(70.0))
    nadal = (tg - mu) / (1 + mu * tg)
    w0 = [w for w in wheels if w.get("wheelset") == 0 and w.get("side") == "left"]
    check(w0 and abs(w0[0]["nadal_limit"] - nadal) < 0.01,
          "Nadal limit %s, formula gives %.4f" % (w0[0]["nadal_limit"] if w0 else None, nadal))
    idx = {h: i for i, h in enumerate(head)}
    body = [r for r in rows if 135.0 <= float(r[idx["ws0_s_m"]]) <= 215.0]
    check(len(body) >= 10, "only %d samples in the curve body" % len(body))
    ang = [abs(float(r[idx["ws0L_contact_angle_deg"]])) for r in body]
    fl = [int(float(r[idx["ws0L_flange"]])) for r in body]
    share = sum(1 for a in ang if a >= FLANGE_DEG) / max(1, len(ang))
    check(share >= 0.8, "leading outer wheel: flange-range contact angle on %.0f %% of the curve samples "
          "(angles %s)" % (100 * share, [round(a, 1) for a in ang[:8]]))
    check(sum(fl) >= 0.8 * max(1, len(fl)), "leading outer wheel: flange flag on %d of %d samples" % (sum(fl), len(fl)))
    yq = [float(r[idx["ws0L_YQ"]]) for r in body]
    check(max(yq) < nadal, "leading outer wheel Y/Q %.3f reaches the Nadal limit %.3f" % (max(yq), nadal))

if name == "loco-r183-flex":
    idx = {h: i for i, h in enumerate(head)}
    if "ws0_gauge_widening_mm" in idx:
        body = [r for r in rows if float(r[idx["ws0_s_m"]]) >= 190.0]
        wid = [float(r[idx["ws0_gauge_widening_mm"]]) for r in body]
        check(wid and sum(wid) / len(wid) > 0.0, "mean dynamic gauge widening under ws0 %.3f mm is not > 0"
              % (sum(wid) / max(1, len(wid))))
print(" ".join(res))
PYEOF
)
    for r in $res; do
        if [ "$r" = ok ]; then ok; else ko "$name (see above)"; fi
    done
done
# a second run into the same directory replaces the previous output (nothing else left beside it)
rep="$tmp/replace"
"$RAILWEAR" sim "$RW_SOURCE_DIR/missions/cases/metro-r100-50.yaml" --out "$rep" --distance 2 >/dev/null 2>&1 &&
    "$RAILWEAR" sim "$RW_SOURCE_DIR/missions/cases/metro-r100-50.yaml" --out "$rep" --distance 3 --json >"$tmp/rep.json" 2>/dev/null
t=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["sim_time_s"])' "$rep/summary.json" 2>/dev/null)
python3 -c 'import sys; t=float(sys.argv[1]); sys.exit(0 if abs(t - 3/(50/3.6)) < 0.02 else 1)' "${t:-0}" && ok ||
    ko "second run did not replace the output (sim_time_s $t, expected $(python3 -c 'print(3/(50/3.6))'))"
[ "$(ls -d "$rep"* | wc -l)" -eq 1 ] && ok || ko "leftovers beside $rep: $(ls -d "$rep"*)"

# The whole metro-r100 run (100 m of steady tangent before the curve) at a 3x looser absolute tolerance:
# the leading outer wheel still runs in flange contact through the curve body. Without the solver's step
# limit its steps grew on the tangent until one passed over the whole curve (60 steps for 58 s, the
# vehicle centred and no curving force: Y/Q 0.03 everywhere).
loose="$tmp/metro-loose.yaml"
printf 'include: %s\nname: metro-r100-loose\nsolver:\n  rtol: 1.0e-4\n  atol_mm: 3.0e-3\n' \
    "$RW_SOURCE_DIR/missions/cases/metro-r100.yaml" >"$loose"
if "$RAILWEAR" sim "$loose" --out "$tmp/loose" >/dev/null 2>"$tmp/loose.stderr"; then
    ok
    python3 - "$tmp/loose/timeseries.csv.gz" <<'PYEOF' && ok || ko "metro-r100 at atol 3e-3 mm: no flange contact in the curve body"
import csv, gzip, sys
with gzip.open(sys.argv[1], "rt") as fh:
    rows = list(csv.reader(fh))
idx = {h: i for i, h in enumerate(rows[0])}
body = [r for r in rows[1:] if 135.0 <= float(r[idx["ws0_s_m"]]) <= 215.0]
fl = sum(int(float(r[idx["ws0L_flange"]])) for r in body)
print("metro-r100 at atol 3e-3 mm: leading outer wheel flange flag on %d of %d curve-body samples" % (fl, len(body)))
sys.exit(0 if len(body) >= 100 and fl >= 0.8 * len(body) else 1)
PYEOF
else
    ko "metro-r100 at atol 3e-3 mm: exit $?: $(head -c 600 "$tmp/loose.stderr")"
fi

n=$(ls "$RW_SOURCE_DIR"/missions/cases/*.yaml | wc -l)
[ "$n" -ge 4 ] && ok || ko "only $n shipped cases"
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
