#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only
# Build everything (scripts/build.sh) and run the main example on 2 MPI ranks.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cd examples/shear
mpirun -np 2 ../../build/lmp -in in.shear_phi0.55
