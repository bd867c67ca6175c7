#!/usr/bin/env bash
# README command 2: installs what is missing, builds with warnings as errors and runs every test; then
# builds again with AddressSanitizer + UBSan (build-asan/) and runs the whole suite once more under
# them (tools/test-sanitize.sh), and last builds the demo's optimised program (tools/build-pgo.sh)
# and checks that it gives the same bits (tools/test-pgo.sh). Exit status non-zero if any test
# fails in any stage. RAILWEAR_SKIP_SANITIZE=1 and RAILWEAR_SKIP_PGO=1 leave those stages out.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${RAILWEAR_BUILD_DIR:-$root/build}
RAILWEAR_BUILD_DIR=$build bash "$root/tools/build.sh" -DRAILWEAR_WERROR=ON -DRAILWEAR_PGO=
(cd "$build" && ctest --output-on-failure -j"$(nproc)")
if [ "${RAILWEAR_SKIP_SANITIZE:-0}" != 1 ]; then
  bash "$root/tools/test-sanitize.sh"
fi
# the optimised build of the demo command (tools/build-pgo.sh) gives the same bits as this one
if [ "${RAILWEAR_SKIP_PGO:-0}" != 1 ]; then
  bash "$root/tools/test-pgo.sh" "$build"
fi
