#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# The flow-curve study's scripts (examples/flowcurve): block averages of known
# series, a summary that recovers the parameters of synthetic output files (and the sampling
# stride their first line records), the CSV's columns, and the workflow skipping finished
# points and restarting partial ones (with a stand-in lmp). The rules of ../workflow/run_rules.py
# as the studies use them, against values worked out by hand from the committed CSVs: the
# squeeze limit against the one LAMMPS prints, the hard-particle kn and dt of flow points, the
# interpolated expected stress, the refusal of an explicit step past the limit, the 2 % overlap
# flag in the CSV and in the figures. LF_DEM's configuration as a data file (lfdem_packing.py).
#   usage: test_flowcurve_scripts.py <examples/flowcurve folder>

import csv
import json
import math
import os
import re
import subprocess
import sys
import tempfile

try:
    import numpy as np
except ModuleNotFoundError as missing:    # Debian: python3-numpy, python3-scipy, python3-matplotlib
    sys.exit(f"{os.path.basename(sys.argv[0])}: needs the Python module '{missing.name}' "
             "(Debian: apt-get install python3-numpy python3-scipy python3-matplotlib, "
             "or scripts/install-deps.sh)")

FLOWCURVE = os.path.abspath(sys.argv[1])
sys.path.insert(0, FLOWCURVE)
import lfdem_comparison  # noqa: E402
import make_figures  # noqa: E402
import run_rules  # noqa: E402 (study.py put ../workflow on the path)
import study  # noqa: E402
import summarize  # noqa: E402


def test_block_average():
    # 10 blocks of 7 samples whose means are 1..10: mean 5.5, error std(1..10)/sqrt(10)
    values = np.repeat(np.arange(1.0, 11.0), 7) + np.tile(np.linspace(-0.3, 0.3, 7), 10)
    mean, err = summarize.block_average(values, 10)
    assert abs(mean - 5.5) < 1e-12, mean
    assert abs(err - np.sqrt(sum((m - 5.5) ** 2 for m in range(1, 11)) / 9 / 10)) < 1e-12, err
    # samples that do not fill the last block are left out, not averaged in
    mean, _ = summarize.block_average(np.append(values, [1e6, 1e6]), 10)
    assert abs(mean - 5.5) < 1e-12, mean


def write_run(folder, eta_r, slope, xi):
    """Files of in.measure for a run of strain 3 (step = strain * 1000)."""
    strain = np.arange(1, 301) * 0.01
    ncol = len(summarize.SERIES)
    with open(os.path.join(folder, "shear_point.dat"), "w") as f:
        f.write("# fix series: ave/time Nevery 5 Nrepeat 200 Nfreq 1000\n"
                "# Time-averaged data\n# step strain ...\n")
        for k, s in enumerate(strain):
            cols = [eta_r + (0.5 if k % 2 else -0.5) if s < 1.0 else eta_r] + [0.1] * (ncol - 1)
            if s < 1.0:
                cols[0] += 100.0    # start-up transient, outside the window
            f.write(f"{int(round(s * 1000))} {s} " + " ".join(map(str, cols)) + "\n")
    with open(os.path.join(folder, "msd_point.dat"), "w") as f:
        for s in strain:
            f.write(f"{int(round(s * 1000))} {slope * s + 0.2} 0 0 {s}\n")
    r = (np.arange(30) + 0.5) * 0.1
    with open(os.path.join(folder, "vcorr_point.dat"), "w") as f:
        for step in (500, 1000, 1500, 2000, 2500, 3000):
            f.write(f"{step} 30\n")
            # the first windows (ending before strain 1.5) carry another decay: left out
            length = xi if step >= 1500 else 5.0 * xi
            for b in range(30):
                f.write(f"{b + 1} {r[b]} {0.4 * np.exp(-r[b] / length)} 100\n")


