#!/usr/bin/env bash
# Third stage of tools/test.sh: builds the demo's optimised program (tools/build-pgo.sh into
# build-pgo/) and checks that it computes the same bits as the plain build given (default build/):
# a 300 km mountain-line campaign (history.csv and checkpoint.txt) and the coach on irregular track
# (timeseries and contact records). Profile-guided optimisation must not change a floating-point
# operation; a compiler or flag that did would show here. Exit status 1 on any difference.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
plain=$(cd "${1:-$root/build}" && pwd)
pgo=${RAILWEAR_PGO_BUILD_DIR:-$root/build-pgo}
bash "$root/tools/build-pgo.sh" "$pgo" >/dev/null
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
for b in plain pgo; do
  dir=$plain
  [ "$b" = pgo ] && dir=$pgo
  "$dir/railwear" campaign "$root/missions/demo.yaml" --distance 300 --threads 2 --out "$work/$b-campaign" >"$work/$b.log" 2>&1 ||
    { echo "FAIL: $b campaign: $(head -c 600 "$work/$b.log")"; exit 1; }
  "$dir/railwear" sim "$root/missions/cases/coach-120-irregular.yaml" --out "$work/$b-sim" >"$work/$b.log" 2>&1 ||
    { echo "FAIL: $b sim: $(head -c 600 "$work/$b.log")"; exit 1; }
done
for f in history.csv checkpoint.txt; do
  cmp -s "$work/plain-campaign/$f" "$work/pgo-campaign/$f" || { echo "FAIL: campaign $f differs"; fail=1; }
done
for f in timeseries.csv.gz contacts.csv.gz; do
  cmp -s <(zcat "$work/plain-sim/$f") <(zcat "$work/pgo-sim/$f") || { echo "FAIL: sim $f differs"; fail=1; }
done
[ "$fail" = 0 ] && echo "test-pgo: the profile-guided build gives the same bits (campaign 300 km, coach sim)"
exit "$fail"
