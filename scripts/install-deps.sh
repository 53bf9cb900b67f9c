#!/usr/bin/env bash
# Install the Debian packages the build, the tests and the analysis scripts need.
# Non-interactive and idempotent: nothing is done when every package is present.
set -euo pipefail

packages=(
  build-essential cmake ccache xz-utils ca-certificates
  libopenmpi-dev openmpi-bin libfftw3-dev
  googletest libgtest-dev libgmock-dev
  libgsl-dev
  python3 python3-numpy python3-scipy python3-matplotlib python3-yaml
  snakemake                      # the studies' workflows (examples/*/Snakefile)
  slurm-wlm munge                # the single-node Slurm of tests/workflow/slurm_study.sh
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