def test_summarize(folder):
    write_run(folder, eta_r=42.0, slope=0.37, xi=1.3)
    s = summarize.summarize(folder, "point", discard=1.0)
    assert abs(s["eta_r"][0] - 42.0) < 1e-9 and s["eta_r"][1] < 1e-9, s["eta_r"]
    assert abs(s["D_x"][0] - 0.37) < 1e-9, s["D_x"]
    assert abs(s["xi"][0] - 1.3) < 1e-9, s["xi"]
    assert abs(s["mean_overlap"][0] - 0.1) < 1e-12 and s["max_overlap"] == (0.1, 0.0), s
    # the stride the series records, in the summary of the workflow and in summarize.py's output
    assert study.summary_of(folder, dict(discard=1.0), 1.0)["sample_stride"] == 5
    out = subprocess.run([sys.executable, os.path.join(FLOWCURVE, "summarize.py"), folder],
                         capture_output=True, text=True, check=True).stdout
    assert "samples every 5 steps, each line the mean of 200 over 1000 steps" in out, out


def test_resume(folder):
    """The workflow (Snakefile, make_study.sh) with a stand-in lmp that writes a finished
    log and counts its invocations: an interrupted study (one point finished, one
    partial) runs every other point once, the partial one again from an empty folder,
    and a second invocation runs nothing."""
    fake = os.path.join(folder, "fake_lmp")
    calls = os.path.join(folder, "calls")
    with open(fake, "w") as f:
        f.write(f"#!/bin/sh\necho run >> {calls}\n"
                "printf 'LAMMPS (fake)\\nTotal wall time: 0:00:01\\n' > log.lammps\n")
    os.chmod(fake, 0o755)
    config = dict(study="resume", N=10, strain=3.0, discard=1.0, seeds=[1, 2],
                  rates=dict(a=[0.01, 0.03, 0.1, 0.3, 1.0]), phis=dict(a=[0.5]), only=["a"])
    pts = study.points_of(study.study_of(config))
    assert len(pts) == 10, len(pts)    # 5 rates x 2 seeds
    # the regime (a) points vary F_CL at St = 0.05: gdot/gdot_0 = 1.5 pi eta_f gdot / F_CL
    for p in pts:
        assert p["var"]["gdot"] == "0.05"
        assert abs(1.5 * np.pi * 0.05 / float(p["var"]["fcl"]) - p["rate"]) < 1e-12
    cfg = os.path.join(folder, "resume.yaml")
    with open(cfg, "w") as f:
        json.dump(config, f)    # JSON is YAML
    runs = os.path.join(folder, "runs_resume")
    # an interrupted study: one point finished, one partial (folder without done.json)
    os.makedirs(os.path.join(runs, pts[0]["name"]))
    with open(os.path.join(runs, pts[0]["name"], "done.json"), "w") as f:
        json.dump({"wall_seconds": 1.0}, f)
    os.makedirs(os.path.join(runs, pts[1]["name"]))
    with open(os.path.join(runs, pts[1]["name"], "stale"), "w") as f:
        f.write("left by the interrupted run")

    def snakemake():
        cmd = ["snakemake", "points", "--snakefile", os.path.join(FLOWCURVE, "Snakefile"),
               "--directory", folder, "--configfile", cfg, "--jobs", "2", "--rerun-triggers",
               "mtime", "--rerun-incomplete", "--quiet", "rules",
               "--config", f"lmp={fake}", "plugin=plugin.so", "nice=0"]
        r = subprocess.run(cmd, capture_output=True, text=True)
        assert r.returncode == 0, r.stdout + r.stderr
        return r.stdout + r.stderr

    out = snakemake()
    with open(calls) as f:
        assert len(f.readlines()) == 9, out    # all but the finished point, the partial one again
    assert not os.path.exists(os.path.join(runs, pts[1]["name"], "stale"))
    assert all(os.path.exists(os.path.join(runs, p["name"], "done.json")) for p in pts)
    with open(os.path.join(runs, pts[2]["name"], "done.json")) as f:
        done = json.load(f)
    assert done["lammps_version"] == "fake" and done["plugin_version"] == "0.1.0", done
    assert re.search(r"\[ *\d+/10\] a_phi0.5_rate.* \| ETA ", out), out
    out = snakemake()
    assert "Nothing to be done" in out, out
    with open(calls) as f:
        assert len(f.readlines()) == 9    # nothing rerun


