#!/usr/bin/env python3
# lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
# SPDX-License-Identifier: GPL-2.0-only
"""Velocity correlation length xi from compute vcorr/clm output.

Reads the file written by

    compute      vc all vcorr/clm na 5.0 50
    fix          vcout all ave/time N 1 N c_vc[*] mode vector file vcorr.dat

(N = the window of fix nonaffine/clm), combines the blocks (each bin's c(r)
weighted by its pair count, after skipping --skip blocks of start-up and the
blocks before the fix's first complete window, whose c(r) are all 0), and
fits c(r) = k exp(-r/xi) as a straight line log c = log k - r/xi over the
bins with c > 0, at least --min-pairs pairs and --rmin <= r <= --rmax.
The fit is weighted by c sqrt(n): the noise of a bin's mean is ~ 1/sqrt(n),
that of its log ~ 1/(c sqrt(n)). Standard errors come from the fit's
covariance, scaled by the residuals. Needs numpy only (python3-numpy).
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


def read_blocks(path):
    """(timestep, rows x [r, c, n]) for every block of a mode vector file."""
    blocks = []
    with open(path) as f:
        lines = [line.split() for line in f if line.strip() and not line.startswith("#")]
    i = 0
    while i < len(lines):
        step, nrows = int(lines[i][0]), int(lines[i][1])
        rows = np.array([[float(v) for v in line[1:4]] for line in lines[i + 1:i + 1 + nrows]])
        if rows.shape != (nrows, 3):
            sys.exit(f"{path}: block at step {step} is incomplete or has not 3 columns "
                     "(write c_ID[*] of compute vcorr/clm)")
        blocks.append((step, rows))
        i += 1 + nrows
    return blocks


def combine(blocks):
    """Pair-count weighted mean c(r) and total pair counts of the blocks."""
    r = blocks[0][1][:, 0]
    counts = sum(rows[:, 2] for _, rows in blocks)
    weighted = sum(rows[:, 1] * rows[:, 2] for _, rows in blocks)
    c = np.divide(weighted, counts, out=np.zeros_like(weighted), where=counts > 0)
    return r, c, counts


def fit_exponential(r, c, n):
    """k, xi and their standard errors of c = k exp(-r/xi)."""
    (slope, intercept), cov = np.polyfit(r, np.log(c), 1, w=c * np.sqrt(n), cov=True)
    if slope >= 0.0:
        sys.exit(f"c(r) does not decay over the fitted bins (slope of log c = {slope:.4g})")
    se_slope, se_intercept = np.sqrt(np.diag(cov))
    k, xi = np.exp(intercept), -1.0 / slope
    return k, k * se_intercept, xi, se_slope / slope**2


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("file", help="fix ave/time mode vector output of compute vcorr/clm")
    parser.add_argument("--skip", type=int, default=0, help="blocks to discard at the start")
    parser.add_argument("--min-pairs", type=float, default=20,
                        help="least pairs (over all blocks) for a bin to be fitted (default 20)")
    parser.add_argument("--rmin", type=float, default=0.0, help="smallest r fitted")
    parser.add_argument("--rmax", type=float, default=np.inf, help="largest r fitted")
    parser.add_argument("--diameter", type=float, default=1.0,
                        help="particle diameter d: xi is also printed in units of d")
    args = parser.parse_args()

    blocks = read_blocks(args.file)[args.skip:]
    # before the fix's first complete window every vbar, hence every c, is 0
    blocks = [(step, rows) for step, rows in blocks if np.any(rows[:, 1] != 0.0)]
    if not blocks:
        sys.exit(f"{args.file}: no block with non-zero c(r) after skipping {args.skip}")
    r, c, n = combine(blocks)
    use = (c > 0) & (n >= args.min_pairs) & (r >= args.rmin) & (r <= args.rmax)
    if use.sum() < 4:
        sys.exit(f"only {use.sum()} bins have c > 0 and >= {args.min_pairs} pairs "
                 "in the r range: at least 4 are needed")
    k, se_k, xi, se_xi = fit_exponential(r[use], c[use], n[use])

    print(f"blocks: {len(blocks)} (steps {blocks[0][0]} to {blocks[-1][0]}), "
          f"bins fitted: {use.sum()} (r = {r[use].min():.4g} to {r[use].max():.4g})")
    print(f"k  = {k:.6g} +- {se_k:.2g}")
    print(f"xi = {xi:.6g} +- {se_xi:.2g}  ({xi / args.diameter:.6g} +- "
          f"{se_xi / args.diameter:.2g} d)")


if __name__ == "__main__":
    main()
