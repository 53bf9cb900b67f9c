#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
"""Contact-force distribution of a lubricate/clm run, against the seed's form

    PDF(theta) = a (1 - b exp(-theta^2)) exp(-c theta),   theta = |F_c| / (P d^2),

and the frictional fraction f = integral of the PDF above theta_CL = F_CL/(P d^2).

Input: a `dump local` file of `compute pair/local p3 p4 cutoff radius` (|F_n|, |F_t|
of each contact; examples/shear/in.shear_phi0.55 writes contact_forces.dump), the mean
pressure P (given, or the mean of column P of the example's time-series file), the
diameter d (default 1, the small spheres) and F_CL.

The PDF is fitted to the normalised histogram with a fixed by normalisation,
1/a = 1/c - b sqrt(pi)/2 exp(c^2/4) erfc(c/2), so b and c are the free parameters
(scipy.optimize.curve_fit, standard errors from its covariance). f is given both from
the fitted PDF (closed form) and as the counted fraction of contacts with |F_n| > F_CL.

    force_pdf.py contact_forces.dump --series shear_phi0.55.dat --fcl 0.0785 [--png pdf.png]
"""
import argparse
import math
import sys

import os
try:
    import numpy as np
    from scipy.optimize import curve_fit
    from scipy.special import erfc
except ModuleNotFoundError as missing:    # Debian: python3-numpy, python3-scipy, python3-matplotlib
    sys.exit(f"{os.path.basename(sys.argv[0])}: needs the Python module '{missing.name}' "
             "(Debian: apt-get install python3-numpy python3-scipy python3-matplotlib, "
             "or scripts/install-deps.sh)")
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "workflow"))
import run_rules  # noqa: E402


def read_dump_local(path):
    """Rows of all snapshots of a LAMMPS dump local file, as a 2D array."""
    rows, reading = [], False
    with open(path) as fh:
        for line in fh:
            if line.startswith("ITEM:"):
                reading = line.startswith("ITEM: ENTRIES")
                continue
            if reading and line.strip():
                rows.append([float(v) for v in line.split()])
    if not rows:
        raise SystemExit(f"force_pdf: no entries in {path}")
    return np.array(rows)


def mean_column(path, name):
    """Mean of a named column of a fix ave/time file whose title2 line names them."""
    header, data = None, []
    with open(path) as fh:
        for line in fh:
            if line.startswith("#"):
                words = line[1:].split()
                if name in words:
                    header = words
                continue
            data.append([float(v) for v in line.split()])
    if header is None:
        raise SystemExit(f"force_pdf: no column {name} in {path}")
    return float(np.mean(np.array(data)[:, header.index(name)]))


def norm_a(b, c):
    return 1.0 / (1.0 / c - b * math.sqrt(math.pi) / 2 * math.exp(c * c / 4) * erfc(c / 2))


def pdf(theta, b, c):
    return norm_a(b, c) * (1 - b * np.exp(-theta ** 2)) * np.exp(-c * theta)


def tail(theta0, b, c):
    """integral of pdf from theta0 to infinity"""
    g = math.sqrt(math.pi) / 2 * math.exp(c * c / 4) * erfc(theta0 + c / 2)
    return norm_a(b, c) * (math.exp(-c * theta0) / c - b * g)


def fit(theta, bins=40):
    top = np.quantile(theta, 0.995)
    hist, edges = np.histogram(theta, bins=bins, range=(0.0, top), density=False)
    centres = 0.5 * (edges[1:] + edges[:-1])
    width = edges[1] - edges[0]
    density = hist / (len(theta) * width)
    sigma = np.sqrt(np.maximum(hist, 1)) / (len(theta) * width)
    (b, c), cov = curve_fit(pdf, centres, density, p0=(0.5, 1.0), sigma=sigma,
                            absolute_sigma=True, bounds=([-5.0, 0.05], [0.999, 20.0]))
    return b, c, np.sqrt(np.diag(cov)), centres, density


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("dump")
    p.add_argument("--pressure", type=float, help="mean pressure P")
    p.add_argument("--series", help="time-series file with a column P (instead of --pressure)")
    p.add_argument("--fcl", type=float, required=True, help="critical load F_CL")
    p.add_argument("--d", type=float, default=1.0, help="diameter in theta (default 1)")
    p.add_argument("--bins", type=int, default=40)
    p.add_argument("--png", help="write a plot of histogram and fit")
    args = p.parse_args(argv)
    if args.pressure is None:
        if not args.series:
            p.error("give --pressure or --series")
        args.pressure = mean_column(args.series, "P")
        print(f"P from {args.series}: "
              f"{run_rules.describe_sampling(run_rules.series_sampling(args.series))}")
    if args.pressure <= 0:
        p.error(f"pressure must be > 0, got {args.pressure}")

    rows = read_dump_local(args.dump)
    fn, ft = rows[:, -2], rows[:, -1]
    theta = np.hypot(fn, ft) / (args.pressure * args.d ** 2)
    b, c, err, centres, density = fit(theta, args.bins)
    theta_cl = args.fcl / (args.pressure * args.d ** 2)
    print(f"contacts {len(theta)}  P {args.pressure:.6g}  theta_CL {theta_cl:.6g}")
    print(f"a {norm_a(b, c):.5g}  b {b:.5g} +- {err[0]:.2g}  c {c:.5g} +- {err[1]:.2g}")
    print(f"f_model {tail(theta_cl, b, c):.5g}  f_counted {np.mean(fn > args.fcl):.5g}")
    if args.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(5, 3.6))
        ax.semilogy(centres, density, "o", ms=3, label="DEM")
        ax.semilogy(centres, pdf(centres, b, c), "-", label=f"fit b={b:.2f} c={c:.2f}")
        ax.axvline(theta_cl, ls=":", c="k", label=r"$F_{CL}/Pd^2$")
        ax.set_xlabel(r"$\theta = |F_c|/Pd^2$")
        ax.set_ylabel("PDF")
        ax.legend()
        fig.tight_layout()
        fig.savefig(args.png, dpi=120)
    return 0


if __name__ == "__main__":
    sys.exit(main())