def test_csv_format(folder):
    """rows_of/write_csv write the columns of results_STUDY.csv in their order: the point,
    then each quantity of summarize.py (max_overlap aside) with its error, D_x, xi,
    max_overlap and core_hours_per_strain (study.py's docstring)."""
    quantities = summarize.SERIES[:-1] + ["D_x", "xi"]
    assert quantities[-3:] == ["mean_overlap", "D_x", "xi"], quantities
    header = (["regime", "set", "phi", "gdot_over_gdot0", "St", "hmax", "N", "seeds", "strain",
               "discard"] + [c for q in quantities for c in (q, q + "_se")]
              + ["max_overlap", "overlap_flag", "kn", "dt", "sample_stride", "core_hours_per_strain"])
    config = dict(study="fmt", N=10, strain=3.0, discard=1.0, seeds=[1], rates=dict(a=[0.01, 1.0]),
                  phis=dict(a=[0.5]), only=["a"])
    low, high = study.points_of(study.study_of(config))
    items = []
    for p, overlap in ((low, 0.015), (high, 0.03)):
        summary = {k: [1.0, 0.1] for k in summarize.SERIES + ["D_x", "xi"]}
        summary["max_overlap"] = [overlap, 0.0]
        items.append(dict(point=p, wall_seconds=36.0, sample_stride=5, summary=summary))
    path = os.path.join(folder, "x.csv")
    study.write_csv(study.rows_of(items), path)
    with open(path) as f:
        assert f.readline().strip().split(",") == header
        rows = [line.strip().split(",") for line in f]
    assert rows[0][:10] == ["a", "viscous", "0.5", "0.01", "0.05", "0.05", "10", "1", "3", "1"], rows[0]
    assert rows[0][-1] == "%.6g" % (36.0 / 3600 / 3.0), rows[0]
    # the set's kn and the regime's dt at these small stresses; flagged above 2 % only
    assert rows[0][-6:-1] == ["0.015", "0", "100000", "0.0002", "5"], rows[0]
    assert rows[1][-6:-1] == ["0.03", "1", "100000", "0.0002", "5"], rows[1]


def fit_stress(regime, phi, rate, hmax=0.05, csv_name="results_fit.csv"):
    """sigma_xy = eta_f gdot eta_r (eta_f = 1, gdot = St) of one committed point, read here."""
    with open(os.path.join(FLOWCURVE, csv_name)) as f:
        row, = [r for r in csv.DictReader(f) if r["regime"] == regime and float(r["phi"]) == phi
                and float(r["gdot_over_gdot0"]) == rate and float(r["hmax"]) == hmax]
    return float(row["St"]) * float(row["eta_r"])


def test_squeeze_limit_as_lammps_prints_it():
    """run_rules.lubrication_time is the m/(6 pi eta a_sq(h_min)) of pair lubricate/clm's
    settings line (the committed reference log: eta_f = 1, h_min = 0.001 d_ij, d = 1, 1.4,
    kn 1e5), and its explicit limit half of it; a second case, eta_f 2.5 and h_min 0.002
    d_ij, as build/lmp printed it (8.791e-05, 2026-12-21)."""
    with open(os.path.join(FLOWCURVE, "log.21Dec26.flowcurve.viscous.g++.1")) as f:
        text = " ".join(f.read().split())
    m = re.search(r"eta_f = 1, gap floor hmin = 0.001 d_ij.*?limits 0.2 sqrt\(m/kn\) = (\S+) and "
                  r"m/\(6 pi eta a_sq\(h_min\)\) = ([0-9.e+-]+)", text)
    assert m, "no settings line of the viscous run in the reference log"
    assert "%.4g" % run_rules.lubrication_time(1.0) == m.group(2), m.group(2)
    assert "%.4g" % run_rules.contact_limit(1e5) == m.group(1), m.group(1)
    assert "%.4g" % run_rules.lubrication_time(2.5, hmin=0.002) == "8.791e-05"
    assert abs(run_rules.explicit_squeeze_limit(1.0) / (0.5 * float(m.group(2))) - 1.0) < 5e-4


