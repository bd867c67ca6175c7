#!/usr/bin/env bash
# Builds the fastest railwear (Release, link-time and profile-guided optimisation) into build-pgo/
# (or the directory given). Three stages in the same build directory, because the profile counts are
# named after the object files: an instrumented build of the program, a training run of about a
# minute on the shipped inputs (a 600 km mountain-line campaign, the mountain line's R 400 m class on
# a measured worn wheel, the coach on irregular track, the metro in its R 100 m curve), then the
# final build with the counts. The results are the same to the bit as a plain Release build
# (docs/performance.md); the demo command and the benchmarks (tools/bench.sh) use this build. When
# nothing it depends on changed since its last full build, it only brings the build up to date.
#
#   bash tools/build-pgo.sh [BUILD_DIR]        (default: build-pgo)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build-pgo}
jobs=$(nproc)
bash "$root/tools/setup-deps.sh"
mkdir -p "$build"
build=$(cd "$build" && pwd)
data=$build/pgo-data
# up to date: the sources, the training's inputs and this script are those of the last full build
stamp=$( (cd "$root" && find CMakeLists.txt libdyn libwear pipeline missions profiles tools/build-pgo.sh -type f \
  -print0 | sort -z | xargs -0 md5sum) | md5sum | cut -d' ' -f1)
if [ -x "$build/railwear" ] && [ "$(cat "$build/pgo-stamp" 2>/dev/null)" = "$stamp" ]; then
  cmake --build "$build" -j"$jobs" >/dev/null
  echo "build-pgo: $build/railwear (up to date)"
  exit 0
fi
rm -rf "$data" "$build/pgo-stamp"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DRAILWEAR_PGO=generate -DRAILWEAR_PGO_DIR="$data" >/dev/null
cmake --build "$build" -j"$jobs" --target railwear >/dev/null

train=$(mktemp -d)
trap 'rm -rf "$train"' EXIT
rw=$build/railwear
# a failed training run only leaves fewer counts (code without counts is optimised as usual)
train_run() { "$@" >/dev/null 2>&1 || echo "build-pgo: warning: training run failed: $*" >&2; }
train_run "$rw" campaign "$root/missions/demo.yaml" --distance 600 --threads "$jobs" --out "$train/campaign"
cat >"$train/worn.yaml" <<CASE
name: pgo-worn-r400
vehicle: {include: $root/missions/vehicles/coach.yaml, wheelset: {profile: $root/profiles/measured/Car7216_0001r.whl}}
track: $root/missions/tracks/mountain-r400.yaml
speed_kmh: 85
output: {interval_m: 0.5}
contact: {creep_model: polach, normal_law: strips}
solver: {rtol: 1.0e-6, atol_mm: 1.0e-3}
CASE
train_run "$rw" sim "$train/worn.yaml" --out "$train/worn"
train_run "$rw" sim "$root/missions/cases/coach-120-irregular.yaml" --out "$train/coach"
train_run "$rw" sim "$root/missions/cases/metro-r100.yaml" --out "$train/metro"

cmake -S "$root" -B "$build" -DRAILWEAR_PGO=use >/dev/null
cmake --build "$build" -j"$jobs" >/dev/null
echo "$stamp" >"$build/pgo-stamp"
echo "build-pgo: $build/railwear (profile-guided; training counts in $data)"
