#!/usr/bin/env bash
# Runs every benchmark (bench/bench_*.c) of the optimised build (tools/build-pgo.sh: Release, link-time
# and profile-guided optimisation, as the demo command builds it); figures go in docs/performance.md.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${RAILWEAR_BUILD_DIR:-$root/build-pgo}
bash "$root/tools/build-pgo.sh" "$build" >/dev/null
for b in "$build"/bench/bench_*; do
  echo "== $(basename "$b")"
  "$b"
done
# worn measured wheels: the default Newton coefficient (0.1) against the loose one (1)
echo "== bench_worn_wheels.sh"
bash "$root/bench/bench_worn_wheels.sh" "$build"
# the campaign benchmark (issue 6): 5 000 km three times (1 thread, 2 threads, 2 MPI ranks), about
# half an hour; RAILWEAR_BENCH_KM shortens it
echo "== bench_campaign.sh"
bash "$root/bench/bench_campaign.sh" "$build" "${RAILWEAR_BENCH_KM:-5000}"
# the demo to its first reprofiling limit with 2 threads (issue 6's 10 min aim), 10-20 minutes;
# RAILWEAR_BENCH_REPROFILING=0 leaves it out
if [ "${RAILWEAR_BENCH_REPROFILING:-1}" != 0 ]; then
  echo "== bench_reprofiling.sh"
  bash "$root/bench/bench_reprofiling.sh" "$build" 2
fi
# the campaign's absolute tolerance against its cost (issue 6), four runs to 1 500 km, 2-3 minutes;
# RAILWEAR_BENCH_TOLERANCE=0 leaves it out
if [ "${RAILWEAR_BENCH_TOLERANCE:-1}" != 0 ]; then
  echo "== bench_tolerance.sh"
  bash "$root/bench/bench_tolerance.sh" "$build" 1500 2
fi
