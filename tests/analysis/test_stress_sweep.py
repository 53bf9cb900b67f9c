#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# The stress-control sweep's analysis (examples/stress_control/sweep.py), on states and runs
# written by hand, whose answers are worked out by hand: packings combined into a mean and
# the standard error of their spread; the decreasing-branch verdict of the S-curve figure
# (the fall of the rate with rising stress, in standard errors); the fluctuations in time
# of one (switching) run, the viscosity <sigma>/<gdot> of a stalling one, the fluctuations of
# packings combined; the rows of a sweep still going; the controller settings of a config on
# the command line of its runs; the control mode of a run folder, from its time series. The
# hard-particle rule of the points (kn and dt from the imposed stress, or from the flow-curve
# study's at imposed rate), the refusal of an explicit step past the squeeze limit, the overlaps,
# kn, dt and sampling stride of a run's row, and the 2 % overlap flag in the table and the figure.
# The slab profiles (profiles.py) of a linear flow and of a banded one, and the profile steps.
#   usage: test_stress_sweep.py <examples/stress_control folder>

import csv
import json
import math
import os
import sys
import tempfile

sys.path.insert(0, os.path.abspath(sys.argv[1]))
import plot_sweep  # noqa: E402
import profiles  # noqa: E402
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


def write_run(rundir, samples, overlaps=None):
    """A hand-made run at F_CL = 3: samples (strain, gdot, sigma_xy, f), and per sample
    (mean, largest overlap) in the columns in.stress_control writes after Z (without overlaps:
    a series of the older input, which has neither them nor its sampling line)."""
    os.makedirs(rundir, exist_ok=True)
    with open(os.path.join(rundir, "log.lammps"), "w") as log:
        log.write("stress control: phi = 0.57, F_CL = 3, gdot_0 = 0.63662, P* = 3\n")
    with open(os.path.join(rundir, "stress_1.dat"), "w") as dat:
        if overlaps:
            dat.write("# fix series: ave/time Nevery 5 Nrepeat 200 Nfreq 1000\n")
        dat.write("# Time-averaged data for fix series\n# step strain gdot sigma_xy f Z_frictional\n")
        for i, (strain, gdot, sigma, f) in enumerate(samples):
            extra = " %g %g" % overlaps[i] if overlaps else ""
            dat.write(f"{1000 * (i + 1)} {strain} {gdot} {sigma} {f} 2.0{extra}\n")


def analysed_run(samples):
    with tempfile.TemporaryDirectory() as rundir:
        write_run(rundir, samples)
        return sweep.analyse(rundir, "stress")


def test_finished_rows():
    """A sweep still going: of its run folders, those with done.json are rows, by their point."""
    steady = [(0.25 * i, 1.0, 3.0, 0.9) for i in range(1, 40)]
    with tempfile.TemporaryDirectory() as runs:
        for seed in (1, 2, 3):
            write_run(os.path.join(runs, f"stress_1_seed{seed}"), steady)
            if seed != 2:    # seed 2 still running
                with open(os.path.join(runs, f"stress_1_seed{seed}", "done.json"), "w") as f:
                    json.dump(dict(point=dict(control="stress", phi=0.57, value=1.0, seed=seed)), f)
        rows = sweep.finished_rows(runs)
    assert [r["seed"] for r in rows] == [1, 3] and rows[0]["imposed"] == 1.0, rows
    assert abs(rows[1]["eta_r"] - 3.0) < 1e-12, rows[1]
    one, = sweep.combine(rows)
    assert one["seeds"] == 2, one


def test_control_of_a_run():
    """The control mode comes from the run's time series, whatever the folder is called;
    a folder with neither series, or with both, is an error that names the folder."""
    with tempfile.TemporaryDirectory() as top:
        run = os.path.join(top, "rate_looking_name")
        write_run(run, [(0.25 * i, 1.0, 3.0, 0.9) for i in range(1, 20)])
        assert sweep.control_of(run) == "stress"
        for name, files in (("empty", []), ("mixed", ["stress_1.dat", "rate_1.dat"])):
            folder = os.path.join(top, name)
            os.makedirs(folder)
            for fname in files:
                open(os.path.join(folder, fname), "w").close()
            try:
                sweep.control_of(folder)
            except RuntimeError as e:
                assert folder in str(e) and ("neither" if name == "empty" else "both") in str(e), e
            else:
                raise AssertionError(f"control_of accepted the folder {name}")


