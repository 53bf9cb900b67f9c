#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
"""Long sheared runs above jamming: do they stay finite, bounded and stationary?

Runs tests/long/in.long_shear with build/lmp for each volume fraction, then reads the time
series it writes and reports, per run: steps, final strain, the largest overlap / d_ij over
the run, and the range of the kinetic and contact elastic energies and of sigma_xy. Exits
non-zero when a value is not finite, the largest overlap exceeds --max-overlap, or the run
is not stationary.

Stationarity: the second half of the series is cut into NBLOCK = 10 blocks (strain 0.25
each in the documented runs, longer than the correlation of these series, so the block
means are nearly independent). For sigma_xy, P, the contact energy pe, the kinetic energy
ke and the largest overlap, the block means must agree with a constant: the slope of a
straight line through them, in units of its standard error from the scatter about the
line, must stay below NSIGMA = 4 (a Student t with 8 degrees of freedom: a stationary
quantity exceeds it about 1 time in 250). A drift or a growth over the second half fails.
The report also gives the means of the two halves of the second half with their errors
(the standard error of their 5 block means). `--self-test` checks the test on synthetic
correlated series, stationary and drifting.

  tests/long/long_run.py                      # the documented study: N 400, 1e6 steps, 0.58 0.60
  tests/long/long_run.py --N 300 --phis 0.58 --kn 1.0e5 --max-overlap 0.3
                                                # the CI version (ctest long_run_short)
  tests/long/long_run.py --self-test            # the stationarity test on synthetic series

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
sys.path.insert(0, os.path.join(ROOT, "examples", "workflow"))
import run_rules  # noqa: E402


def read_series(path):
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            rows.append([float(x) for x in line.split()])
    return rows


NBLOCK = 10
NSIGMA = 4.0
# the columns of the series (in.long_shear) that must be stationary
STATIONARY = {"sigma_xy": 2, "P": 3, "ke": 4, "pe": 5, "max_overlap": 8}


def every_of(steps):
    """The sampling stride of a run of `steps` steps: odd (a step-to-step alternation cannot
    alias into the samples), a divisor of steps, about steps/100 and at most 1000."""
    return run_rules.odd_stride(steps, min(1000, steps // 100))


def mean(x):
    return sum(x) / len(x)


def mean_and_error(blocks):
    """Mean of block means and its standard error from their scatter."""
    m = mean(blocks)
    var = sum((b - m) ** 2 for b in blocks) / (len(blocks) - 1)
    return m, math.sqrt(var / len(blocks))


def slope_t(blocks):
    """Least-squares slope of the block means against their index, over its standard error."""
    n = len(blocks)
    k0, m = (n - 1) / 2.0, mean(blocks)
    sxx = sum((k - k0) ** 2 for k in range(n))
    slope = sum((k - k0) * (b - m) for k, b in enumerate(blocks)) / sxx
    resid = sum((b - m - slope * (k - k0)) ** 2 for k, b in enumerate(blocks)) / (n - 2)
    if resid == 0.0:
        return 0.0 if slope == 0.0 else math.inf
    return slope / math.sqrt(resid / sxx)


def stationarity(rows):
    """[(name, mean_A, err_A, mean_B, err_B, t, ok)]: the NBLOCK block means of the second
    half, the two halves' means and errors, the slope's t and whether it is below NSIGMA."""
    second = rows[len(rows) // 2:]
    n = len(second) // NBLOCK
    out = []
    for name, k in STATIONARY.items():
        blocks = [mean([r[k] for r in second[b * n:(b + 1) * n]]) for b in range(NBLOCK)]
        ma, ea = mean_and_error(blocks[:NBLOCK // 2])
        mb, eb = mean_and_error(blocks[NBLOCK // 2:])
        t = slope_t(blocks)
        out.append((name, ma, ea, mb, eb, t, abs(t) <= NSIGMA))
    return out


def self_test():
    """The stationarity test passes stationary correlated series and fails drifting ones."""
    import random
    rng = random.Random(7)

    def series(drift):
        rows, x = [], 0.0
        for i in range(400):
            x = 0.8 * x + rng.gauss(0.0, 1.0)    # correlation time of a few rows
            v = 10.0 + x + drift * i
            rows.append([i, i, v, v, v, v, 0.0, 0.0, v])
        return rows

    flagged_stationary = sum(not all(s[-1] for s in stationarity(series(0.0)))
                             for _ in range(200))
    missed_drift = sum(all(s[-1] for s in stationarity(series(0.05))) for _ in range(200))
    print("stationary series flagged: %d of 200; drifting series (0.05 per row, 10 over the "
          "second half, 6 standard deviations of the noise) passed: %d of 200"
          % (flagged_stationary, missed_drift))
    return 0 if flagged_stationary <= 10 and missed_drift <= 2 else 1


def parser():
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
    ap.add_argument("--self-test", action="store_true",
                    help="only check the stationarity test on synthetic series")
    return ap


def main():
    args = parser().parse_args()
    if args.self_test:
        return self_test()

    ok = True
    print("| phi | kn | N | steps | strain | max overlap/d_ij | ke min..max | pe min..max | sigma_xy min..max | wall s |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for phi in args.phis:
        out = os.path.join(args.workdir, "long_phi%s_kn%s.dat" % (phi, args.kn))
        log = os.path.join(args.workdir, "long_phi%s_kn%s.log" % (phi, args.kn))
        every = every_of(args.steps)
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
        print("   %s: %s" % (out, run_rules.describe_sampling(run_rules.series_sampling(out))))
        with open(log) as f:
            warnings = sorted({l.strip() for l in f if l.startswith("WARNING")})
        for w in warnings:
            print("   " + w)
        if not finite:
            print("phi %s: non-finite values in %s" % (phi, out))
            ok = False
        if len(rows) >= 4 * NBLOCK:
            for name, ma, ea, mb, eb, t, same in stationarity(rows):
                print("   %s, second half: %.4g +- %.2g then %.4g +- %.2g, slope %.1f errors%s" % (
                    name, ma, ea, mb, eb, t, "" if same else "  NOT STATIONARY"))
                if not same:
                    ok = False
        else:
            print("phi %s: %d rows, too few to test stationarity" % (phi, len(rows)))
            ok = False
        if maxov > args.max_overlap:
            print("phi %s: largest overlap %.4f d_ij above %.3g" % (phi, maxov, args.max_overlap))
            ok = False
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
