#!/bin/bash
# SPDX-License-Identifier: GPL-2.0-only
# The one command of the flow-curve study: runs (or resumes) every point, writes the
# CSV, then regenerates every figure (PNG) of examples/flowcurve and examples/constraint2d.
#   examples/flowcurve/make_study.sh [reduced|full] [run_study.py options...]
# reduced (default): ~45 min on 2 free cores; full: see examples/flowcurve/README.md.
# A finished study only redraws its figures (seconds).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
study=${1:-reduced}
shift || true
python=/usr/bin/python3    # Debian's, with numpy and matplotlib
"$python" "$here/run_study.py" --study "$study" "$@"
"$python" "$here/make_figures.py" --csv "$here/results_$study.csv" --runs "$here/runs_$study"
