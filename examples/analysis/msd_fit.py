#!/usr/bin/env python3
# lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
# SPDX-License-Identifier: GPL-2.0-only
"""Effective diffusion coefficient D from fix nonaffine/clm output.

Reads the file written by

    fix          na all nonaffine/clm
    fix          msdout all ave/time 100 1 100 f_na[*] file msd.dat

(columns: step, <dx^2>, <dy^2>, <dz^2>, strain gdot t) and fits
<x^2> = D_x gdot t + b by least squares over the samples with strain >=
--discard. The first strain units hold the short-time regime (the
displacement grows faster than linearly until neighbours have rearranged,
about strain 1 in dense suspensions): discard them. The standard error is
that of the fit; successive samples are correlated, so it underestimates the
true uncertainty: compare independent runs or halves of the run. Needs numpy
only (python3-numpy).
"""

import argparse
import sys

import os
try:
    import numpy as np
except ModuleNotFoundError as missing:    # Debian: python3-numpy, python3-scipy, python3-matplotlib
    sys.exit(f"{os.path.basename(sys.argv[0])}: needs the Python module '{missing.name}' "
             "(Debian: apt-get install python3-numpy python3-scipy python3-matplotlib, "
             "or scripts/install-deps.sh)")

COLUMN = {"x": 1, "y": 2, "z": 3}
STRAIN = 4


def fit_msd(strain, msd, discard):
    """(slope, intercept, their standard errors, samples used) of msd = D strain + b
    over the samples with strain >= discard."""
    use = strain >= discard
    if use.sum() < 4:
        raise ValueError(f"only {use.sum()} samples with strain >= {discard}: at least 4 are needed")
    (slope, intercept), cov = np.polyfit(strain[use], msd[use], 1, cov=True)
    se_slope, se_intercept = np.sqrt(np.diag(cov))
    return slope, intercept, se_slope, se_intercept, use


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("file", help="fix ave/time output of f_ID[*] of fix nonaffine/clm")
    parser.add_argument("--component", choices=COLUMN, default="x",
                        help="which <d^2> to fit (default x, the flow direction)")
    parser.add_argument("--discard", type=float, default=1.0,
                        help="fit only samples with strain >= this (default 1)")
    parser.add_argument("--diameter", type=float, default=1.0,
                        help="particle diameter d: D is also printed in units of d^2")
    args = parser.parse_args()

    data = np.atleast_2d(np.loadtxt(args.file, comments="#"))
    if data.shape[1] != 5:
        sys.exit(f"{args.file}: expected 5 columns (step and f_ID[*] of fix nonaffine/clm), "
                 f"got {data.shape[1]}")
    strain, msd = data[:, STRAIN], data[:, COLUMN[args.component]]
    try:
        slope, intercept, se_slope, se_intercept, use = fit_msd(strain, msd, args.discard)
    except ValueError as e:
        sys.exit(str(e))

    d2 = args.diameter**2
    print(f"samples fitted: {use.sum()} "
          f"(strain {strain[use].min():.4g} to {strain[use].max():.4g})")
    print(f"D_{args.component} = {slope:.6g} +- {se_slope:.2g}  ({slope / d2:.6g} +- "
          f"{se_slope / d2:.2g} d^2 per unit strain)")
    print(f"intercept = {intercept:.6g} +- {se_intercept:.2g}")


if __name__ == "__main__":
    main()