def test_hard_particle_rule():
    """kn = max(the set's, 2e4 sigma_xy d) rounded up to 2 digits (c = 200, 1 %); dt follows."""
    kns = [run_rules.hard_particle_kn(s, 1e5) for s in (0.5, 5.0, 50.0, 164.0, 500.0)]
    assert kns == [1e5, 1e5, 1e6, 3.3e6, 1e7], kns    # 2e4 x 164 = 3.28e6 -> 3.3e6
    assert run_rules.hard_particle_kn(1e-3, 1e11) == 1e11    # never softer than the set's
    # 0.2 sqrt((pi/12)/3.3e6) = 5.633e-5 -> 5.6e-5; kn 1e5: 3.236e-4, the regime's 2e-4 wins
    assert run_rules.hard_particle_step(2e-4, 3.3e6) == 5.6e-5
    assert run_rules.hard_particle_step(2e-4, 1e5) == 2e-4
    # the constant covers the committed hard points: largest overlap <= 2 %, regimes (a), (b)
    c = []
    for name in ("results_fit.csv", "results_reduced.csv"):
        with open(os.path.join(FLOWCURVE, name)) as f:
            for r in csv.DictReader(f):
                kn = {"viscous": 1e5, "onset_st1": 1e6}.get(r["set"])
                if kn and float(r["max_overlap"]) <= 0.02:
                    c.append(float(r["max_overlap"]) * kn / (float(r["St"]) * float(r["eta_r"])))
    assert len(c) == 60 and 180 < max(c) <= run_rules.OVERLAP_PER_STRESS, (len(c), max(c))


def test_expected_stress():
    """ln sigma_xy linear in phi and ln rate between the committed points, held beyond."""
    s56, s57 = fit_stress("a", 0.56, 1.0), fit_stress("a", 0.57, 1.0)
    assert abs(s57 - 164.0025) < 1e-9, s57    # eta_r 3280.05 at gdot 0.05
    assert abs(study.expected_stress("a", 0.57, 1.0) - s57) < 1e-9
    assert abs(study.expected_stress("a", 0.565, 1.0) - math.sqrt(s56 * s57)) < 1e-9
    s57_03 = fit_stress("a", 0.57, 0.3)
    assert abs(study.expected_stress("a", 0.57, math.sqrt(0.3)) - math.sqrt(s57_03 * s57)) < 1e-9
    # beyond the measured phi (0.59 only in results_reduced.csv) and rates: the nearest
    s59 = fit_stress("a", 0.59, 1.0, csv_name="results_reduced.csv")
    assert abs(study.expected_stress("a", 0.60, 1.0) - s59) < 1e-9
    assert abs(study.expected_stress("a", 0.57, 3.0) - s57) < 1e-9
    # h_max 0.5: its own points where there are any
    s_h = fit_stress("a", 0.55, 1.0, hmax=0.5, csv_name="results_reduced.csv")
    assert abs(study.expected_stress("a", 0.55, 1.0, hmax=0.5) - s_h) < 1e-9


