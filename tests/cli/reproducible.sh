#!/usr/bin/env bash
# Bit-for-bit reproducibility (issue 8, numerical hygiene): the same inputs give the same bytes.
#  - railwear sim twice on the same case (R 100 m curve, flange contact, seed 1): timeseries.csv.gz and
#    contacts.csv.gz identical after gunzip; summary.json identical once the timing keys (wall_time_s,
#    real_time_factor, table_build_s) are dropped.
#  - railwear campaign twice on tests/data/missions/short.yaml (two curve classes, several wear steps),
#    once with --threads 1 and once with --threads 2: history.csv, checkpoint.txt and every profile
#    of every step identical; summary.json identical without wall_s and threads, each step's
#    cases.csv without its wall_s column.
set -u
: "${RAILWEAR:?path of the railwear binary}"
: "${RW_SOURCE_DIR:?source tree}"
pass=0
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
ok() { pass=$((pass + 1)); }
ko() { fail=$((fail + 1)); echo "FAIL: $*" >&2; }

same() { # same FILE_A FILE_B WHAT
    if cmp -s "$1" "$2"; then ok; else ko "$3 differs: $(cmp "$1" "$2" 2>&1 | head -1)"; fi
}

# summary.json without the keys that measure time or the layout
strip_json() { # strip_json FILE KEY...
    python3 - "$@" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
for k in sys.argv[2:]:
    assert k in d, "key %s missing" % k
    del d[k]
print(json.dumps(d, sort_keys=True, indent=1))
PY
}

case_file="$RW_SOURCE_DIR/missions/cases/metro-r100.yaml"
for i in 1 2; do
    timeout 300 "$RAILWEAR" sim "$case_file" --out "$tmp/sim$i" --start 110 --distance 15 >/dev/null 2>"$tmp/sim$i.err" \
        && ok || ko "sim run $i: $(head -c 400 "$tmp/sim$i.err")"
done
for f in timeseries contacts; do
    if gzip -dc "$tmp/sim1/$f.csv.gz" >"$tmp/$f.1" && gzip -dc "$tmp/sim2/$f.csv.gz" >"$tmp/$f.2"; then
        [ "$(wc -l <"$tmp/$f.1")" -gt 10 ] && ok || ko "sim $f.csv.gz nearly empty"
        same "$tmp/$f.1" "$tmp/$f.2" "sim $f.csv"
    else
        ko "sim $f.csv.gz unreadable"
    fi
done
if strip_json "$tmp/sim1/summary.json" wall_time_s real_time_factor table_build_s >"$tmp/s1" &&
    strip_json "$tmp/sim2/summary.json" wall_time_s real_time_factor table_build_s >"$tmp/s2"; then
    same "$tmp/s1" "$tmp/s2" "sim summary.json (without timing)"
else
    ko "sim summary.json unreadable"
fi

mission="$RW_SOURCE_DIR/tests/data/missions/short.yaml"
for t in 1 2; do
    timeout 300 "$RAILWEAR" campaign "$mission" --out "$tmp/camp$t" --distance 1.5 --threads "$t" >/dev/null \
        2>"$tmp/camp$t.err" && ok || ko "campaign --threads $t: $(head -c 400 "$tmp/camp$t.err")"
done
rows=$(wc -l <"$tmp/camp1/history.csv")
[ "$rows" -ge 3 ] && ok || ko "campaign: only $rows history lines (want the start and >= 2 steps)"
same "$tmp/camp1/history.csv" "$tmp/camp2/history.csv" "campaign history.csv (--threads 1 vs 2)"
same "$tmp/camp1/checkpoint.txt" "$tmp/camp2/checkpoint.txt" "campaign checkpoint.txt (--threads 1 vs 2)"
n=0
for p in "$tmp/camp1/profiles/"*; do
    case "$p" in
    *_cases.csv) # the solver costs of each case: all but the last column (wall_s, the machine's)
        cut -d, -f1-7 "$p" >"$tmp/cases.1"
        cut -d, -f1-7 "$tmp/camp2/profiles/$(basename "$p")" >"$tmp/cases.2"
        same "$tmp/cases.1" "$tmp/cases.2" "campaign profiles/$(basename "$p") without wall_s" ;;
    *) same "$p" "$tmp/camp2/profiles/$(basename "$p")" "campaign profiles/$(basename "$p")" ;;
    esac
    n=$((n + 1))
done
# each step's cases.csv: one row per case, the weights summing to 1 (the mission's shares), at least
# one right-hand side per solver step, a positive simulated time
for c in "$tmp/camp1/profiles/"step*_cases.csv; do
    python3 - "$c" <<'PY' && ok || ko "$(basename "$c"): bad contents"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert len(rows) >= 2, rows
assert abs(sum(float(r["weight"]) for r in rows) - 1) < 1e-6, rows
for r in rows:
    assert int(r["solver_steps"]) > 0 and int(r["rhs_evals"]) >= int(r["solver_steps"]), r
    assert float(r["simulated_s"]) > 0 and float(r["wall_s"]) >= 0, r
PY
done
[ "$n" -ge 20 ] && ok || ko "campaign: only $n profile files"
[ "$(ls "$tmp/camp2/profiles" | wc -l)" -eq "$n" ] && ok || ko "campaign: different profile file sets"
if strip_json "$tmp/camp1/summary.json" wall_s threads >"$tmp/c1" &&
    strip_json "$tmp/camp2/summary.json" wall_s threads >"$tmp/c2"; then
    same "$tmp/c1" "$tmp/c2" "campaign summary.json (without wall_s, threads)"
else
    ko "campaign summary.json unreadable"
fi

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
