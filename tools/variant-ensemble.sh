#!/usr/bin/env bash
# The mountain-line base case and its five variants (issue 6, docs/validation.md §10.1) as ensembles:
# every mission is run MEMBERS times to KM km with the campaign's absolute tolerance moved slightly
# (0.8, 0.9, 1.0, 1.1, 1.2 x 1e-3 mm by default). Those runs are equally valid solutions of the same
# model, and on worn flanges they differ by 10-15 % (docs/performance.md, "The campaign's absolute
# tolerance"), so a single run's change against the base is one draw; the table gives each
# mission's mean and range and whether the change of the mean is larger than the scatter explains.
#
#   bash tools/variant-ensemble.sh [BUILD_DIR] [KM] [THREADS] [OUT_DIR]
#   (defaults: build, 1500, 2, a temporary directory; RAILWEAR_ENSEMBLE_ATOLS="8e-4 1e-3 1.2e-3"
#   sets the members, RAILWEAR_ENSEMBLE_MISSIONS="mountain-line mountain-line-1in40" the missions,
#   the base first; RAILWEAR_NORMAL_LAW=strips runs them all with the strip law)
#
# Keeps the runs in OUT_DIR/<mission>/atol<value>/ when OUT_DIR is given; prints the table of
# `python3 tools/campaign-table.py --at KM --ensemble ...`.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
km=${2:-1500}
threads=${3:-2}
if [ -n "${4:-}" ]; then out=$4; mkdir -p "$out"; else out=$(mktemp -d); trap 'rm -rf "$out"' EXIT; fi
atols=${RAILWEAR_ENSEMBLE_ATOLS:-8e-4 9e-4 1e-3 1.1e-3 1.2e-3}
missions=${RAILWEAR_ENSEMBLE_MISSIONS:-mountain-line mountain-line-kx-half mountain-line-1in40 mountain-line-uic50 mountain-line-traction mountain-line-45}
for m in $missions; do
    for a in $atols; do
        dir=$out/$m/atol$a
        [ -f "$dir/summary.json" ] && continue # finished before: keep it
        rm -rf "$dir"
        mkdir -p "$out/$m"
        bash "$root/tools/mission-atol.sh" "$root/missions/missions/$m.yaml" "$a" "$out/$m/atol$a.yaml"
        "$build/railwear" campaign "$out/$m/atol$a.yaml" --out "$dir" --distance "$km" --threads "$threads" \
            >"$out/$m/atol$a.log" 2>&1 ||
            { echo "variant-ensemble: $m with atol_mm $a failed:"; tail -3 "$out/$m/atol$a.log"; exit 1; }
    done
done
groups=()
for m in $missions; do groups+=("$out/$m"); done
python3 "$root/tools/campaign-table.py" --at "$km" --ensemble "${groups[@]}"
