#!/usr/bin/env bash
# Installs the Debian 12 packages railwear needs to build and test, if any are missing.
# Run as root (or with sudo available). Prints nothing when everything is already there.
set -euo pipefail
PKGS=(cmake build-essential pkg-config python3 valgrind
      libsundials-dev libsuitesparse-dev libcgal-dev libgmp-dev libmpfr-dev zlib1g-dev libyaml-dev libgsl-dev
      libopenmpi-dev openmpi-bin libcairo2-dev libfontconfig-dev chromium)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "railwear: installing missing Debian packages: ${missing[*]}" >&2
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
