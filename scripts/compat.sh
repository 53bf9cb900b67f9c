#!/usr/bin/env bash
# Compatibility step: the plugin and the whole test suite built against LAMMPS 4 Jul 2026
# (Debian source package 20260704+dfsg-2) in build-lammps2026/, then the suite run there.
# When that source cannot be obtained, prints a loud SKIPPED line and exits 0.
#
# To keep a cold CI run short, this LAMMPS is compiled at -O0 (its objects are made once
# and then come from ccache) with only the packages the plugin and the tests use, without
# OPENMP (87 of 744 objects, ~1 min of a cold run): the /omp style is then compiled against this
# LAMMPS's headers as an API check but not run. The plugin is always compiled at -O3.
set -euo pipefail
cd "$(dirname "$0")/.."
version=${LUBECLM_COMPAT_VERSION:-20260704+dfsg-2}
dir=build-lammps2026

export CCACHE_DIR=${CCACHE_DIR:-$HOME/.cache/ccache}
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD}
export CCACHE_NOHASHDIR=${CCACHE_NOHASHDIR:-1}

if ! fetch_out=$(bash scripts/fetch-lammps.sh "$version" 2>&1); then
  echo "$fetch_out" | tail -n 3
  echo "################################################################################"
  echo "SKIPPED: compatibility step: the LAMMPS $version source could not be obtained"
  echo "################################################################################"
  exit 0
fi
src=$(echo "$fetch_out" | tail -n 1)

cmake -S . -B "$dir" -DLAMMPS_SOURCE_DIR="$src" -DLUBECLM_LAMMPS_VERSION="$version" \
      "-DLUBECLM_LAMMPS_PACKAGES=GRANULAR;COLLOID;PLUGIN;EXTRA-FIX" \
      -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS=-O0 -DCMAKE_C_FLAGS=-O0 >/dev/null
cmake --build "$dir" -j "$(nproc)"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
"$dir/lmp" -h > "$dir/lmp-help.txt"
echo "compat: LAMMPS $(sed -n 's/^Large-scale.* - //p' "$dir/lmp-help.txt")"
# the workflow tests (Snakemake, Slurm: the studies' plumbing, not the plugin) run once, in build/
ctest --test-dir "$dir" --output-on-failure -E '^workflow_'
