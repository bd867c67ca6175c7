#!/usr/bin/env bash
# README command 1: installs what is missing, builds the optimised program (tools/build-pgo.sh:
# Release, link-time and profile-guided optimisation, into build-pgo/ or $RAILWEAR_BUILD_DIR) and
# runs the shipped default job (railwear demo).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${RAILWEAR_BUILD_DIR:-$root/build-pgo}
bash "$root/tools/build-pgo.sh" "$build" >/dev/null
exec "$build/railwear" demo "$@"
