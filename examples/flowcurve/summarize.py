#!/usr/bin/env python3
# lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
# SPDX-License-Identifier: GPL-2.0-only
"""Steady-state averages of one sheared run, with standard errors.

Reads the files of ../shear/in.measure (shear_TAG.dat, msd_TAG.dat, vcorr_TAG.dat) and
averages every column of shear_TAG.dat over the strain window [--discard, end]:
the window is cut into --blocks equal blocks and the standard error is the spread
of the block means / sqrt(blocks) (block averaging: blocks longer than the
correlation strain of the stress, ~0.1, are nearly independent). D_x is the slope
of <x^2> against strain over the same window (../analysis/msd_fit.py), xi the fit
of c(r) = k exp(-r/xi) to the windows of c(r) that start after --discard
(../analysis/vcorr_fit.py); their errors are those of the fits. Where the run wrote the
contact forces of its steady state (contact_forces.dump, in.flowcurve's fdump), pdf_b and
pdf_c are the constants of the contact-force PDF of theta = |F_c|/(P d^2), P the window's
mean pressure (../analysis/force_pdf.py; errors from its fit). mean_overlap is averaged
like the others; max_overlap is the largest of its line means in the window.

    summarize.py RUNDIR [--tag point] [--discard 1.0] [--blocks 10] [--csv FILE]

prints the sampling of shear_TAG.dat (the stride its first line records) and one "name =
mean +- error" line per quantity (and with --csv writes them as one CSV row, columns name and
name_se). Import summarize() for a dict.
"""

import argparse
import os
import sys

try:
    import numpy as np
except ModuleNotFoundError as missing:    # Debian: python3-numpy, python3-scipy, python3-matplotlib
    sys.exit(f"{os.path.basename(sys.argv[0])}: needs the Python module '{missing.name}' "
             "(Debian: apt-get install python3-numpy python3-scipy python3-matplotlib, "
             "or scripts/install-deps.sh)")

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "analysis"))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "workflow"))
import force_pdf  # noqa: E402
import msd_fit  # noqa: E402
import run_rules  # noqa: E402
import vcorr_fit  # noqa: E402

# shear_TAG.dat columns (after step, strain) and their short names
# (spin = <omega_z>/gdot, eta_asym = the antisymmetric stress -(P_xy - P_yx)/(eta_f gdot);
# mean_overlap and max_overlap in d_ij; max_overlap stays last)
SERIES = ["eta_r", "eta_fluid", "eta_contact", "eta_cn", "eta_ct", "P", "Z_fl", "Z_fr", "f",
          "A12_fl", "A12_fr", "spin", "eta_asym", "mean_overlap", "max_overlap"]


def block_average(values, blocks):
    """Mean of the block means and its standard error (nan with fewer than 2 samples)."""
    blocks = min(blocks, len(values))
    if blocks < 2:
        return (float(np.mean(values)) if len(values) else np.nan), np.nan
    n = len(values) // blocks
    means = np.asarray(values[:n * blocks]).reshape(blocks, n).mean(axis=1)
    return means.mean(), means.std(ddof=1) / np.sqrt(blocks)


def read_series(path):
    data = np.atleast_2d(np.loadtxt(path, comments="#"))
    if data.shape[1] != 2 + len(SERIES):
        raise ValueError(f"{path}: expected {2 + len(SERIES)} columns, got {data.shape[1]}")
    return data


def summarize(rundir, tag="point", discard=1.0, blocks=10):
    """{name: (mean, standard error)} of the steady state of one run."""
    data = read_series(os.path.join(rundir, f"shear_{tag}.dat"))
    steady = data[:, 1] >= discard
    out = {}
    for k, name in enumerate(SERIES):
        col = data[steady, 2 + k]
        out[name] = (col.max(), 0.0) if name == "max_overlap" else block_average(col, blocks)
    msd = np.atleast_2d(np.loadtxt(os.path.join(rundir, f"msd_{tag}.dat"), comments="#"))
    try:
        slope, _, se, _, _ = msd_fit.fit_msd(msd[:, msd_fit.STRAIN],
                                            msd[:, msd_fit.COLUMN["x"]], discard)
        out["D_x"] = (slope, se)
    except ValueError:    # too few samples in the window
        out["D_x"] = (np.nan, np.nan)
    vpath = os.path.join(rundir, f"vcorr_{tag}.dat")
    out["xi"] = (np.nan, np.nan)
    if os.path.exists(vpath):
        out["xi"] = fit_xi(vpath, data, discard)
    fpath = os.path.join(rundir, "contact_forces.dump")
    if os.path.exists(fpath):
        rows = force_pdf.read_dump_local(fpath)
        theta = np.hypot(rows[:, -2], rows[:, -1]) / out["P"][0]
        b, c, err, _, _ = force_pdf.fit(theta)
        out["pdf_b"], out["pdf_c"] = (b, err[0]), (c, err[1])
    return out


def fit_xi(path, series, discard, min_pairs=20):
    """xi and its error from the c(r) windows that start at strain >= discard."""
    blocks = vcorr_fit.read_blocks(path)
    # a block written at step s averages the window that ends at s; windows are strain 0.5
    strain_of = dict(zip(series[:, 0].astype(int), series[:, 1]))
    steps = np.array(sorted(strain_of))
    keep = []
    for step, rows in blocks:
        end = np.interp(step, steps, [strain_of[s] for s in steps])
        if end - 0.5 >= discard - 1e-9 and np.any(rows[:, 1] != 0.0):
            keep.append((step, rows))
    if not keep:
        return np.nan, np.nan
    r, c, n = vcorr_fit.combine(keep)
    use = (c > 0) & (n >= min_pairs)
    if use.sum() < 4:
        return np.nan, np.nan
    try:
        _, _, xi, se_xi = vcorr_fit.fit_exponential(r[use], c[use], n[use])
    except SystemExit:    # c(r) does not decay over the bins (too short a run)
        return np.nan, np.nan
    return xi, se_xi


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("rundir")
    parser.add_argument("--tag", default="point")
    parser.add_argument("--discard", type=float, default=1.0,
                        help="strain before the steady state (default 1)")
    parser.add_argument("--blocks", type=int, default=10)
    parser.add_argument("--csv", help="also write the averages to this CSV file")
    args = parser.parse_args()
    result = summarize(args.rundir, args.tag, args.discard, args.blocks)
    series = os.path.join(args.rundir, f"shear_{args.tag}.dat")
    print(f"{series}: {run_rules.describe_sampling(run_rules.series_sampling(series))}")
    for name, (mean, err) in result.items():
        print(f"{name:12s} = {mean:.6g} +- {err:.2g}")
    if args.csv:
        with open(args.csv, "w") as f:
            f.write(",".join(["discard"] + [f"{n},{n}_se" for n in result]) + "\n")
            f.write(",".join([f"{args.discard:g}"] +
                             [f"{m:.6g},{e:.3g}" for m, e in result.values()]) + "\n")


if __name__ == "__main__":
    main()
