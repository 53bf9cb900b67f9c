#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# The stress-control sweep's analysis (examples/stress_control/sweep.py): packings combined
# into a mean and the standard error of their spread, and the decreasing-branch verdict of
# the S-curve figure (the fall of the rate with rising stress, in standard errors), on
# states whose answers are worked out by hand; the controller settings of a config reach
# the command line of its runs.
#   usage: test_stress_sweep.py <examples/stress_control folder>

import math
import os
import sys

sys.path.insert(0, os.path.abspath(sys.argv[1]))
import sweep  # noqa: E402


def state(sigma, rate, rate_err, control="stress"):
    return dict(control=control, sigma_hat=sigma, sigma_hat_err=0.01 * sigma, rate_hat=rate,
                rate_hat_err=rate_err, eta_r=sigma / rate, eta_r_err=0.0)


def test_combine():
    runs = [dict(control="stress", phi=0.57, imposed=1.0, seed=s, sigma_hat=sig, sigma_hat_err=0.1,
                 rate_hat=rate, rate_hat_err=1.0, eta_r=sig / rate, eta_r_err=1.0, f=f,
                 Z_frictional=z, strain=st)
            for s, sig, rate, f, z, st in ((1, 0.7, 0.006, 0.3, 1.0, 10.0),
                                          (2, 0.8, 0.008, 0.4, 1.2, 9.9),
                                          (3, 0.75, 0.010, 0.5, 1.4, 10.1))]
    runs.append(dict(runs[0], imposed=0.1, seed=1))    # a single run keeps its block error
    low, one = sweep.combine(runs)
    assert (low["imposed"], low["seeds"], low["rate_hat_err"]) == (0.1, 1, 1.0), low
    assert one["seeds"] == 3 and abs(one["rate_hat"] - 0.008) < 1e-15, one
    # spread 0.006, 0.008, 0.010: std 0.002 (ddof 1), error 0.002/sqrt(3)
    assert abs(one["rate_hat_err"] - 0.002 / math.sqrt(3.0)) < 1e-15, one
    assert abs(one["f"] - 0.4) < 1e-15 and one["min_strain"] == 9.9, one


def test_decreasing_branch():
    rising = [state(s, 0.01 * s, 1e-4) for s in (0.1, 0.3, 1.0, 3.0)]
    assert sweep.decreasing_branch(rising) is None
    # an S: up to 0.0155 at sigma 0.1, down to 0.0075 (and to 0.0070 with a 10x larger error),
    # up again; the imposed-rate states (any rates) are not part of it
    s_curve = [state(0.03, 0.0056, 1e-4), state(0.1, 0.0155, 3e-4), state(0.25, 0.012, 9e-4),
               state(0.75, 0.0075, 4e-4), state(2.6, 0.0070, 4e-3), state(10.0, 0.021, 1.4e-3),
               state(0.5, 1.0, 1e-6, control="rate"), state(5.0, 1e-4, 1e-6, control="rate")]
    errors, a, b, resolved = sweep.decreasing_branch(s_curve)
    assert (a["sigma_hat"], b["sigma_hat"]) == (0.1, 0.75), (a, b)
    assert abs(errors - 0.008 / 5e-4) < 1e-9 and resolved, errors
    # errors of 0.0022 each: the largest fall (0.0155 to 0.0070) is 2.7 errors, not resolved
    noisy = [dict(r, rate_hat_err=2.2e-3) for r in s_curve if r["control"] == "stress"]
    errors, a, b, resolved = sweep.decreasing_branch(noisy)
    assert abs(errors - 0.0085 / (2.2e-3 * math.sqrt(2.0))) < 1e-9 and not resolved, errors
    assert (a["sigma_hat"], b["sigma_hat"]) == (0.1, 2.6), (a, b)
    # the order is that of the measured stress, not of the rows
    assert sweep.decreasing_branch(list(reversed(rising))) is None


def test_points_pass_the_controller_settings():
    config = dict(N=1000, phi=0.57, seeds=[1, 2], strain=40, dt=2e-4, min_strain=10, gain=80,
                  average=0.003125, stress=[dict(value=1, etar0=280)])
    points = sweep.points_of(config)
    assert [p["name"] for p in points] == ["stress_1_seed1", "stress_1_seed2"], points
    args = sweep.lmp_args(points[0], "plugin.so")
    for key, value in (("gain", "80"), ("average", "0.003125"), ("sigma_hat", "1"),
                       ("etar0", "280"), ("min_strain", "10")):
        i = args.index(key)
        assert args[i - 1] == "-var" and args[i + 1] == value, (key, args)
    assert points[0]["steps"] == 4000000, points[0]    # strain 40 at rate0 0.05, dt 2e-4


if __name__ == "__main__":
    test_points_pass_the_controller_settings()
    test_combine()
    test_decreasing_branch()
    print("stress-control sweep analysis: combine and decreasing_branch as worked out")
