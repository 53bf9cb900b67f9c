#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only
# valgrind memcheck of a short sheared run through every style of the plugin
# (tests/sanitize/in.memcheck: 120 spheres, 300 steps, a box flip, restart), with build/lmp.
# Fails on any invalid read or write, use of an uninitialised value or definite leak; Open MPI's
# own reports are suppressed (the suppression file Open MPI ships, and tests/sanitize/valgrind.supp
# for what MPI_Init allocates and MPI_Finalize does not free).
#   Usage: scripts/memcheck.sh [extra lmp -var arguments]
set -euo pipefail
cd "$(dirname "$0")/.."
[ -f build/lmp ] || { echo "memcheck.sh: build/lmp missing: run scripts/build.sh first" >&2; exit 1; }
command -v valgrind >/dev/null || { echo "memcheck.sh: valgrind not installed" >&2; exit 1; }
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
supp=(--suppressions="$PWD/tests/sanitize/valgrind.supp")
[ -f /usr/share/openmpi/openmpi-valgrind.supp ] && supp+=(--suppressions=/usr/share/openmpi/openmpi-valgrind.supp)
top=$PWD
( cd "$work" && OMP_NUM_THREADS=1 HWLOC_COMPONENTS=-x86 valgrind --tool=memcheck --error-exitcode=1 --leak-check=full \
    --errors-for-leak-kinds=definite --show-leak-kinds=definite --track-origins=yes --num-callers=50 \
    "${supp[@]}" --log-file=memcheck.log \
    "$top/build/lmp" -in "$top/tests/sanitize/in.memcheck" -log log.memcheck -screen none \
    -var plugin "$top/build/lubricateclmplugin.so" -var packing "$top/examples/shear/in.packing" "$@" ) \
  || { rc=$?; cat "$work/memcheck.log"; echo "memcheck.sh: valgrind reported errors (exit $rc)" >&2; exit 1; }
grep -E "ERROR SUMMARY|definitely lost|indirectly lost" "$work/memcheck.log" | sed 's/^==[0-9]*== /memcheck: /'
# both pair styles really ran: the serial one before the restart, /omp after it
for style in "pair lubricate/clm," "pair lubricate/clm/omp,"; do
  grep -q "$style" "$work/log.memcheck" \
    || { echo "memcheck.sh: the log does not show $style: the run did not use that style" >&2; exit 1; }
done
