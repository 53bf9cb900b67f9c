#!/bin/bash
# SPDX-License-Identifier: GPL-2.0-only
# Regenerates every figure of examples/model from the constitutive-model tool.
#   examples/model/make_figures.sh [path/to/lubeclm-model]   (default: build/lubeclm-model)
# The constants are those fitted to our DEM (dem_fit.params, fit_dem.py); PARAMS=FILE draws
# another file (PARAMS=examples/model/ness_sun_2016.params: the placeholders it replaced).
# Optional: DEM=points.csv (columns phi, gdot_over_gdot0, eta_r) to overlay DEM data;
# PYTHON=... to choose the interpreter (needs numpy and matplotlib).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
tool=${1:-build/lubeclm-model}
if [ ! -x "$tool" ]; then
  echo "make_figures.sh: no executable tool at '$tool' (build it first, or pass its path)" >&2
  exit 1
fi
params=${PARAMS:-$here/dem_fit.params}
if [ ! -f "$params" ]; then
  echo "make_figures.sh: no parameter file '$params' (examples/flowcurve/make_study.sh fit writes dem_fit.params)" >&2
  exit 1
fi
# numpy and matplotlib come from Debian; a python3 earlier on PATH may lack them.
python=${PYTHON:-python3}
if ! "$python" -c 'import numpy, matplotlib' 2>/dev/null; then python=/usr/bin/python3; fi
dem=()
if [ -n "${DEM:-}" ]; then dem=(--dem "$DEM"); fi
"$python" "$here/plot_model.py" flow --tool "$tool" --params "$params" \
  --out "$here/flow_curves.png" "${dem[@]}"
"$python" "$here/plot_model.py" inertia --tool "$tool" --params "$params" \
  --out "$here/onset_vs_inertia.png"
"$python" "$here/plot_model.py" regime --tool "$tool" --params "$params" \
  --out "$here/regime_map.png"
echo "wrote $here/flow_curves.png $here/onset_vs_inertia.png $here/regime_map.png"