def test_analyse_fluctuations():
    """A run that switches: 39 samples at strain 0.25 .. 9.75; from strain 5 on, frictional
    (f 0.9, gdot 1) for 2 samples then frictionless (f 0.1, gdot 3) for 2. The window
    (strain >= 4.875: samples 20-39) starts frictional and ends frictionless: 4 rises of f
    through 1/2 (at samples 24, 28, 32, 36; 5 falls, 5 frictional stretches) over strain
    9.75 - 5 = 4.75, gdot 1 and 3 ten times each (CV 1/2), f at its two levels 10 times each."""
    switching = [(0.25 * i, 1.0, 3.0, 0.9) if i < 20 or (i - 20) % 4 in (0, 1) else
                 (0.25 * i, 3.0, 3.0, 0.1) for i in range(1, 40)]
    r = analysed_run(switching)
    assert abs(r["rate_cv"] - 0.5) < 1e-12, r["rate_cv"]
    assert abs(r["episodes"] - 4 / 4.75) < 1e-12, r["episodes"]
    assert abs(r["f_p5"] - 0.1) < 1e-12 and abs(r["f_p95"] - 0.9) < 1e-12, r
    assert abs(r["f"] - 0.5) < 1e-12 and r["strain"] == 9.75, r
    assert abs(r["rate_hat"] - 2.0 / (3.0 / (1.5 * math.pi))) < 1e-12, r["rate_hat"]


