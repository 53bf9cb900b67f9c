#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
"""An LF_DEM configuration file (its generator's init.dat: a comment line naming the columns
"# np1 np2 vf lx ly lz ...", a comment line of their values, then x y z radius per sphere) as
a LAMMPS data file for
in.flowcurve -var datafile: lengths halved (LF_DEM's small radius 1 is our small diameter 1),
LF_DEM's gradient axis z as our y (its flow x stays x, its y becomes our vorticity axis z: a
mirror image, which simple shear does not distinguish), a triclinic box with zero tilt, type 1
for the small spheres and 2 for the large, density 1. Prints N, the box, phi and the smallest
gap (in units of the pair's mean radius, LF_DEM's xi).

    lfdem_packing.py INIT.DAT OUT.data
"""
import math
import sys

import numpy as np


def convert(src, dst):
    with open(src) as f:
        f.readline()
        box = f.readline().split()
    L = float(box[4]) / 2.0    # "# np1 np2 vf lx ly lz": a cube, halved
    data = np.loadtxt(src, comments="#")
    pos = np.c_[data[:, 0], data[:, 2], data[:, 1]] / 2.0 % L
    diameter = data[:, 3]      # 2 x radius / 2
    small = diameter.min()
    types = np.where(diameter > 1.1 * small, 2, 1)
    phi = np.sum(math.pi / 6.0 * diameter ** 3) / L ** 3
    gaps = []
    for i in range(len(pos) - 1):
        d = pos[i + 1:] - pos[i]
        d -= L * np.rint(d / L)
        r = np.sqrt((d ** 2).sum(axis=1))
        mean_radius = (diameter[i] + diameter[i + 1:]) / 4.0
        gaps.append(((r - 2.0 * mean_radius) / mean_radius).min())
    with open(dst, "w") as f:
        f.write(f"LF_DEM configuration {src}, lengths halved, axes (x, z, y) -> (x, y, z)\n\n")
        f.write(f"{len(pos)} atoms\n2 atom types\n\n0 {L:.12g} xlo xhi\n0 {L:.12g} ylo yhi\n"
                f"0 {L:.12g} zlo zhi\n0 0 0 xy xz yz\n\nAtoms # sphere\n\n")
        for i, (p, d, t) in enumerate(zip(pos, diameter, types)):
            f.write(f"{i + 1} {t} {d:.12g} 1 {p[0]:.12g} {p[1]:.12g} {p[2]:.12g}\n")
    print(f"{src}: N {len(pos)} ({np.sum(types == 1)} small, {np.sum(types == 2)} large), "
          f"L {L:.6f}, phi {phi:.6f}, smallest gap / mean radius {min(gaps):.4f}")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    convert(sys.argv[1], sys.argv[2])