def test_flow_points_follow_the_rule():
    """Regime (a) at phi 0.57, rate 1: kn 3.3e6 (kt 2/7 of it in in.flowcurve), dt 5.6e-5, the
    steps and the series stride with them; at rate 0.01 the set's kn and the regime's dt;
    hard_particle: false keeps the set's kn and dt everywhere."""
    config = dict(study="hp", N=10, strain=3.0, discard=1.0, seeds=[1], rates=dict(a=[0.01, 1.0]),
                  phis=dict(a=[0.57]), only=["a"])
    low, high = study.points_of(study.study_of(config))
    assert (high["kn"], high["dt"], high["var"]["kn"], high["var"]["dt"]) == (3.3e6, 5.6e-5, "3.3e+06", 5.6e-5)
    assert high["steps"] == 1071429 and high["var"]["nout"] == 3570, high    # 3 / (0.05 x 5.6e-5)
    assert (low["kn"], low["dt"], "kn" in low["var"]) == (1e5, 2e-4, False), low
    soft = study.points_of(study.study_of(dict(config, hard_particle=False)))
    assert all((p["kn"], p["dt"], "kn" in p["var"]) == (1e5, 2e-4, False) for p in soft), soft
    # regime (b) at phi 0.57, rate 1: the inertial bound from rate 0.03 (sigma_xy 1082, grown as
    # gdot^2 to 1.2e6) is above the soft run's 6323 there; kn 2e4 x 1.2e6 in 2 digits
    b = study.points_of(study.study_of(dict(config, rates=dict(b=[1.0]), phis=dict(b=[0.57]), only=["b"])))
    bound = fit_stress("b", 0.57, 0.03) / 0.03 ** 2
    assert abs(study.expected_stress("b", 0.57, 1.0) - bound) < 1e-6 * bound and bound > 100 * fit_stress("b", 0.57, 1.0)
    expected_kn = math.ceil(2e4 * bound / 1e9 - 1e-9) * 1e9    # 2 digits, e10
    assert b[0]["kn"] == expected_kn == 2.5e10, (b[0]["kn"], expected_kn)
    # past the last measured rate: the bound from the last (rate 1e-4 -> 1e-3: x 100)
    assert abs(study.expected_stress("c", 0.57, 1e-3) - 100 * fit_stress("c", 0.57, 1e-4)) < 1e-3
    # regime (a) has no such bound: held at the last rate
    assert abs(study.expected_stress("a", 0.57, 3.0) - fit_stress("a", 0.57, 1.0)) < 1e-9


def test_explicit_past_the_limit_is_refused():
    """fix nve/sphere (config integrate) at the regime's dt 2e-4 is past 5.5e-5: refused with
    the point's name; regime (c) at 3e-7 is below it and runs explicitly; the LF_DEM comparison's
    runs pass, and the same run at dt 1e-4 would not."""
    config = dict(study="ex", N=10, strain=3.0, discard=1.0, seeds=[1], rates=dict(a=[0.01], c=[1e-5]),
                  phis=dict(a=[0.5], c=[0.5]), only=["a"], integrate="nve/sphere")
    try:
        study.points_of(study.study_of(config))
    except ValueError as e:
        assert "a_phi0.5_rate0.01_seed1" in str(e) and "past the explicit squeeze limit 5.52e-05" in str(e), e
    else:
        raise AssertionError("an explicit point at dt 2e-4 was accepted")
    c, = study.points_of(study.study_of(dict(config, only=["c"])))
    assert c["var"]["integrate"] == "nve/sphere" and c["dt"] == 3e-7, c
    for run in lfdem_comparison.runs():
        lfdem_comparison.point_of(*run)
    try:
        lfdem_comparison.point_of("x", 0.05, 1e5, 0.05, 1e-4, "nve/sphere")
    except ValueError:
        pass
    else:
        raise AssertionError("lfdem_comparison accepted an explicit run at dt 1e-4")


