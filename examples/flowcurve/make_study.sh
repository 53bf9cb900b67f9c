#!/bin/bash
# SPDX-License-Identifier: GPL-2.0-only
# The one command of the flow-curve study: runs (or resumes) every point, writes the CSV
# and its provenance, then regenerates every figure (PNG) of examples/flowcurve and
# examples/constraint2d, through the Snakemake workflow of this folder (Snakefile).
#   examples/flowcurve/make_study.sh [ci|reduced|fit|regimes|validation|full] [snakemake options...]
# reduced (default): ~20 min on 2 idle cores (measured 19.6); ci: seconds (figures in figures_ci/);
# fit: the model's data set; regimes: the seed's Figs. 2a-c with hard particles (8.5 core-hours);
# validation: doc/validation.rst (34 core-hours);
# full: see examples/flowcurve/README.md (meant for a cluster: --profile examples/workflow/slurm).
# Finished points (runs_STUDY/POINT/done.json) are never rerun, so an interrupted study
# resumes where it stopped; a finished study only redraws what is missing (seconds).
# Extra options go to snakemake, e.g. -n (list what would run), -j 4, --profile DIR,
# --config lmp=/path/to/lmp plugin=/path/to/lubricateclmplugin.so.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
study=${1:-reduced}
shift || true
# a study is a config file: config/ci.yaml, reduced.yaml, fit.yaml, regimes.yaml, validation.yaml, full.yaml
[ -f "$here/config/$study.yaml" ] || { echo "usage: $0 [ci|reduced|fit|regimes|validation|full] [snakemake options...]" >&2; exit 2; }
command -v snakemake >/dev/null || { echo "$0: snakemake not found (scripts/install-deps.sh installs it)" >&2; exit 1; }
export CLM_STUDY_START=${CLM_STUDY_START:-$(date +%s)}
# 2 jobs on 2 cores (with a --profile, the profile's number of cluster jobs); only a
# missing output makes a rule run (not a changed Snakefile or parameter), so finished
# points stay finished; a point that fails does not stop the others
jobs=(--jobs 2)
for a in "$@"; do case "$a" in --profile|--profile=*) jobs=() ;; esac; done
exec snakemake --snakefile "$here/Snakefile" --directory "$here" \
  --configfile "$here/config/$study.yaml" "${jobs[@]}" \
  --rerun-triggers mtime --rerun-incomplete --keep-going --quiet rules "$@"
