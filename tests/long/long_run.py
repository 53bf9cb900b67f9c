#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
"""Long sheared runs above jamming: do they stay finite and bounded?

Runs tests/long/in.long_shear with build/lmp for each volume fraction, then reads the time
series it writes and reports, per run: steps, final strain, the largest overlap / d_ij over
the run, and the range of the kinetic and contact elastic energies and of sigma_xy. Exits
non-zero when a value is not finite or the largest overlap exceeds --max-overlap.

  tests/long/long_run.py                      # the documented study: N 400, 1e6 steps, 0.58 0.60
  tests/long/long_run.py --steps 20000 --N 300 --phis 0.60    # the CI version (ctest long_run_short)

Standard library only (the CI python has no numpy guaranteed).
"""
import argparse
import math
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def read_series(path):
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            rows.append([float(x) for x in line.split()])
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--lmp", default=os.path.join(ROOT, "build", "lmp"))
    ap.add_argument("--plugin", default=os.path.join(ROOT, "build", "lubricateclmplugin.so"))
    ap.add_argument("--N", type=int, default=400)
    ap.add_argument("--steps", type=int, default=1000000)
    ap.add_argument("--phis", nargs="+", default=["0.58", "0.60"])
    ap.add_argument("--rate", default="10.0", help="gdot/gdot_0 (friction on above 1)")
    ap.add_argument("--kn", default="1.0e4", help="normal contact stiffness (the example's 1e4)")
    ap.add_argument("--max-overlap", type=float, default=0.1,
                    help="fail above this overlap / d_ij (the pair style's warning threshold)")
    ap.add_argument("--workdir", default=".")
    args = ap.parse_args()

    ok = True
    print("| phi | kn | N | steps | strain | max overlap/d_ij | ke min..max | pe min..max | sigma_xy min..max | wall s |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for phi in args.phis:
        out = os.path.join(args.workdir, "long_phi%s_kn%s.dat" % (phi, args.kn))
        log = os.path.join(args.workdir, "long_phi%s_kn%s.log" % (phi, args.kn))
        every = max(1, min(1000, args.steps // 100))
        cmd = [args.lmp, "-in", os.path.join(HERE, "in.long_shear"), "-log", log, "-screen", "none",
               "-var", "plugin", args.plugin, "-var", "packing", os.path.join(ROOT, "examples", "shear", "in.packing"),
               "-var", "N", str(args.N), "-var", "phi", phi, "-var", "steps", str(args.steps),
               "-var", "every", str(every), "-var", "rate", args.rate, "-var", "kn", args.kn, "-var", "out", out]
        start = time.time()
        rc = subprocess.call(cmd)
        wall = time.time() - start
        if rc != 0:
            print("phi %s: lmp failed (exit %d), see %s" % (phi, rc, log))
            ok = False
            continue
        rows = read_series(out)
        if not rows or int(rows[-1][0]) != args.steps:
            print("phi %s: time series incomplete (%s)" % (phi, out))
            ok = False
            continue
        col = lambda k: [r[k] for r in rows]
        finite = all(math.isfinite(x) for r in rows for x in r)
        maxov = max(col(8))
        ke, pe, sxy = col(4), col(5), col(2)
        print("| %s | %s | %d | %d | %.3g | %.4f | %.3g..%.3g | %.3g..%.3g | %.3g..%.3g | %.0f |" % (
            phi, args.kn, args.N, args.steps, rows[-1][1], maxov, min(ke), max(ke), min(pe), max(pe),
            min(sxy), max(sxy), wall))
        with open(log) as f:
            warnings = sorted({l.strip() for l in f if l.startswith("WARNING")})
        for w in warnings:
            print("   " + w)
        if not finite:
            print("phi %s: non-finite values in %s" % (phi, out))
            ok = False
        if maxov > args.max_overlap:
            print("phi %s: largest overlap %.4f d_ij above %.3g" % (phi, maxov, args.max_overlap))
            ok = False
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