def test_validation_points():
    """config/validation.yaml: each knob alone around the default points, which follow the rule
    (phi 0.57, rate 1: kn 3.3e6, dt 5.6e-5); dt and kn factors of the default's, explicit at 5e-5
    (refused past the limit), N 4000 with one packing, h_min through the input's variable, St
    with the default's hardness kn/(sigma_xy d) (0.005: 1/10 of the stress, kn 3.3e5)."""
    import yaml
    with open(os.path.join(FLOWCURVE, "config", "validation.yaml")) as f:
        config = yaml.safe_load(f)
    pts = study.points_of(study.study_of(config))
    at = {(p["knob"], p["knob_value"]): p for p in pts
          if p["phi"] == 0.57 and p["rate"] == 1.0 and p["seed"] == 1}
    base = at[("default", 0.0)]
    assert (base["kn"], base["dt"], base["N"], base["name"]) == (3.3e6, 5.6e-5, 1000, "a_phi0.57_rate1_seed1")
    assert at[("dt", 0.25)]["dt"] == 0.25 * 5.6e-5 and at[("dt", 0.25)]["kn"] == 3.3e6
    ex = at[("explicit", 5e-5)]
    assert (ex["var"]["integrate"], ex["dt"], ex["kn"]) == ("nve/sphere", 5e-5, 3.3e6), ex
    assert at[("kn", 3.16)]["kn"] == 1e7 and at[("kn", 3.16)]["dt"] == 3.2e-5    # 0.2 sqrt((pi/12)/1e7)
    assert at[("kn", 0.316)]["kn"] == 1e6 and at[("kn", 0.316)]["dt"] == 1e-4
    for knob, value in (("N", 4000.0), ("hmax", 0.5), ("hmin", 1e-4)):    # kn and dt of the default
        assert (at[(knob, value)]["kn"], at[(knob, value)]["dt"]) == (3.3e6, 5.6e-5), at[(knob, value)]
    assert at[("hmin", 1e-4)]["var"]["hmin"] == "0.0001" and "hmin" not in base["var"]
    assert at[("hmax", 0.5)]["var"]["hmax"] == 0.5 and at[("N", 4000.0)]["var"]["N"] == 4000
    st = at[("St", 0.005)]
    assert (st["var"]["gdot"], st["kn"], st["dt"]) == ("0.005", 3.3e5, 1.7e-4), st
    assert abs(float(st["var"]["fcl"]) - 1.5 * math.pi * 0.005) < 1e-12    # gdot/gdot_0 held at 1
    seeds = lambda k, v: sorted(p["seed"] for p in pts if (p["knob"], p["knob_value"]) == (k, v))  # noqa: E731
    assert seeds("N", 4000.0) == [1] * 4 and seeds("N", 2000.0) == [1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3]
    assert len({p["name"] for p in pts}) == len(pts) == 172, len(pts)
    bad = dict(config, validation=dict(config["validation"], explicit=[1e-4]))
    try:
        study.points_of(study.study_of(bad))
    except ValueError as e:
        assert "explicit0.0001_seed1" in str(e), e
    else:
        raise AssertionError("an explicit validation point past the limit was accepted")


