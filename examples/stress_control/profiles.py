#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
"""Slab profiles of a run of in.stress_control with -var profile (config profile_strain):
banding or not. Over the second half of the run's blocks (as sweep.py's averages):

  gradient banding   vx in 10 slabs across y: the local shear rate between neighbouring slabs
                     (9 interior differences; the periodic pair is the Lees-Edwards jump), its
                     spread (max - min) / mean, and the largest |local / mean - 1|
  vorticity banding  sigma_xy in 10 slabs along z (n <s_xy>, the pair's per-atom stress):
                     its spread (max - min) / mean and the largest |local / mean - 1|

Errors: the standard error of the mean over 5 blocks of the window. A band shows as a spread
well above its error (a shear band: some slabs at a multiple of the mean rate, others near 0).

    profiles.py RUNDIR [RUNDIR ...] [--png DIR]    # a line per run, a figure per run
"""
import argparse
import glob
import math
import os
import sys

try:
    import numpy as np
except ModuleNotFoundError as missing:    # Debian: python3-numpy, python3-matplotlib
    sys.exit(f"{os.path.basename(sys.argv[0])}: needs the Python module '{missing.name}' "
             "(Debian: apt-get install python3-numpy python3-scipy python3-matplotlib, "
             "or scripts/install-deps.sh)")


def read_chunks(path):
    """[(step, array of rows: chunk, coord, count, values...)] of a fix ave/chunk file."""
    blocks, rows, step, n = [], [], None, 0
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                continue
            words = line.split()
            if step is None or len(rows) == n:
                if step is not None:
                    blocks.append((step, np.array(rows)))
                step, n, rows = int(words[0]), int(words[1]), []
                continue
            rows.append([float(w) for w in words])
    if step is not None and len(rows) == n:
        blocks.append((step, np.array(rows)))
    return blocks


def window(blocks):
    """The blocks of the second half of the run."""
    last = blocks[-1][0]
    return [b for s, b in blocks if s >= 0.5 * last]


def block_means(values, nblocks=5):
    """Mean over the window and its standard error over nblocks (rows: time, columns: slabs)."""
    parts = np.array_split(np.asarray(values), nblocks)
    means = np.array([p.mean(axis=0) for p in parts if len(p)])
    return means.mean(axis=0), means.std(axis=0, ddof=1) / math.sqrt(len(means))


def spread(profile_blocks):
    """(max - min)/mean and max |x/mean - 1| of a profile, each with its block error."""
    parts = np.array_split(np.asarray(profile_blocks), 5)
    means = [p.mean(axis=0) for p in parts if len(p)]
    total = np.mean(means, axis=0)
    measure = lambda x: ((x.max() - x.min()) / x.mean(), np.abs(x / x.mean() - 1.0).max())    # noqa: E731
    per_block = np.array([measure(m) for m in means])
    err = per_block.std(axis=0, ddof=1) / math.sqrt(len(means))
    value = measure(total)
    return (value[0], err[0]), (value[1], err[1])


def box_height(rundir):
    """Ly of the run: the box its log says it created (in.packing)."""
    with open(os.path.join(rundir, "log.lammps")) as f:
        for line in f:
            if "orthogonal box" in line or "triclinic box" in line:
                lo, hi = line.split("to")
                ylo = float(lo.split("(")[1].split()[1])
                yhi = float(hi.split("(")[1].split()[1].rstrip(")"))
                return yhi - ylo
    raise RuntimeError(f"{rundir}: no box in log.lammps")


def analyse(rundir):
    """The banding measures of one run (dict) and its mean profiles (for the figure)."""
    py, = glob.glob(os.path.join(rundir, "profile_y_*.dat"))
    pz, = glob.glob(os.path.join(rundir, "profile_z_*.dat"))
    ly = box_height(rundir)
    wy, wz = window(read_chunks(py)), window(read_chunks(pz))
    vx = np.array([b[:, 3] for b in wy])
    coord = wy[0][:, 1] * ly
    rates = np.diff(vx, axis=1) / np.diff(coord)              # 9 interior slab pairs
    sigma = np.array([b[:, 3] * b[:, 4] for b in wz])         # n <s_xy> per slab
    rate_spread, rate_dev = spread(rates)
    sigma_spread, sigma_dev = spread(sigma)
    out = dict(run=os.path.basename(os.path.normpath(rundir)), blocks=len(wy),
               rate_spread=rate_spread, rate_dev=rate_dev, sigma_spread=sigma_spread, sigma_dev=sigma_dev)
    profiles = dict(y=coord / ly, vx=block_means(vx), z=wz[0][:, 1], sigma=block_means(sigma),
                    rate_mean=rates.mean())
    return out, profiles


def figure(out, prof, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (a, b) = plt.subplots(1, 2, figsize=(9, 3.6))
    vx, e = prof["vx"]
    a.errorbar(prof["y"], vx, yerr=e, marker="o", capsize=3)
    a.set_xlabel("y / L_y (slab centre)")
    a.set_ylabel("<v_x>")
    a.set_title(f"gradient: local rate spread {out['rate_spread'][0]:.2f} +- {out['rate_spread'][1]:.2f}", fontsize=9)
    s, e = prof["sigma"]
    b.errorbar(prof["z"], s / s.mean(), yerr=e / s.mean(), marker="o", capsize=3)
    b.set_xlabel("z / L_z (slab centre)")
    b.set_ylabel("sigma_xy / mean")
    b.set_title(f"vorticity: stress spread {out['sigma_spread'][0]:.2f} +- {out['sigma_spread'][1]:.2f}", fontsize=9)
    fig.suptitle(out["run"], fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("rundirs", nargs="+")
    ap.add_argument("--png", help="folder for a figure per run (profile_RUN.png)")
    args = ap.parse_args()
    pm = lambda t: f"{t[0]:.3f} +- {t[1]:.3f}"    # noqa: E731
    print("| run | blocks | local rate: spread | largest deviation | sigma_xy(z): spread | largest deviation |")
    print("| --- | --- | --- | --- | --- | --- |")
    for d in args.rundirs:
        out, prof = analyse(d)
        print(f"| {out['run']} | {out['blocks']} | {pm(out['rate_spread'])} | {pm(out['rate_dev'])} | "
              f"{pm(out['sigma_spread'])} | {pm(out['sigma_dev'])} |")
        if args.png:
            os.makedirs(args.png, exist_ok=True)
            figure(out, prof, os.path.join(args.png, f"profile_{out['run']}.png"))


if __name__ == "__main__":
    main()
