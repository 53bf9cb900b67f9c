#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# The stress-control sweep's workflow (examples/stress_control/Snakefile) at its CI size
# (config/ci.yaml: one imposed-stress and one imposed-rate point, N = 300, strain 0.1),
# in a temporary folder: the CSV has sweep.py's columns (of which the committed sweep CSVs,
# older than its fluctuation and overlap columns, have the leading ones) and one row per point,
# the imposed stress roughly held and the imposed rate exact, the kn and dt of the hard-particle
# rule, the overlaps and the odd sampling stride recorded; the PNG and provenance exist; a second
# invocation reruns nothing.
#   usage: stress_control_ci.py --lmp LMP --plugin PLUGIN --model LUBECLM_MODEL
import argparse
import csv
import glob
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SC = os.path.abspath(os.path.join(HERE, "..", "..", "examples", "stress_control"))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--lmp", required=True)
    ap.add_argument("--plugin", required=True)
    ap.add_argument("--model", required=True)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as work:
        cmd = ["snakemake", "--snakefile", os.path.join(SC, "Snakefile"), "--directory", work,
               "--configfile", os.path.join(SC, "config", "ci.yaml"), "--jobs", "2",
               "--rerun-triggers", "mtime", "--quiet", "rules",
               "--config", f"lmp={args.lmp}", f"plugin={args.plugin}", f"model={args.model}"]
        for attempt in (1, 2):
            r = subprocess.run(cmd, capture_output=True, text=True)
            out = r.stdout + r.stderr
            if r.returncode != 0:
                sys.exit(f"snakemake failed:\n{out}")
            if attempt == 2 and "Nothing to be done" not in out:
                sys.exit(f"the second invocation ran jobs:\n{out}")
        sys.path.insert(0, SC)
        import sweep
        for committed in glob.glob(os.path.join(SC, "*.csv")):
            with open(committed) as f:
                header = next(csv.reader(f))
            assert header == sweep.COLUMNS[:len(header)], (committed, header)
        with open(os.path.join(work, "sweep_ci.csv")) as f:
            rows = list(csv.DictReader(f))
        assert list(rows[0]) == sweep.COLUMNS, (list(rows[0]), sweep.COLUMNS)
        assert [r["control"] for r in rows] == ["stress", "rate"], rows
        stress, rate = rows
        # imposed sigma_xy/P* = 2 (held to a factor 2 in so short a start-up) and imposed
        # gdot/gdot_0 = 1 (to the 6 digits with which the input prints F_CL)
        assert 1.0 < float(stress["sigma_hat"]) < 4.0, stress
        assert abs(float(rate["rate_hat"]) - 1.0) < 1e-4, rate
        assert float(rate["rate_hat_err"]) == 0.0, rate
        # the rule's kn and dt (config/ci.yaml), measured overlaps, in.stress_control's stride 5
        assert (float(stress["kn"]), float(stress["dt"])) == (4.2e5, 1e-4), stress
        assert (float(rate["kn"]), float(rate["dt"])) == (1.1e6, 9.7e-5), rate
        for r in rows:
            assert 0.0 < float(r["mean_overlap"]) <= float(r["max_overlap"]) < 0.02, r
            assert r["overlap_flag"] == "0" and float(r["sample_stride"]) == 5, r
        for f in ("sweep_ci.png", "sweep_ci.provenance.txt"):
            assert os.path.getsize(os.path.join(work, f)) > 0, f
        with open(os.path.join(work, "sweep_ci.provenance.txt")) as f:
            text = f.read()
        assert "plugin version: 0.1.0" in text and "git revision: " in text, text
    print("stress-control workflow (CI size): CSV, PNG, provenance and resume OK")


if __name__ == "__main__":
    main()