def test_validation_report(folder):
    """The report's verdicts from a CSV worked out by hand: the default eta_r 10 +- 0.1 and
    the quarter step 10.5 +- 0.1 are +5.0 +- 1.5 % (changed); kn x3.16 at 10.1 +- 0.1 is +1.0
    +- 1.4 % (unchanged); the tables hold every row, the figures exist."""
    import validation_report
    common = dict(regime="a", set="viscous", phi=0.55, gdot_over_gdot0=1.0, St=0.05, hmax=0.05,
                  N=1000, seeds=3, strain=5, discard=1, max_overlap=0.01, kn=3.7e5, dt=1.6e-4,
                  core_hours_per_strain=0.01)
    parts = dict(eta_fluid=4.0, eta_fluid_se=0.1, eta_contact=6.0, eta_contact_se=0.1, Z_fl=1.0,
                 Z_fl_se=0.0, Z_fr=1.0, Z_fr_se=0.0, f=0.9, f_se=0.01)
    rows = [dict(common, **parts, knob=k, knob_value=v, eta_r=eta, eta_r_se=0.1)
            for k, v, eta in (("default", 0.0, 10.0), ("dt", 0.25, 10.5), ("dt", 0.5, 10.2),
                              ("kn", 3.16, 10.1))]
    path = os.path.join(folder, "results_v.csv")
    study.write_csv(rows, path)
    rst = os.path.join(folder, "validation.rst")
    validation_report.report(path, os.path.join(folder, "fig"), rst)
    with open(rst) as f:
        text = f.read()
    assert "(1 -> 0.25, 3 and 3 packings): eta_r +5.0 +- 1.5 % (changed), Z +0.0 +- 0.0 % (unchanged)" in text, text
    assert "(1 -> 3.16, 3 and 3 packings): eta_r +1.0 +- 1.4 % (unchanged)" in text, text
    assert "0.55 1           0.25" in text and "1 (default)" in text, text
    for k in ("dt", "kn"):
        assert os.path.getsize(os.path.join(folder, "fig", f"validation_{k}.png")) > 0
    # the regimes section: regime (b) at phi 0.55 frictional from St 3 with eta_r = 100 St
    # (slope 1), 5 % errors, onset between St 1 (f 0.3) and 3 (f 0.96) at sqrt(3) in ln St
    # interpolation of f (0.5 at 0.2/0.66 of the way); Z_fr against regime (a)'s limit
    base = dict(common, **parts)
    base.update(hmax=0.05, seeds=3, max_overlap=0.005)
    for k in ("f", "Z_fr"):
        base.pop(k)
    reg = [dict(base, regime="b", set="onset_st1", St=st, gdot_over_gdot0=st / 10,
                eta_r=(100 * st if f >= 0.95 else 50.0), eta_r_se=(5 * st if f >= 0.95 else 1.0),
                f=f, Z_fr=2.0)
           for st, f in ((0.3, 0.0), (1.0, 0.3), (3.0, 0.96), (10.0, 0.99), (30.0, 0.995))]
    reg.append(dict(base, f=0.99, regime="a", St=0.05, gdot_over_gdot0=1.0, eta_r=300.0,
                    eta_r_se=3.0, Z_fr=2.5))
    for r in reg:
        r.pop("knob", None), r.pop("knob_value", None)
    study.write_csv(reg, os.path.join(folder, "results_regimes.csv"))
    section = validation_report.regimes_section(os.path.join(folder, "results_regimes.csv"), "x.png")
    expected_onset = math.exp(math.log(3.0) * (0.2 / 0.66))
    assert f"{expected_onset:.3g}" in section and "1.00 +- 0.0" in section, section
    assert "2.00 / 2.50" in section and "3-30" in section, section
    m, e = validation_report.weighted_slope([1.0, 10.0], [1.0, 100.0], [0.1, 10.0])
    assert abs(m - 2.0) < 1e-12 and abs(e - math.hypot(0.1, 0.1) / math.log(10.0)) < 1e-12


def test_flagged_points_in_the_figures(folder):
    """The points above 2 % overlap get a cross (one legend entry per axes), the others not."""
    rows = [dict(regime="a", hmax=0.05, phi=phi, gdot_over_gdot0=rate, St=0.05, eta_r=10.0 * phi,
                 eta_r_se=0.1, max_overlap=overlap)
            for phi, rate, overlap in ((0.5, 0.01, 0.001), (0.5, 1.0, 0.03), (0.55, 1.0, 0.025),
                                       (0.55, 0.01, 0.02))]
    fig, ax = make_figures.plt.subplots()
    make_figures.versus_phi(ax, rows, "eta_r", "k", "total")
    crosses = [line for line in ax.get_lines() if line.get_marker() == "x"]
    assert sorted(x for line in crosses for x in line.get_xdata()) == [0.5, 0.55], crosses
    labels = ax.get_legend_handles_labels()[1]
    assert labels.count(run_rules.FLAG_LABEL) == 1, labels
    make_figures.plt.close(fig)
    make_figures.flow_curves(rows, None, os.path.join(folder, "flow_curves.png"))
    assert os.path.getsize(os.path.join(folder, "flow_curves.png")) > 0


