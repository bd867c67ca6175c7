#!/usr/bin/env bash
# Cost against accuracy of the campaign's integration tolerance (issue 6). With the missions' rtol of
# 1e-6 the absolute tolerance atol_mm decides the step size everywhere (displacements of 0.1-10 mm
# times 1e-6 are far below atol), so this runs the demo's mountain-line campaign
# (missions/missions/mountain-line.yaml) to DIST km once per atol_mm value, with THREADS threads, and
# prints per value: wall time, wear steps, CVODE steps summed over the cases, the projected
# reprofiling interval and the largest qR and Sd loss, and how far each differs from the run with
# the tightest (first) value. Asserts nothing (speed is never a test assertion).
#
#   bash bench/bench_tolerance.sh [BUILD_DIR] [DIST_KM] [THREADS] [ATOL_MM ...]
#   (defaults: build, 1500, 2, then 3e-4 1e-3 3e-3 1e-2; RAILWEAR_BENCH_MISSION=FILE runs another
#   mission, e.g. missions/missions/mountain-line-1in40.yaml)
#
# Figures and the machine they were measured on go in docs/performance.md.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
dist=${2:-1500}
threads=${3:-2}
shift $(($# < 3 ? $# : 3))
tols=("$@")
[ ${#tols[@]} -gt 0 ] || tols=(3e-4 1e-3 3e-3 1e-2)
rw=$build/railwear
mission=$(realpath "${RAILWEAR_BENCH_MISSION:-$root/missions/missions/mountain-line.yaml}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

for a in "${tols[@]}"; do
    bash "$root/tools/mission-atol.sh" "$mission" "$a" "$work/m$a.yaml" "bench-tolerance-$a"
    /usr/bin/time -f "%e" -o "$work/time$a" "$rw" campaign "$work/m$a.yaml" --distance "$dist" \
        --threads "$threads" --out "$work/run$a" >"$work/log$a" 2>&1 ||
        { echo "bench_tolerance: the campaign with atol_mm $a failed:"; tail -5 "$work/log$a"; exit 1; }
done
python3 - "$work" "$mission" "$dist" "$threads" "${tols[@]}" <<'EOF'
import csv, glob, json, os, sys
w, mission, dist, threads, tols = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5:]
print(f"{os.path.basename(mission)} to {dist} km, {threads} thread(s), rtol of the mission (1e-6)")
print("atol_mm   wall_s  steps  cvode_steps  interval_km           max_qR_loss_mm  max_Sd_loss_mm")
ref = None
for a in tols:
    d = os.path.join(w, "run" + a)
    s = json.load(open(os.path.join(d, "summary.json")))
    hist = list(csv.DictReader(open(os.path.join(d, "history.csv"))))
    first, last = hist[0], hist[-1]
    loss = lambda p: max(float(first[k]) - float(last[k]) for k in first if k.endswith("_" + p + "_mm"))
    cv = sum(int(r["solver_steps"]) for f in glob.glob(os.path.join(d, "profiles", "step*_cases.csv"))
             for r in csv.DictReader(open(f)))
    iv = s["reprofiling_interval_km"]
    if not isinstance(iv, (int, float)):
        iv = s.get("projected_interval_km")
    row = (float(open(os.path.join(w, "time" + a)).read()), s["steps"], cv, iv, loss("qR"), loss("Sd"))
    if ref is None:
        ref = row
    rel = lambda i: f"{100 * (row[i] / ref[i] - 1):+.1f}%" if isinstance(row[i], float) and ref[i] else ""
    ivs = f"{row[3]:8.0f}" if isinstance(row[3], float) else f"{str(row[3]):>8}"  # "none": no trend yet
    print(f"{a:8} {row[0]:7.1f} {row[1]:6d} {row[2]:12d}  {ivs} ({rel(3):>7})  "
          f"{row[4]:6.3f} ({rel(4):>7})  {row[5]:6.3f} ({rel(5):>7})")
EOF
