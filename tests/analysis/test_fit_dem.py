#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
"""examples/model/fit_dem.py recovers known constants from a synthetic study CSV.

The synthetic regime-(a) points are made by the model in the DEM's own units (d = rho =
eta_f = 1, kn 1e5, gdot = 0.05, F_CL = 1.5 pi eta_f gdot / (gdot/gdot_0), P* = P*_ratio F_CL),
i.e. without the change of units that fit_dem.py makes (to each point's F_CL = 1): a wrong
conversion there (of the rate, the viscosity, the stiffness or the pressure) would not give
the constants back. Also checked: the force-PDF constants (medians) and the report's DST
window against its analytic onset.

    test_fit_dem.py TOOL
"""
import csv
import io
import math
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.abspath(os.path.join(HERE, "..", ".."))
FIT_DEM = os.path.join(REPO, "examples", "model", "fit_dem.py")
START = os.path.join(REPO, "examples", "model", "ness_sun_2016.params")

TRUTH = dict(alpha_hard_f=0.5, phi_m=0.585, P_star=0.7)    # P_star in units of F_CL/d^2
GDOT, KN, ETA = 0.05, 1.0e5, 1.0


def model_state(tool, phi, rate):
    fcl = 1.5 * math.pi * ETA * GDOT / rate
    args = [tool, "flow", "--params", START, "--set", "d=1", "--set", "rho=1",
            "--set", "eta_f=%r" % ETA, "--set", "k_n=%r" % KN, "--set", "F_CL=%r" % fcl,
            "--set", "P_star=%r" % (TRUTH["P_star"] * fcl),
            "--set", "alpha_hard_f=%r" % TRUTH["alpha_hard_f"],
            "--set", "phi_m=%r" % TRUTH["phi_m"],
            "--set", "sweep_P_min=1e-8", "--phi", "%g" % phi, "--control", "rate",
            "--range", "%r:%r:1" % (rate, rate)]
    out = subprocess.run(args, capture_output=True, text=True, check=True).stdout
    rows = list(csv.DictReader(io.StringIO(out)))
    return rows[0] if len(rows) == 1 else None    # a single state (no S-curve) only


def check_pdf_constants():
    """The force-PDF constants are medians over the regime-(a) points: one onset point with
    a wild b (as phi 0.50, rate 0.1 gave, b = -0.94) must not move them; the other regimes
    (no PDF, empty cells read as NaN) are left out."""
    sys.path.insert(0, os.path.dirname(FIT_DEM))
    import fit_dem
    rows = [dict(regime="a", phi=0.55, pdf_b=b, pdf_c=c)
            for b, c in ((0.45, 0.40), (0.50, 0.45), (-0.94, 0.19), (0.55, 0.50))]
    rows.append(dict(regime="b", phi=0.55, pdf_b=math.nan, pdf_c=math.nan))
    b, _, c, _, count, by_phi = fit_dem.pdf_constants(rows)
    assert count == 4, count
    assert abs(b - 0.475) < 1e-12 and abs(c - 0.425) < 1e-12, (b, c)    # medians of 4
    assert set(by_phi) == {0.55}, by_phi


def check_dst_window(tool, work):
    """The report's DST window against the analytic onset: for f = exp(-P*/P), hard particles,
    S-curves exist from phi_DST = phi_0 - 2 exp(-1/2) (phi_0 - phi_m)
    (doc/constitutive_model.rst); dst_window() must report the first phi of its 0.0025 grid
    at or above it, with a rate that falls across the unstable branch."""
    import fit_dem
    with open(START) as f:
        base = [ln for ln in f
                if ln.split("=")[0].strip() not in ("friction_model", "phi_m", "phi_0")]
    for phi_m, phi_0 in ((0.58, 0.64), (0.57, 0.66), (0.585, 0.62)):
        params = os.path.join(work, "exp.params")
        with open(params, "w") as f:
            f.writelines(base)
            f.write("friction_model = exp\nphi_m = %r\nphi_0 = %r\n" % (phi_m, phi_0))
        onset, depth = fit_dem.dst_window(tool, params)
        analytic = phi_0 - 2.0 * math.exp(-0.5) * (phi_0 - phi_m)
        assert onset is not None and analytic <= onset < analytic + 0.0025, \
            (phi_m, phi_0, onset, analytic)
        assert min(depth) == onset and all(ratio > 1 for ratio, _, _ in depth.values()), depth
        print("DST window from phi %.4f (analytic %.4f) at phi_m %g, phi_0 %g"
              % (onset, analytic, phi_m, phi_0))


def main():
    tool = sys.argv[1]
    check_pdf_constants()
    with tempfile.TemporaryDirectory() as work:
        check_dst_window(tool, work)
    rows = []
    for phi in (0.50, 0.53, 0.55):
        for rate in (0.001, 0.01, 0.03, 0.1, 0.3, 1.0):
            s = model_state(tool, phi, rate)
            if s is None:
                continue
            assert abs(float(s["gdot"]) - GDOT) < 1e-9 * GDOT, s
            eta_r, P = float(s["eta_r"]), float(s["P"])
            rows.append(dict(regime="a", set="viscous", phi=phi, gdot_over_gdot0=rate, St=GDOT,
                             hmax=0.05, N=1000, seeds=3, eta_r=eta_r, eta_r_se=0.03 * eta_r,
                             P=P, P_se=0.03 * P, f=float(s["f"])))
    assert len(rows) >= 15, len(rows)
    with tempfile.TemporaryDirectory() as work:
        path = os.path.join(work, "results_synthetic.csv")
        with open(path, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0]))
            w.writeheader()
            w.writerows(rows)
        done = subprocess.run([sys.executable, FIT_DEM, "--csv", path, "--tool", tool,
                               "--outdir", work, "--free", ",".join(TRUTH)],
                              capture_output=True, text=True)
        assert done.returncode == 0, done.stdout + done.stderr
        with open(os.path.join(work, "dem_fit_parameters.csv")) as f:
            fitted = {r["parameter"]: float(r["fitted"]) for r in csv.DictReader(f)}
        with open(os.path.join(work, "dem_fit_residuals.csv")) as f:
            worst = max(abs(float(r["residual_sigma"])) for r in csv.DictReader(f))
        for k in ("dem_fit.params", "dem_fit_report.md", "fit_flow_curves.png"):
            assert os.path.getsize(os.path.join(work, k)) > 0, k
    print("fitted", fitted, "largest residual %.2g errors" % worst)
    for key, value in TRUTH.items():
        assert abs(fitted[key] - value) < 1e-3 * abs(value), (key, fitted[key], value)
    assert worst < 0.05, worst
    print("fit_dem.py: constants recovered from %d synthetic points" % len(rows))


if __name__ == "__main__":
    main()
