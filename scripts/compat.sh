#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only
#
# Compatibility step, done the way a user with their own LAMMPS does it (README, "Use with your
# own LAMMPS"), with LAMMPS 4 Jul 2026 (Debian source package 20260704+dfsg-2):
#   1. LAMMPS built with its own cmake folder (PLUGIN + GRANULAR, shared library, and COLLOID +
#      EXTRA-FIX for the stock styles the tests compare against) and installed with
#      `cmake --install` into build-lammps2026/prefix;
#   2. the plugin alone built against that install (-DLUBECLM_PLUGIN_ONLY=ON) and installed into
#      the same prefix; configuring it against the headers of another version must fail;
#   3. the main example run from the installed examples folder with
#      `mpirun -np 2 <prefix>/bin/lmp -in in.shear_phi0.55` (plugin from LAMMPS_PLUGIN_PATH);
#   4. the whole test suite of the plugin-only build (kernels, the LAMMPS-facing tests, the
#      examples against their reference logs, the install test) with that LAMMPS.
# When that source cannot be obtained the step fails (and so does CI), unless the user opts out
# with LUBECLM_SKIP_COMPAT=1: then it prints a loud SKIPPED line and exits 0.
#
# To keep a cold CI run short, this LAMMPS is compiled at -O0 (its objects are made once and
# then come from ccache) with only those four packages, without OPENMP: the /omp style is then
# compiled against this LAMMPS's headers as an API check but not run. The plugin is always
# compiled at -O3.
#
# Environment: LUBECLM_SKIP_COMPAT=1 (skip this step), LUBECLM_COMPAT_VERSION (default
# 20260704+dfsg-2), LUBECLM_EXAMPLE_ARGS (extra -var arguments of the example run in step 3;
# default: its full size N = 1000 at strain 0.05).
set -euo pipefail
cd "$(dirname "$0")/.."
version=${LUBECLM_COMPAT_VERSION:-20260704+dfsg-2}
dir=build-lammps2026
top=$PWD
prefix=$top/$dir/prefix

export CCACHE_DIR=${CCACHE_DIR:-$HOME/.cache/ccache}
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD}
export CCACHE_NOHASHDIR=${CCACHE_NOHASHDIR:-1}
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)

banner() {
  echo "################################################################################"
  echo "$1"
  echo "################################################################################"
}
if [ "${LUBECLM_SKIP_COMPAT:-0}" = 1 ]; then
  banner "SKIPPED: compatibility step (LUBECLM_SKIP_COMPAT=1)"
  exit 0
fi
if ! fetch_out=$(bash scripts/fetch-lammps.sh "$version" 2>&1); then
  echo "$fetch_out" | tail -n 3
  banner "FAILED: compatibility step: the LAMMPS $version source could not be obtained
(set LUBECLM_SKIP_COMPAT=1 to skip this step on purpose)"
  exit 1
fi
src=$(echo "$fetch_out" | tail -n 1)
substep() {
  local name=$1; shift
  local start=$SECONDS
  echo "--- compat: $name"
  "$@"
  echo "--- compat: $name: done in $((SECONDS - start)) s"
}

# 1. LAMMPS, the upstream way
lammps_build() {
  cmake -S "$src/cmake" -B "$dir/lammps" "${launcher[@]}" -DCMAKE_INSTALL_PREFIX="$prefix" \
        -DBUILD_SHARED_LIBS=on -DBUILD_MPI=on -DBUILD_OMP=on -DLAMMPS_INSTALL_RPATH=on \
        -DPKG_PLUGIN=on -DPKG_GRANULAR=on -DPKG_COLLOID=on -DPKG_EXTRA-FIX=on \
        -DWITH_JPEG=off -DWITH_PNG=off -DWITH_FFMPEG=off -DWITH_CURL=off -DBUILD_TOOLS=off \
        -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS=-O0 -DCMAKE_C_FLAGS=-O0 >/dev/null
  cmake --build "$dir/lammps" -j "$(nproc)"
  cmake --install "$dir/lammps" >/dev/null
}
substep "LAMMPS $version built and installed with its own cmake folder" lammps_build
"$prefix/bin/lmp" -h > "$dir/lmp-help.txt"
echo "compat: LAMMPS $(sed -n 's/^Large-scale.* - //p' "$dir/lmp-help.txt")"

# 2. the plugin alone against that install
plugin_build() {
  cmake -S . -B "$dir/plugin" -DLUBECLM_PLUGIN_ONLY=ON -DCMAKE_PREFIX_PATH="$prefix" \
        -DLAMMPS_SOURCE_DIR="$src" -DCMAKE_INSTALL_PREFIX="$prefix" >/dev/null
  cmake --build "$dir/plugin" -j "$(nproc)"
  cmake --install "$dir/plugin" --component lubricate-clm >/dev/null
}
substep "plugin-only build against the installed LAMMPS" plugin_build

# ... and refuses headers of another LAMMPS version at configure time (those of the default
# 4 Feb 2025 source, when it is in the cache)
mismatch() {
  local other
  if ! other=$(bash scripts/fetch-lammps.sh 20250204+dfsg.1-2 2>/dev/null | tail -n 1); then
    echo "compat: (no 4 Feb 2025 source to try)"; return 0
  fi
  rm -rf "$dir/mismatch"
  if cmake -S . -B "$dir/mismatch" -DLUBECLM_PLUGIN_ONLY=ON -DCMAKE_PREFIX_PATH="$prefix" \
       -DLAMMPS_SOURCE_DIR="$other" > "$dir/mismatch.log" 2>&1; then
    echo "compat: configuring against the headers of another LAMMPS version succeeded" >&2
    return 1
  fi
  grep -q "version mismatch" "$dir/mismatch.log" \
    || { cat "$dir/mismatch.log" >&2; echo "compat: no version-mismatch message" >&2; return 1; }
  grep -A2 "version mismatch" "$dir/mismatch.log" | head -n 3
}
substep "plugin-only configure against mismatched headers fails" mismatch

export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# 3. the main example from the installed examples folder, as a user runs it
example() {
  local work=$top/$dir/example
  rm -rf "$work"
  cp -r "$prefix/share/lubricate-clm/examples/shear" "$work"
  # shellcheck disable=SC2086
  ( cd "$work" && LAMMPS_PLUGIN_PATH=$prefix/lib/lubricate-clm \
      mpirun -np 2 "$prefix/bin/lmp" -in in.shear_phi0.55 ${LUBECLM_EXAMPLE_ARGS:--var strain 0.05} \
      > example.out 2>&1 ) || { tail -n 30 "$work/example.out"; return 1; }
  grep -q "^lubricate/clm $(cat VERSION) " "$work/log.lammps" \
    || { echo "compat: the example did not load the installed plugin" >&2; return 1; }
  grep -q "^Total wall time" "$work/log.lammps" \
    || { echo "compat: the example did not finish" >&2; return 1; }
  for f in restart.shear_phi0.55 atoms_phi0.55.dump contact_forces.dump; do
    [ -s "$work/$f" ] || { echo "compat: the example wrote no $f" >&2; return 1; }
  done
  grep "^Loop time" "$work/log.lammps"
}
substep "main example, mpirun -np 2 $prefix/bin/lmp" example

# 4. the test suite with that LAMMPS
# (the workflow tests, Snakemake and Slurm: the studies' plumbing, not the plugin, run once, in build/)
substep "test suite of the plugin-only build" ctest --test-dir "$dir/plugin" --output-on-failure -E '^workflow_'
