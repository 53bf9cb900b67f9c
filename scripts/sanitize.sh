#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only
# AddressSanitizer + UndefinedBehaviorSanitizer run of our code (doc/robustness.rst).
#
# The plugin, the constitutive-model library and all test programs are built instrumented in
# build-asan/, against the non-instrumented LAMMPS of build/ (scripts/build.sh makes it), so
# only our own code is compiled again. Then the test suite runs: the GoogleTest programs (one and
# two MPI ranks) and the short sheared example through build/lmp with the sanitizer runtime
# preloaded. Any sanitizer report stops the program with an error and fails the step. Not run
# there: the Python-only tests (analysis, packaging), the long run, and the install test (it
# would load the instrumented plugin into lmp without the preloaded runtime).
set -euo pipefail
cd "$(dirname "$0")/.."
[ -f build/liblammps.so ] || { echo "sanitize.sh: build/liblammps.so missing: run scripts/build.sh first" >&2; exit 1; }

export CCACHE_DIR=${CCACHE_DIR:-$HOME/.cache/ccache}
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD}
export CCACHE_NOHASHDIR=${CCACHE_NOHASHDIR:-1}

sanitizers="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
preload="$(gcc -print-file-name=libasan.so):$(gcc -print-file-name=libubsan.so)"
cmake -S . -B build-asan -DLUBECLM_LAMMPS_BUILD_DIR="$PWD/build" -DCMAKE_BUILD_TYPE=None \
      -DCMAKE_CXX_FLAGS="-O1 -g $sanitizers" -DCMAKE_C_FLAGS="-O1 -g $sanitizers" \
      -DCMAKE_EXE_LINKER_FLAGS="$sanitizers" -DCMAKE_MODULE_LINKER_FLAGS="$sanitizers" \
      -DCMAKE_SHARED_LINKER_FLAGS="$sanitizers" -DLUBECLM_PRELOAD="$preload" >/dev/null
cmake --build build-asan -j "$(nproc)"

# halt at the first report; leaks inside Open MPI and its libraries (third-party, not
# instrumented) are suppressed by library name in tests/sanitize/lsan.supp, nothing else.
# Those libraries have no frame pointers and Open MPI unloads its components at MPI_Finalize:
# the slow unwinder and keeping the components loaded let the leak stacks name them.
export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:fast_unwind_on_malloc=0:strict_string_checks=1:detect_stack_use_after_return=1
export OMPI_MCA_mca_base_component_disable_dlclose=1
export LSAN_OPTIONS=suppressions=$PWD/tests/sanitize/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# the python analysis tests run no compiled code of ours; the long run is the example's model
# again, at length (lmp without the preload); the workflow tests are the studies' plumbing
# (Snakemake, Slurm), run once in build/; implicit_step_physics is the implicit step's long
# physics runs (about 400 s here under the sanitizers), whose code implicit_step runs too
ctest --test-dir build-asan --output-on-failure -E '^(analysis_|long_run_short|install_layout|packaging_|workflow_|implicit_step_physics)'
