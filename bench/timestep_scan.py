#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
"""Largest stable timestep of examples/shear/in.shear_phi0.55 (its parameters).

Runs the example at each dt for the same strain and reports, per dt: whether the run
stayed finite, the largest overlap / d_ij over the run (compute contacts/clm, entry 5),
the largest potential energy per atom, and the mean eta_r against the smallest dt.
A dt is called stable when the run is finite, the largest overlap stays within 1.5x
and the mean eta_r within 10 % of the smallest dt's.

    bench/timestep_scan.py [--dts 5e-5 1e-4 2e-4 3e-4 5e-4] [--rate 1] [--strain 0.2] [--N 1000]
"""
import argparse
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(HERE)


def run(args, dt, work):
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    cmd = ["mpirun", "-np", str(args.ranks), args.lmp, "-in", "in.shear_phi0.55", "-log", "none",
           "-var", "plugin", args.plugin, "-var", "N", str(args.N), "-var", "rate", str(args.rate),
           "-var", "strain", str(args.strain), "-var", "dt", str(dt)]
    out = subprocess.run(cmd, cwd=work, env=env, capture_output=True, text=True).stdout
    rows = []
    for line in out.splitlines():
        parts = line.split()
        if len(parts) == 11 and re.match(r"^\d+$", parts[0]):
            rows.append([float(v) for v in parts])
    finite = bool(rows) and all(math.isfinite(v) for r in rows for v in r) and "ERROR" not in out
    return finite, rows


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--dts", type=float, nargs="+", default=[5e-5, 1e-4, 2e-4, 3e-4, 5e-4])
    p.add_argument("--rate", type=float, default=1.0)
    p.add_argument("--strain", type=float, default=0.2)
    p.add_argument("--N", type=int, default=1000)
    p.add_argument("--ranks", type=int, default=2)
    p.add_argument("--lmp", default=os.path.join(TOP, "build", "lmp"))
    p.add_argument("--plugin", default=os.path.join(TOP, "build", "lubricateclmplugin.so"))
    args = p.parse_args()
    args.lmp, args.plugin = os.path.abspath(args.lmp), os.path.abspath(args.plugin)
    work = tempfile.mkdtemp(prefix="dtscan")
    for f in ("in.shear_phi0.55", "in.packing"):
        shutil.copy(os.path.join(TOP, "examples", "shear", f), work)
    print("| dt | finite | max overlap/d_ij | mean eta_r (2nd half) | stable |")
    print("|---|---|---|---|---|")
    ref = None
    for dt in sorted(args.dts):
        finite, rows = run(args, dt, work)
        if not finite:
            print(f"| {dt:g} | no | - | - | no |")
            continue
        maxov = max(r[10] for r in rows)
        half = rows[len(rows) // 2:]
        eta = sum(r[4] for r in half) / len(half)
        if ref is None:
            ref = (maxov, eta)
        stable = maxov <= 1.5 * ref[0] and abs(eta - ref[1]) <= 0.1 * abs(ref[1])
        print(f"| {dt:g} | yes | {maxov:.4g} | {eta:.4g} | {'yes' if stable else 'no'} |", flush=True)
    shutil.rmtree(work)


if __name__ == "__main__":
    sys.exit(main())
