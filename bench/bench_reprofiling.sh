#!/usr/bin/env bash
# Reprofiling benchmark (issue 6): the demo's mountain-line campaign (missions/demo.yaml) run until
# the first wheel reaches a reprofiling limit (the mission with stop_at_limit: true) or 100 000 km,
# with N threads. Prints the wall time, the number of wear steps, the interval and what limited it,
# and the most expensive steps by the cases' wall time (profiles/stepNNNN_cases.csv). Asserts
# nothing (speed is never a test assertion). Aim: <= 10 min on the 2-core machine.
#
#   bash bench/bench_reprofiling.sh [BUILD_DIR] [THREADS]      (defaults: build, 2)
#   RAILWEAR_BENCH_MISSION=FILE runs another mission (e.g. missions/missions/mountain-line-strips.yaml)
#
# Figures and the machine they were measured on go in docs/performance.md.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
threads=${2:-2}
rw=$build/railwear
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

mission=$(realpath "${RAILWEAR_BENCH_MISSION:-$root/missions/missions/mountain-line.yaml}")
printf 'include: %s\nname: bench-reprofiling\nstop_at_limit: true\n' "$mission" >"$work/mission.yaml"
/usr/bin/time -f "%e" -o "$work/time" "$rw" campaign "$work/mission.yaml" --distance 100000 \
  --threads "$threads" --out "$work/run" >"$work/log" 2>&1 ||
  { echo "bench_reprofiling: the campaign failed:"; cat "$work/log"
    # keep the run (its finished steps can be resumed or their cases rerun) for a look at the failure
    kept=$(mktemp -d "${TMPDIR:-/tmp}/bench_reprofiling_failed.XXXXXX")
    mv "$work/run" "$work/mission.yaml" "$kept/"
    echo "bench_reprofiling: run directory kept in $kept/run"; exit 1; }
python3 - "$work" "$threads" <<'EOF'
import csv, glob, json, os, sys
w, threads = sys.argv[1], sys.argv[2]
s = json.load(open(os.path.join(w, "run", "summary.json")))
wall = float(open(os.path.join(w, "time")).read())
print(f"mountain line to the first reprofiling limit, {threads} thread(s): {wall:.1f} s, {s['steps']} steps, "
      f"{s['distance_km']:.0f} km run, interval {s['reprofiling_interval_km']} km "
      f"({s['limiting_parameter']} of {s['limiting_wheel']}), stopped by {s['stopped_by']}")
steps = []
for f in sorted(glob.glob(os.path.join(w, "run", "profiles", "step*_cases.csv"))):
    rows = list(csv.DictReader(open(f)))
    steps.append((sum(float(r["wall_s"]) for r in rows), os.path.basename(f)[4:8],
                  max(rows, key=lambda r: float(r["wall_s"]))))
total = sum(t for t, _, _ in steps)
print(f"cases: {total:.1f} thread-s over {len(steps)} steps; the dearest steps:")
for t, n, r in sorted(steps, reverse=True)[:5]:
    print(f"  step {n}: {t:.1f} thread-s, dearest case {r['case']} ({r['solver_steps']} solver steps, "
          f"{float(r['wall_s']):.1f} s)")
EOF
