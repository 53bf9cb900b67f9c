#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only
# Install the Debian packages the build, the tests and the analysis scripts need.
# Non-interactive and idempotent: nothing is done when every package is present.
set -euo pipefail

# (every program the scripts call comes from one of these, a dependency of one, or an Essential
# package: tests/packaging/check_script_tools.py checks it)
packages=(
  build-essential cmake ccache xz-utils ca-certificates mawk
  libopenmpi-dev openmpi-bin libfftw3-dev
  googletest libgtest-dev libgmock-dev
  libgsl-dev
  python3 python3-numpy python3-scipy python3-matplotlib
  valgrind
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
