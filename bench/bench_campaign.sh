#!/usr/bin/env bash
# Campaign benchmark (issue 6): the mountain-line wheel-wear campaign (missions/demo.yaml) to
# DIST km with 1 thread, 2 threads and 2 MPI ranks, and the cost of one wear step against the
# number of dynamics cases. Prints figures; asserts nothing (speed is never a test assertion).
# The three runs must give the same history.csv bytes; a difference is reported as an error.
#
#   bash bench/bench_campaign.sh [BUILD_DIR] [DIST_KM]      (defaults: build, 5000)
#   RAILWEAR_BENCH_MISSION=FILE runs another mission for the three runs (default missions/demo.yaml)
#
# Figures and the machine they were measured on go in docs/performance.md.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
dist=${2:-5000}
rw=$build/railwear
rwmpi=$build/railwear-mpi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# wall time of one run in seconds (GNU time's %e), its steps from summary.json
run() { # label outdir cmd...
  local label=$1 out=$2; shift 2
  /usr/bin/time -f "%e" -o "$work/$label.time" "$@" --out "$out" >"$work/$label.log" 2>&1 ||
    { echo "bench_campaign: $label failed:"; cat "$work/$label.log"; exit 1; }
  local steps
  steps=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["steps"])' "$out/summary.json")
  printf '%-28s %8s s  %4s steps\n' "$label" "$(cat "$work/$label.time")" "$steps"
}

mission=$(realpath "${RAILWEAR_BENCH_MISSION:-$root/missions/demo.yaml}")
echo "== $(basename "$mission") campaign to $dist km (9 cases per step)"
run threads1 "$work/t1" "$rw" campaign "$mission" --distance "$dist" --threads 1
run threads2 "$work/t2" "$rw" campaign "$mission" --distance "$dist" --threads 2
if [ -x "$rwmpi" ] && command -v mpirun >/dev/null; then
  run mpi2 "$work/m2" mpirun --allow-run-as-root --oversubscribe -np 2 "$rwmpi" campaign \
    "$mission" --distance "$dist" --threads 1
fi
t1=$(cat "$work/threads1.time")
python3 - "$work" <<'EOF'
import os, sys
w = sys.argv[1]
t = {k: float(open(os.path.join(w, k + ".time")).read()) for k in ("threads1", "threads2", "mpi2")
     if os.path.exists(os.path.join(w, k + ".time"))}
for k in ("threads2", "mpi2"):
    if k in t:
        print(f"speed-up {k} vs 1 thread: {t['threads1'] / t[k]:.2f}x")
EOF
for d in t2 m2; do
  [ -d "$work/$d" ] || continue
  cmp -s "$work/t1/history.csv" "$work/$d/history.csv" ||
    { echo "bench_campaign: history.csv of $d differs from 1 thread"; exit 1; }
done
echo "history.csv byte-identical across the runs"
grep -E 'reprofiling interval' "$work/threads1.log" || true

echo "== cost of one wear step vs number of cases (1 thread, 2 steps each)"
# subsets of the mountain line's classes; a curve class runs as a right- and a left-hand curve
mk() { # name cases-yaml
  printf 'include: %s\nname: bench-%s\nmax_steps: 2\nline:\n  classes:\n%s\n' \
    "$root/missions/missions/mountain-line.yaml" "$1" "$2" >"$work/$1.yaml"
}
T='    - {name: tangent, share: SH, speed_kmh: 95, tangent_m: 10, curve_m: 60}'
C3='    - {name: R300, share: SH, radius_m: 300, cant_mm: 150, speed_kmh: 80, transition_m: 40, curve_m: 60, tangent_m: 10}'
C4='    - {name: R400, share: SH, radius_m: 400, cant_mm: 130, speed_kmh: 85, transition_m: 35, curve_m: 60, tangent_m: 10}'
mk c1 "${T/SH/1.0}"
mk c2 "${C3/SH/1.0}"
mk c5 "$(printf '%s\n%s\n%s' "${T/SH/0.5}" "${C3/SH/0.25}" "${C4/SH/0.25}")"
cp "$root/missions/demo.yaml" "$work/c9.yaml"
sed -i "s#^include: .*#include: $root/missions/missions/mountain-line.yaml\nmax_steps: 2#" "$work/c9.yaml"
for n in 1 2 5 9; do
  /usr/bin/time -f "%e" -o "$work/c$n.time" "$rw" campaign "$work/c$n.yaml" --out "$work/o$n" --threads 1 \
    >"$work/c$n.log" 2>&1 || { echo "bench_campaign: c$n failed:"; cat "$work/c$n.log"; exit 1; }
  python3 - "$n" "$work/c$n.time" "$work/o$n/summary.json" <<'EOF'
import json, sys
n, wall = int(sys.argv[1]), float(open(sys.argv[2]).read())
s = json.load(open(sys.argv[3]))
assert s["cases"] == n, f"expected {n} cases, the run had {s['cases']}"
print(f"{n} cases: {wall / s['steps']:.2f} s per step ({wall / s['steps'] / n:.2f} s per case-step)")
EOF
done
