#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only
# Install the Debian packages the build, the tests and the analysis scripts need.
# Non-interactive and idempotent: nothing is done when every package is present.
#
#   scripts/install-deps.sh          install (fails where there is no apt)
#   scripts/install-deps.sh --auto   what scripts/build.sh runs: install where apt exists and
#                                    LUBECLM_NO_DEPS=1 is not set; otherwise only say what the
#                                    build needs, and succeed
set -euo pipefail

needs() {
  echo "install-deps: the build needs: a C++17 compiler, CMake >= 3.16, an MPI library with its"
  echo "  compiler wrappers (Open MPI or MPICH), FFTW3 (superbuild), GoogleTest (tests), GSL"
  echo "  (lubeclm-model), ccache (optional), xz and awk (fetching the pinned LAMMPS source),"
  echo "  Python 3 with numpy, scipy and matplotlib (analysis scripts, some tests), valgrind"
  echo "  (scripts/memcheck.sh), git (scripts/mutants.sh). The superbuild fetches its LAMMPS source from Debian's archive:"
  echo "  elsewhere give a source tree with -DLAMMPS_SOURCE_DIR, or build the plugin alone"
  echo "  against your LAMMPS (README, \"Use with your own LAMMPS\")."
}
if [ "${1:-}" = --auto ]; then
  if [ "${LUBECLM_NO_DEPS:-0}" = 1 ]; then
    echo "install-deps: LUBECLM_NO_DEPS=1: not installing packages"
    exit 0
  fi
  if ! command -v apt-get >/dev/null || ! command -v dpkg-query >/dev/null; then
    echo "install-deps: no apt on this machine: nothing installed."
    needs
    exit 0
  fi
elif ! command -v apt-get >/dev/null || ! command -v dpkg-query >/dev/null; then
  echo "install-deps: no apt on this machine: install the packages yourself." >&2
  needs >&2
  exit 1
fi

# (every program the scripts call comes from one of these, a dependency of one, or an Essential
# package: tests/packaging/check_script_tools.py checks it)
packages=(
  build-essential cmake ccache xz-utils ca-certificates mawk
  libopenmpi-dev openmpi-bin libfftw3-dev
  googletest libgtest-dev libgmock-dev
  libgsl-dev
  python3 python3-numpy python3-scipy python3-matplotlib python3-yaml
  valgrind
  git                            # scripts/mutants.sh copies the checkout with git ls-files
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
