#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
"""Plot sweep.csv (sweep.py): gdot/gdot_0 and eta_r against sigma_xy/P*, imposed
stress and imposed rate (runs of several packings combined: mean and standard error of
their spread), with the constitutive model's S-curve (lubeclm-model flow --control
pressure: the whole curve, stable and unstable) and, with --flowcurve, the rate-controlled
flow curve of the same phi from a study CSV of ../flowcurve (regime (a)). A cross marks a
state whose largest overlap is above 2 % of d_ij (CSV column max_overlap; the hard-particle
limit not held there).

    ./plot_sweep.py sweep.csv --model ../../build/lubeclm-model --phi 0.56
    ./plot_sweep.py scurve_phi0.57.csv --phi 0.57 --flowcurve ../flowcurve/results_fit.csv --table
"""
import argparse
import csv
import io
import math
import os
import subprocess

import sys
try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # noqa: E402
except ModuleNotFoundError as missing:    # Debian: python3-numpy, python3-scipy, python3-matplotlib
    sys.exit(f"{os.path.basename(sys.argv[0])}: needs the Python module '{missing.name}' "
             "(Debian: apt-get install python3-numpy python3-scipy python3-matplotlib, "
             "or scripts/install-deps.sh)")

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "model"))
sys.path.insert(0, os.path.join(HERE, "..", "workflow"))
import run_rules  # noqa: E402
import sweep  # noqa: E402
from model_params import figure_params  # noqa: E402


def flowcurve_points(path, phi):
    """Regime-(a) rows of a flow-curve study CSV at phi, as sweep rows at imposed rate:
    sigma_xy/P* = eta_r (gdot/gdot_0) / (1.5 pi) in the viscous units of the study."""
    out = []
    for r in csv.DictReader(open(path)):
        if r["regime"] != "a" or abs(float(r["phi"]) - phi) > 1e-9 or float(r["hmax"]) != 0.05:
            continue
        rate, eta, se = float(r["gdot_over_gdot0"]), float(r["eta_r"]), float(r["eta_r_se"])
        out.append(dict(sigma_hat=eta * rate / (1.5 * math.pi),
                        sigma_hat_err=se * rate / (1.5 * math.pi), rate_hat=rate,
                        rate_hat_err=0.0, eta_r=eta, eta_r_err=se, seeds=r["seeds"], N=r["N"],
                        max_overlap=r["max_overlap"]))
    return out


def flagged(row):
    """A state above the 2 % overlap (a row without max_overlap is not)."""
    return run_rules.overlap_flag(float(row.get("max_overlap") or math.nan))


def model_curve(model, params, phi):
    out = subprocess.run([model, "flow", "--params", params, "--phi", str(phi)],
                         check=True, capture_output=True, text=True).stdout
    rows = list(csv.DictReader(io.StringIO(out)))
    # split into runs of equal branch, for solid (stable) / dashed (unstable) lines
    runs, current = [], []
    for r in rows:
        if current and r["branch"] != current[-1]["branch"]:
            runs.append(current)
            current = [current[-1]]    # joined lines
        current.append(r)
    if current:
        runs.append(current)
    return runs


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("csv")
    p.add_argument("--model", default=os.path.join(HERE, "../../build/lubeclm-model"))
    p.add_argument("--params", default=figure_params(),
                   help="model constants (default: ../model/dem_fit.params, the fit to our DEM)")
    p.add_argument("--phi", type=float, default=0.56)
    p.add_argument("--output", default=None, help="PNG (default: next to the CSV)")
    p.add_argument("--flowcurve", help="study CSV of ../flowcurve: its regime-(a) points at --phi")
    p.add_argument("--table", action="store_true",
                   help="also print the imposed-stress states as a Markdown table (README.md)")
    args = p.parse_args()
    rows = list(csv.DictReader(open(args.csv)))
    if rows and "seed" in rows[0]:
        rows = sweep.combine(rows)
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4.2))
    flow = flowcurve_points(args.flowcurve, args.phi) if args.flowcurve else []
    for r in flow:
        r["control"] = "flowcurve"
    flow_label = ("imposed rate, flow-curve study (N %s, %s packings)" % (flow[0]["N"], flow[0]["seeds"])
                  if flow else "")
    for control, style, label in (("stress", dict(fmt="o", color="C0"), "imposed stress"),
                                  ("rate", dict(fmt="s", color="C3", mfc="none"), "imposed rate"),
                                  ("flowcurve", dict(fmt="D", color="C2", mfc="none"), flow_label)):
        sel = [r for r in rows + flow if r["control"] == control]
        if not sel:
            continue
        x = [float(r["sigma_hat"]) for r in sel]
        xe = [float(r["sigma_hat_err"]) for r in sel]
        ax1.errorbar(x, [float(r["rate_hat"]) for r in sel], xerr=xe,
                     yerr=[float(r["rate_hat_err"]) for r in sel], label=f"DEM, {label}", **style)
        ax2.errorbar(x, [float(r["eta_r"]) for r in sel], xerr=xe,
                     yerr=[float(r["eta_r_err"]) for r in sel], label=f"DEM, {label}", **style)
    crossed = [r for r in rows + flow if flagged(r)]
    for ax, key in ((ax1, "rate_hat"), (ax2, "eta_r")):
        ax.plot([float(r["sigma_hat"]) for r in crossed], [float(r[key]) for r in crossed], "x",
                color="k", ms=9, mew=1.4, zorder=5,
                label=run_rules.FLAG_LABEL if crossed and ax is ax1 else None)
    first = {True: True, False: True}
    for run in model_curve(args.model, args.params, args.phi):
        stable = run[-1]["stable"] in ("1", "true", "yes")    # run[0] joins the previous run
        s = [float(r["sigma_xy"]) for r in run]
        kw = dict(color="k", lw=1.2, ls="-" if stable else "--")
        lab = ("model, stable" if stable else "model, unstable") if first[stable] else None
        first[stable] = False
        ax1.plot(s, [float(r["gdot_over_gdot0"]) for r in run], label=lab, **kw)
        ax2.plot(s, [float(r["eta_r"]) for r in run], **kw)
    for ax in (ax1, ax2):
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(r"$\sigma_{xy}/P^*$")
        ax.set_xlim(0.01, 300)
    ax1.set_ylabel(r"$\dot\gamma/\dot\gamma_0$")
    ax2.set_ylabel(r"$\eta_r$")
    ax2.set_ylim(10, 3e4)
    ax1.set_ylim(1e-3, 10)
    ax1.legend(fontsize=8)
    ax1.set_title(f"phi = {args.phi}")
    sentence, title = sweep.verdict(sweep.decreasing_branch(rows))
    print(sentence)
    ax2.set_title("rate falling with rising stress: " + title, fontsize=9)
    if args.table:
        print(sweep.markdown_table(rows))
    fig.tight_layout()
    out = args.output or os.path.splitext(args.csv)[0] + ".png"
    fig.savefig(out, dpi=120)
    print("wrote", out)


if __name__ == "__main__":
    main()