def test_lfdem_packing(folder):
    # two spheres of an LF_DEM configuration (radii 1 and 1.4 in its units, box 10): lengths
    # halved, LF_DEM's (x, y, z) as our (x, z, y), wrapped into the box; types by size; phi and
    # the smallest gap in units of the mean radius, worked out here
    src, dst = os.path.join(folder, "init.dat"), os.path.join(folder, "out.data")
    with open(src, "w") as f:
        f.write("# np1 np2 vf lx ly lz vf1 vf2 dispx dispy\n# 1 1 0.01 10 10 10 0 0 0 0\n"
                "1.0 2.0 3.0 1\n4.5 2.0 3.0 1.4\n")
    out = subprocess.run([sys.executable, os.path.join(FLOWCURVE, "lfdem_packing.py"), src, dst],
                         check=True, capture_output=True, text=True).stdout
    lines = open(dst).read().splitlines()
    atoms = [l.split() for l in lines[lines.index("Atoms # sphere") + 2:]]
    assert atoms == [["1", "1", "1", "1", "0.5", "1.5", "1"], ["2", "2", "1.4", "1", "2.25", "1.5", "1"]], atoms
    assert "0 5 xlo xhi" in lines and "0 0 0 xy xz yz" in lines
    phi = math.pi / 6 * (1 + 1.4 ** 3) / 125
    gap = (1.75 - 1.2) / 0.6    # centre distance 1.75, radii 0.5 + 0.7, mean radius 0.6
    assert f"phi {phi:.6f}" in out and f"smallest gap / mean radius {gap:.4f}" in out, out


def test_lfdem_section(folder):
    # our eta_r (without the solvent's 1) 19.0 +- 0.2 against LF_DEM's 20.0 +- 0.3: 0 % (met, Z
    # 2.70 against 2.75: -1.8 %); 15.0 against 20.0: -20 % (not met); LF_DEM run b absent: no row
    import validation_report
    ours, ref = os.path.join(folder, "ours.csv"), os.path.join(folder, "ref.csv")
    with open(ours, "w") as f:
        f.write("name,eta_r,eta_r_se,Z\npacking1_lfdem_model,19.0,0.2,2.70\n"
                "packing1_default,15.0,0.2,2.40\npacking2_default,15.0,0.2,2.40\n")
    with open(ref, "w") as f:
        f.write("run,eta_r,eta_r_err,Z\na,20.0,0.3,2.75\n")
    text = validation_report.lfdem_section(ours, ref)
    model = next(l for l in text.splitlines() if "packing1_lfdem_model" in l)
    default = next(l for l in text.splitlines() if "packing1_default" in l)
    assert "20.00 +- 0.20" in model and "+0.0 +- 1.8" in model and "-1.8" in model, model
    assert model.rstrip().endswith(" met") and "not met" not in model, model
    assert "-20.0" in default and default.rstrip().endswith("not met"), default
    assert "packing2_default" not in text    # LF_DEM's a2 is not in the reference file


def main():
    with tempfile.TemporaryDirectory() as d:
        test_lfdem_packing(d)
    with tempfile.TemporaryDirectory() as d:
        test_lfdem_section(d)
    test_block_average()
    with tempfile.TemporaryDirectory() as d:
        test_summarize(d)
    with tempfile.TemporaryDirectory() as d:
        test_csv_format(d)
    test_squeeze_limit_as_lammps_prints_it()
    test_hard_particle_rule()
    test_expected_stress()
    test_flow_points_follow_the_rule()
    test_explicit_past_the_limit_is_refused()
    test_validation_points()
    with tempfile.TemporaryDirectory() as d:
        test_validation_report(d)
    with tempfile.TemporaryDirectory() as d:
        test_flagged_points_in_the_figures(d)
    with tempfile.TemporaryDirectory() as d:
        test_resume(d)
    print("flow-curve scripts: LF_DEM's packing as a data file, the LF_DEM section of the report, block averages, summary and its stride, CSV columns, the squeeze "
          "limit against LAMMPS, the hard-particle rule and its flag, the explicit refusal, the "
          "validation study's points and report, and workflow resume OK")


if __name__ == "__main__":
    main()
