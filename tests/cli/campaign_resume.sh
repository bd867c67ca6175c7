#!/usr/bin/env bash
# Campaign determinism and resume (issue 6): --threads 1 and --threads 2 give byte-identical
# history.csv; a run killed with SIGKILL after a finished step and resumed gives the same bytes as an
# uninterrupted run; a damaged or truncated checkpoint, or one whose rail profiles are missing under a
# correct checksum, is refused (exit 2, message) and left as it was.
# Physics: the wheel flange wears, so Sd of the leading outer wheel falls with distance.
set -u
pass=0; fail=0
ok() { pass=$((pass+1)); }
bad() { fail=$((fail+1)); echo "FAIL: $*"; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
M="$RW_SOURCE_DIR/tests/data/missions/short.yaml"
D=4
"$RAILWEAR" campaign "$M" --out "$tmp/a" --distance $D --threads 1 > /dev/null || bad "run a failed"
"$RAILWEAR" campaign "$M" --out "$tmp/b" --distance $D --threads 2 > /dev/null || bad "run b failed"
cmp -s "$tmp/a/history.csv" "$tmp/b/history.csv" && ok || bad "threads 1 and 2 differ"
steps=$(($(wc -l < "$tmp/a/history.csv") - 2))
[ "$steps" -ge 2 ] && ok || bad "expected at least 2 wear steps, got $steps"

# kill -9 once the first step's checkpoint exists, then resume
"$RAILWEAR" campaign "$M" --out "$tmp/c" --distance $D --threads 1 > /dev/null 2>&1 &
pid=$!
for i in $(seq 1 600); do
  [ -f "$tmp/c/checkpoint.txt" ] && grep -q '^step [1-9]' "$tmp/c/checkpoint.txt" && break
  sleep 0.1
done
kill -9 $pid 2>/dev/null; wait $pid 2>/dev/null
grep -q '^step [1-9]' "$tmp/c/checkpoint.txt" && ok || bad "no checkpoint after the first step"
"$RAILWEAR" campaign "$M" --out "$tmp/c" --distance $D --resume > /dev/null || bad "resume failed"
cmp -s "$tmp/a/history.csv" "$tmp/c/history.csv" && ok || bad "resumed history differs from the uninterrupted one"

# without --resume an existing campaign directory is refused
"$RAILWEAR" campaign "$M" --out "$tmp/c" --distance $D > /dev/null 2> "$tmp/err"; rc=$?
[ $rc -eq 2 ] && grep -q "resume" "$tmp/err" && ok || bad "existing run dir not refused (exit $rc)"

# damaged checkpoints
cp "$tmp/a/checkpoint.txt" "$tmp/ck.orig"
sed -i '5s/./9/' "$tmp/a/checkpoint.txt"
cp "$tmp/a/checkpoint.txt" "$tmp/ck.altered"
"$RAILWEAR" campaign "$M" --out "$tmp/a" --distance $((D + 2)) --resume > /dev/null 2> "$tmp/err"; rc=$?
[ $rc -eq 2 ] && grep -q "checksum" "$tmp/err" && ok || bad "altered checkpoint not refused (exit $rc): $(cat "$tmp/err")"
cmp -s "$tmp/a/checkpoint.txt" "$tmp/ck.altered" && ok || bad "refused checkpoint was modified"
head -c 2000 "$tmp/ck.orig" > "$tmp/a/checkpoint.txt"
"$RAILWEAR" campaign "$M" --out "$tmp/a" --distance $((D + 2)) --resume > /dev/null 2> "$tmp/err"; rc=$?
[ $rc -eq 2 ] && grep -q "checkpoint" "$tmp/err" && ok || bad "truncated checkpoint not refused (exit $rc)"
# rail profiles removed, checksum recomputed (structure damage the CRC cannot see): refused, not read past
python3 - "$tmp/ck.orig" "$tmp/a/checkpoint.txt" <<'PY'
import sys, zlib
lines, out, i = open(sys.argv[1]).read().splitlines()[:-1], [], 0
while i < len(lines):
    if lines[i].startswith("profile rail "):
        i += 1 + int(lines[i].split()[-1])
        continue
    out.append(lines[i])
    i += 1
body = ("\n".join(out) + "\n").encode()
open(sys.argv[2], "wb").write(body + b"crc32 %08x\n" % (zlib.crc32(body) & 0xffffffff))
PY
"$RAILWEAR" campaign "$M" --out "$tmp/a" --distance $((D + 2)) --resume > /dev/null 2> "$tmp/err"; rc=$?
[ $rc -eq 2 ] && grep -q "0 rail profiles, the mission has 4" "$tmp/err" && ok ||
  bad "checkpoint without rails not refused (exit $rc): $(cat "$tmp/err")"

# physics: Sd of the leading left wheel (the outer wheel of the right-hand curve) falls
python3 - "$tmp/b/history.csv" <<'PY' && ok || bad "Sd does not fall with distance"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
sd = [float(r['ws1_left_Sd_mm']) for r in rows]
d = [float(r['distance_km']) for r in rows]
assert all(b >= a for a, b in zip(d, d[1:])), d
assert sd[-1] < sd[0] and all(b <= a + 1e-3 for a, b in zip(sd, sd[1:])), sd
PY
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
