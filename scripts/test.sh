#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only
# Build everything (scripts/build.sh) and run the whole test suite, then the robustness steps
# (doc/robustness.rst): the sanitizer build and its run (scripts/sanitize.sh), valgrind
# memcheck of a short run (scripts/memcheck.sh), and the suite against LAMMPS 4 Jul 2026
# (scripts/compat.sh; it fails when that source cannot be obtained, unless LUBECLM_SKIP_COMPAT=1).
set -euo pipefail
cd "$(dirname "$0")/.."
step() {
  local name=$1; shift
  local start=$SECONDS
  echo "=== $name"
  "$@"
  echo "=== $name: done in $((SECONDS - start)) s"
}
step build bash scripts/build.sh "$@"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
step "test suite" ctest --test-dir build --output-on-failure
step "sanitizers (ASan + UBSan)" bash scripts/sanitize.sh
step "valgrind memcheck" bash scripts/memcheck.sh
step "compatibility: LAMMPS 4 Jul 2026" bash scripts/compat.sh
