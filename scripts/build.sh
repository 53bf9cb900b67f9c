#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only
# Install the Debian packages (where apt exists, unless LUBECLM_NO_DEPS=1), then configure and
# build LAMMPS (pinned source) and the plugin in ./build. Extra arguments go to the cmake
# configure step, e.g. -DLAMMPS_SOURCE_DIR=/path/to/lammps, or the plugin-only build against an
# installed LAMMPS: -DLUBECLM_PLUGIN_ONLY=ON -DLAMMPS_DIR=<prefix> -DLAMMPS_SOURCE_DIR=<source>
# (README, "Use with your own LAMMPS").
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh --auto
export CCACHE_DIR=${CCACHE_DIR:-$HOME/.cache/ccache}
# paths relative to the checkout, so that clones in other folders share the cache
# (and the debug info must not pin the working directory into the hash)
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD}
export CCACHE_NOHASHDIR=${CCACHE_NOHASHDIR:-1}
cmake -S . -B build "$@"
cmake --build build -j "$(nproc)"
