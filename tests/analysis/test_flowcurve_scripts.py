#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# The flow-curve study's scripts (examples/flowcurve): block averages of known
# series, a summary that recovers the parameters of synthetic output files, the CSV's
# columns, and the workflow skipping finished points and restarting partial ones (with a
# stand-in lmp).
#   usage: test_flowcurve_scripts.py <examples/flowcurve folder>

import json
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
        f.write("# Time-averaged data\n# step strain ...\n")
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
    header = (["regime", "set", "phi", "gdot_over_gdot0", "St", "hmax", "N", "seeds", "strain",
               "discard"] + [c for q in quantities for c in (q, q + "_se")]
              + ["max_overlap", "core_hours_per_strain"])
    config = dict(study="fmt", N=10, strain=3.0, discard=1.0, seeds=[1], rates=dict(a=[0.01]),
                  phis=dict(a=[0.5]), only=["a"])
    p = study.points_of(study.study_of(config))[0]
    summary = {k: [1.0, 0.1] for k in summarize.SERIES + ["D_x", "xi"]}
    path = os.path.join(folder, "x.csv")
    study.write_csv(study.rows_of([dict(point=p, wall_seconds=36.0, summary=summary)]), path)
    with open(path) as f:
        assert f.readline().strip().split(",") == header
        row = f.readline().strip().split(",")
    assert row[:10] == ["a", "viscous", "0.5", "0.01", "0.05", "0.05", "10", "1", "3", "1"], row
    assert row[-1] == "%.6g" % (36.0 / 3600 / 3.0), row


def main():
    test_block_average()
    with tempfile.TemporaryDirectory() as d:
        test_summarize(d)
    with tempfile.TemporaryDirectory() as d:
        test_csv_format(d)
    with tempfile.TemporaryDirectory() as d:
        test_resume(d)
    print("flow-curve scripts: block averages, summary, CSV columns and workflow resume OK")


if __name__ == "__main__":
    main()