def test_viscosity_of_a_stalling_run():
    """The 5 blocks (4 samples each) of the window at gdot 0.1, 1, 1, 1, 1.9 under sigma_xy 3:
    eta_r = <sigma>/<gdot> = 3 (a mean of the block ratios would give 8.1), and its error that
    of <gdot> relative to it (sigma is constant): block means 1 -+ 0.9, 1, 1, 1, standard error
    sqrt(1.62 / 4 / 5) on a mean of 1."""
    stalling = [(0.25 * i, 1.0, 3.0, 0.9) for i in range(1, 20)]
    stalling += [(0.25 * i, (0.1, 1.0, 1.0, 1.0, 1.9)[(i - 20) // 4], 3.0, 0.9) for i in range(20, 40)]
    r = analysed_run(stalling)
    assert abs(r["eta_r"] - 3.0) < 1e-12, r["eta_r"]
    sem_g = math.sqrt((0.81 + 0.81) / 4.0 / 5.0)
    assert abs(r["eta_r_err"] - 3.0 * sem_g) < 1e-12, (r["eta_r_err"], 3.0 * sem_g)


def test_combine_fluctuations():
    """Packings combined: the means of their fluctuations, in the table; a CSV written before
    the fluctuation columns is combined without them and the table leaves them blank."""
    rows = [dict(control="stress", phi=0.57, imposed=1.0, seed=s, sigma_hat=1, sigma_hat_err=0,
                 rate_hat=0.01, rate_hat_err=0, eta_r=1, eta_r_err=0, f=0.5, Z_frictional=2,
                 strain=10, rate_cv=0.5, f_p5=0.1 * s, f_p95=0.9, episodes=s) for s in (1, 2, 3)]
    one, = sweep.combine(rows)
    assert abs(one["episodes"] - 2.0) < 1e-15 and abs(one["f_p5"] - 0.2) < 1e-15, one
    table = sweep.markdown_table([one])
    assert "| 1 | 3 |" in table and "0.20-0.90 | 2.0 |" in table, table
    old, = sweep.combine([{k: v for k, v in r.items() if k not in sweep.FLUCTUATIONS} for r in rows])
    assert not any(k in old for k in sweep.FLUCTUATIONS), old
    assert "| 0.50 | 2.00 |  |  |  | 10.0 |  |" in sweep.markdown_table([old]), sweep.markdown_table([old])


def test_overlaps_of_a_run():
    """The window (strain >= 4.875: samples 20-39) of a run whose largest overlap peaks at
    0.025 at sample 30 (0.05 at sample 5, outside it) and whose mean overlap is 0.004 in it:
    max 0.025, mean 0.004, flagged; the row has the point's kn and dt and the stride 5; the
    packings combined keep the largest and the flag, and the table shows it."""
    samples = [(0.25 * i, 1.0, 3.0, 0.9) for i in range(1, 40)]
    overlaps = [(0.002 if i < 20 else 0.004, 0.05 if i == 5 else 0.025 if i == 30 else 0.01)
                for i in range(1, 40)]
    with tempfile.TemporaryDirectory() as top:
        run = os.path.join(top, "stress_1")
        write_run(run, samples, overlaps)
        point = dict(control="stress", phi=0.57, value=1.0, seed=1, kn=2.8e5, dt=1.9e-4)
        row = sweep.row_of(point, run)
        old = os.path.join(top, "old")
        write_run(old, samples)
        old_row = sweep.row_of(dict(point, seed=2), old)
    assert abs(row["max_overlap"] - 0.025) < 1e-15 and abs(row["mean_overlap"] - 0.004) < 1e-15, row
    assert row["overlap_flag"] == 1 and (row["kn"], row["dt"], row["sample_stride"]) == (2.8e5, 1.9e-4, 5), row
    assert math.isnan(old_row["max_overlap"]) and old_row["overlap_flag"] == 0, old_row
    assert math.isnan(old_row["sample_stride"]), old_row
    one, = sweep.combine([row, dict(row, seed=2, max_overlap=0.012, overlap_flag=0, mean_overlap=0.002)])
    assert (one["max_overlap"], one["overlap_flag"]) == (0.025, 1), one
    assert abs(one["mean_overlap"] - 0.003) < 1e-15, one
    assert "| 0.025 (> 2 %) |" in sweep.markdown_table([one]), sweep.markdown_table([one])
    # plot_sweep crosses the flagged states: from a CSV's strings, or without the column
    assert [plot_sweep.flagged(r) for r in (dict(max_overlap="0.03"), dict(max_overlap="0.015"),
                                            dict(max_overlap=""), {})] == [1, 0, 0, 0]


def test_sampling_of_runs():
    """--table says with which stride the finished runs of a sweep were sampled."""
    samples = [(0.25 * i, 1.0, 3.0, 0.9) for i in range(1, 40)]
    with tempfile.TemporaryDirectory() as runs:
        for name, overlaps in (("stress_1", [(0.001, 0.002)] * 39), ("stress_2", None)):
            write_run(os.path.join(runs, name), samples, overlaps)
            with open(os.path.join(runs, name, "done.json"), "w") as f:
                json.dump(dict(point=dict(control="stress", phi=0.57, value=1.0, seed=1)), f)
        text = sweep.sampling_of_runs(runs)
    assert "samples every 5 steps, each line the mean of 200 over 1000 steps: 1 run(s)" in text, text
    assert "sampling stride not recorded" in text, text


def fit_stress(phi, rate):
    """sigma_xy of the flow-curve study's regime (a) point (gdot 0.05), read here."""
    with open(os.path.join(sys.argv[1], "..", "flowcurve", "results_fit.csv")) as f:
        row, = [r for r in csv.DictReader(f) if r["regime"] == "a" and float(r["phi"]) == phi
                and float(r["gdot_over_gdot0"]) == rate and float(r["hmax"]) == 0.05]
    return 0.05 * float(row["eta_r"])


def test_points_follow_the_hard_particle_rule():
    """Imposed sigma_xy = etar0 x rate0: 280 x 0.05 = 14 -> kn 2e4 x 14 = 2.8e5, dt 0.2
    sqrt((pi/12)/2.8e5) = 1.934e-4 -> 1.9e-4; 3300 x 0.05 = 165 -> kn 3.3e6, dt 5.6e-5; 29 x 0.05
    = 1.45 -> below the config's kn 1e5, which stays with its dt. At imposed rate 1 the flow-curve
    study's regime (a) stress at phi 0.57 (164.0 -> 3.3e6). hard_particle: false keeps kn, dt."""
    config = dict(N=1000, phi=0.57, seed=1, strain=40, dt=2e-4, kn=1e5, min_strain=10,
                  stress=[dict(value=1, etar0=280), dict(value=30, etar0=3300), dict(value=0.03, etar0=29)],
                  rate=[1])
    low_rate = sweep.points_of(config)
    got = [(p["kn"], p["dt"], p["var"]["kn"], p["var"]["dt"], p["steps"]) for p in low_rate]
    assert got[0] == (2.8e5, 1.9e-4, "280000", "0.00019", 4210526), got[0]    # 40 / (0.05 x 1.9e-4)
    assert got[1] == (3.3e6, 5.6e-5, "3.3e+06", "5.6e-05", 14285714), got[1]
    assert got[2] == (1e5, 2e-4, 1e5, 2e-4, 4000000), got[2]
    assert abs(fit_stress(0.57, 1.0) - 164.0025) < 1e-9
    assert got[3][:2] == (3.3e6, 5.6e-5), got[3]
    assert all((p["kn"], p["dt"], p["steps"]) == (1e5, 2e-4, 4000000)
               for p in sweep.points_of(dict(config, hard_particle=False)))


def test_explicit_past_the_limit_is_refused():
    """integrate nve/sphere at dt 1e-4 is past the squeeze limit 5.5e-5: refused, naming the
    point; at 5e-5 it runs (hard_particle off, so that the rule does not change dt)."""
    config = dict(N=300, phi=0.56, seed=1, strain=1, stress=[dict(value=2)], integrate="nve/sphere")
    try:
        sweep.points_of(config)
    except ValueError as e:
        assert "point stress_2:" in str(e) and "past the explicit squeeze limit" in str(e), e
    else:
        raise AssertionError("an explicit point at dt 1e-4 was accepted")
    p, = sweep.points_of(dict(config, dt=5e-5, hard_particle=False))
    assert p["var"]["integrate"] == "nve/sphere" and p["dt"] == 5e-5, p


def write_profiles(rundir, vx_of_y, sigma_of_z, ly=10.0, blocks=20):
    """A run folder with profile files of fix ave/chunk's layout (10 slabs, blocks every 1000
    steps; the slab values vx(y), n and s_xy with n s_xy = sigma(z)) and a log with its box."""
    os.makedirs(rundir, exist_ok=True)
    with open(os.path.join(rundir, "log.lammps"), "w") as f:
        f.write(f"Created triclinic box = (0 0 0) to ({ly} {ly} {ly}) with tilt (0 0 0)\n")
    for axis, values in (("y", vx_of_y), ("z", sigma_of_z)):
        with open(os.path.join(rundir, f"profile_{axis}_stress_0.57_1_1.0.dat"), "w") as f:
            f.write("# Chunk-averaged data\n# Timestep Number-of-chunks Total-count\n# Chunk Coord1 Ncount v density\n")
            for b in range(1, blocks + 1):
                f.write(f"{1000 * b} 10 400\n")
                for k in range(10):
                    c = 0.05 + 0.1 * k
                    wobble = 0.001 * (-1) ** (b + k)    # block to block noise, mean zero
                    v = values(c) + wobble
                    f.write(f"  {k + 1} {c} 40 {v if axis == 'y' else v / 0.5} 0.5\n")


def test_profiles():
    """A linear vx(y) (rate 0.05 over L_y 10) and a uniform stress: spreads ~0; two bands,
    the lower half at 1.5 times the mean rate and the upper at 0.5: a spread of 1 and a largest
    deviation of 0.5; a stress of 2.2 over half the z slabs and 2.0 over the rest: a spread of
    0.2 / 2.1. The profile steps of a config: strain 0.5 at rate0 0.05 and dt 2e-4, 50000."""
    with tempfile.TemporaryDirectory() as d:
        write_profiles(os.path.join(d, "linear"), lambda y: 0.5 * y, lambda z: 2.0)
        out, prof = profiles.analyse(os.path.join(d, "linear"))
        assert out["blocks"] == 11 and out["rate_spread"][0] < 0.05 and out["sigma_spread"][0] < 0.02, out
        band = lambda y: 0.75 * y if y < 0.5 else 0.375 + 0.25 * (y - 0.5)    # noqa: E731
        step = lambda z: 2.2 if z < 0.5 else 2.0    # noqa: E731
        write_profiles(os.path.join(d, "band"), band, step)
        out, prof = profiles.analyse(os.path.join(d, "band"))
        # 9 differences: 4 at 0.075/unit, 1 across the band edge (0.05), 4 at 0.025; mean 0.05
        assert abs(out["rate_spread"][0] - 1.0) < 0.05 and abs(out["rate_dev"][0] - 0.5) < 0.03, out
        assert abs(out["sigma_spread"][0] - 0.2 / 2.1) < 0.01, out
        profiles.figure(out, prof, os.path.join(d, "band.png"))
        assert os.path.getsize(os.path.join(d, "band.png")) > 0
    p, = sweep.points_of(dict(N=10, phi=0.57, seeds=[1], strain=3.0, dt=2e-4, kn=1e5,
                              profile_strain=0.5, stress=[{"value": 0.1, "etar0": 30}]))
    assert p["var"]["profile"] == 50000, p


def test_points_pass_the_controller_settings():
    config = dict(N=1000, phi=0.57, seeds=[1, 2], strain=40, dt=2e-4, min_strain=10, gain=80,
                  average=0.003125, stress=[dict(value=1, etar0=280)], hard_particle=False)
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
    test_profiles()
    test_points_follow_the_hard_particle_rule()
    test_explicit_past_the_limit_is_refused()
    test_overlaps_of_a_run()
    test_sampling_of_runs()
    test_combine()
    test_decreasing_branch()
    test_control_of_a_run()
    test_analyse_fluctuations()
    test_viscosity_of_a_stalling_run()
    test_combine_fluctuations()
    test_finished_rows()
    print("stress-control sweep analysis: combine, decreasing_branch, the fluctuations, the overlaps and "
          "their flag, the hard-particle rule and the explicit refusal as worked out")
