#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
"""The constitutive model fitted to our DEM flow curves (examples/model/README.md, "Fit").

Reads the study CSV of ../flowcurve (results_fit.csv: regimes (a), (b), (c), three packings
per point), puts every point in the model's units (d = rho = 1 and the point's own F_CL = 1,
so each point carries its own eta_f and k_n), takes the force-PDF constants pdf_b, pdf_c
from the measured contact forces of the regime-(a) points, and runs

    lubeclm-model fit --data dem_fit_data.csv --free KEYS --residuals ... --params-out ...

(GSL's trust-region least squares on ln sigma_xy and ln P, each in units of its error over
the packings). Writes, in --outdir:

  dem_fit_data.csv        the fit's input, model units
  dem_fit_parameters.csv  fitted constants, standard errors, correlations (the tool's CSV)
  dem_fit_residuals.csv   model against DEM per point (residuals in units of the DEM error)
  dem_fit.params          the fitted parameter file, with the errors and provenance on top
  dem_fit_report.md       the tables of README.md (constants, residuals)
  fit_flow_curves.png     DEM and the fitted model at the DEM's own conditions

    fit_dem.py --csv ../flowcurve/results_fit.csv --tool ../../build/lubeclm-model
"""
import argparse
import csv
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(REPO, "examples", "flowcurve"))
try:
    import numpy as np
    import plot_model
    import study
except ModuleNotFoundError as missing:    # Debian: python3-numpy, python3-scipy, python3-matplotlib
    sys.exit(f"{os.path.basename(sys.argv[0])}: needs the Python module '{missing.name}' "
             "(Debian: apt-get install python3-numpy python3-scipy python3-matplotlib, "
             "or scripts/install-deps.sh)")

START = os.path.join(HERE, "ness_sun_2016.params")
REGIMES = study.REGIMES
# The constants the data constrain (README.md says why the others stay as they are).
FREE = ["alpha_hard_f", "alpha_hard_c", "alpha_K", "phi_m", "phi_0", "P_star", "mu_1m", "mu_10"]
# A floor on the relative error of a point: three packings give a spread that is itself
# uncertain by ~50 %, and N = 1000 adds a finite-size error the spread does not see.
REL_FLOOR = 0.03
# where the report gives the depth of the model's S-curve: the stress-controlled sweeps
PHI_S = (0.55, 0.56, 0.57, 0.575, 0.58, 0.59)


def material_of(row, sets):
    """(F_CL, k_n, gdot) of a study row in the DEM's units (d = rho = eta_f = 1)."""
    kn, _, _, fcl = sets[row["set"]]
    gdot = row["St"] * study.ETA_F
    if row["regime"] == "a":
        fcl = 1.5 * math.pi * study.ETA_F * gdot / row["gdot_over_gdot0"]
    return fcl, kn, gdot


def fit_data(rows, sets):
    """The study rows in model units: force F_CL, length d, mass rho d^3, so that time is
    sqrt(rho d^4/F_CL) and eta_f' = eta_f/sqrt(rho F_CL), k_n' = k_n d/F_CL."""
    out = []
    for r in rows:
        if r["hmax"] != 0.05 or not (r["eta_r"] > 0 and r["P"] > 0):
            continue
        fcl, kn, gdot = material_of(r, sets)
        time = 1.0 / math.sqrt(fcl)
        sigma = r["eta_r"] * study.ETA_F * gdot / fcl
        rel = max(r["eta_r_se"] / r["eta_r"], REL_FLOOR)
        rel_p = max(r["P_se"] / r["P"], REL_FLOOR)
        out.append(dict(regime=r["regime"], phi=r["phi"], gdot_over_gdot0=r["gdot_over_gdot0"],
                        gdot=gdot * time, sigma_xy=sigma, stderr=rel * sigma, P=r["P"] / fcl,
                        P_stderr=rel_p * r["P"] / fcl, eta_f=study.ETA_F / math.sqrt(fcl),
                        k_n=kn / fcl, f=r["f"], eta_r=r["eta_r"], eta_r_se=r["eta_r_se"]))
    return out


def pdf_constants(rows):
    """Median pdf_b, pdf_c of the regime-(a) points that have them, their interquartile
    ranges, the count, and the medians per phi (the report shows how c moves with phi).
    Medians, because a point near its friction onset can fit a negative b."""
    have = [r for r in rows if r["regime"] == "a"
            and all(math.isfinite(r.get(k, math.nan)) for k in ("pdf_b", "pdf_c"))]
    if not have:
        return None
    b, c = (np.array([r[k] for r in have]) for k in ("pdf_b", "pdf_c"))
    iqr = lambda x: float(np.subtract(*np.percentile(x, [75, 25])))    # noqa: E731
    by_phi = {phi: (float(np.median([r["pdf_b"] for r in have if r["phi"] == phi])),
                    float(np.median([r["pdf_c"] for r in have if r["phi"] == phi])))
              for phi in sorted({r["phi"] for r in have})}
    return float(np.median(b)), iqr(b), float(np.median(c)), iqr(c), len(have), by_phi


def write_csv(path, rows, names):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=names, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({k: ("%.10g" % v if isinstance(v, float) else v) for k, v in r.items()})


def run(command):
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit("fit_dem.py: %s failed:\n%s" % (" ".join(command), done.stderr))
    return done


def model_curves(tool, params, data, sets_by_regime):
    """Model eta_r at the DEM's conditions: regime (a) at each rate of a grid with that
    rate's material (St fixed, F_CL varied), (b) and (c) with their set's material."""
    curves = {}
    phis = sorted({d["phi"] for d in data})
    for regime, (fcl_fixed, kn) in sets_by_regime.items():
        pts = [d for d in data if d["regime"] == regime]
        if not pts:
            continue
        lo, hi = min(d["gdot_over_gdot0"] for d in pts), max(d["gdot_over_gdot0"] for d in pts)
        xs = np.logspace(math.log10(lo) - 0.3, math.log10(hi) + 0.3, 31)
        rows = []
        for x in (xs if regime == "a" else [None]):
            fcl = fcl_fixed if x is None else 1.5 * math.pi * study.ETA_F * study.GDOT_A / x
            grid = (["--range", "%.6g:%.6g:%d" % (xs[0], xs[-1], len(xs))] if x is None
                    else ["--range", "%.10g:%.10g:1" % (x, x)])
            rows += plot_model.run_tool(tool, params, [
                "flow", "--control", "rate", "--set", "eta_f=%.10g" % (study.ETA_F / math.sqrt(fcl)),
                "--set", "k_n=%.10g" % (kn / fcl), "--phi", ",".join("%g" % p for p in phis)] + grid)
        curves[regime] = rows
    return curves


def dst_window(tool, params):
    """phi range of the fitted model's S-curves (viscous limit, the file's material): the
    lowest phi whose curve at imposed pressure has an unstable (decreasing) branch, and at
    each phi with one the ratio gdot_max/gdot_min across it and its stress range."""
    phis = np.round(np.arange(0.50, 0.6005, 0.0025), 4)
    rows = plot_model.run_tool(tool, params, ["flow", "--control", "pressure",
                                              "--phi", ",".join("%g" % p for p in phis)])
    onset, depth = None, {}
    for phi in phis:
        mine = [r for r in rows if abs(float(r["phi"]) - phi) < 1e-9]
        unstable = [r for r in mine if r["stable"] == "0"]
        if unstable and onset is None:
            onset = float(phi)
        if unstable:
            rates = [float(r["gdot_over_gdot0"]) for r in unstable]
            sig = [float(r["sigma_xy"]) for r in unstable]
            depth[float(phi)] = (max(rates) / min(rates), min(sig), max(sig))
    return onset, depth


def draw(curves, data, out, sizes):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    titles = {"a": "(a) viscous, St = 0.05 (F_CL varied)", "b": "(b) onset near St ~ 1",
              "c": "(c) onset near St ~ 300"}
    fig, axes = plt.subplots(1, 3, figsize=(13.0, 4.3))
    for ax, regime in zip(axes, "abc"):
        pts = [d for d in data if d["regime"] == regime]
        phis = sorted({d["phi"] for d in pts})
        colours = dict(zip(phis, plt.cm.viridis(np.linspace(0.0, 0.9, max(len(phis), 1)))))
        for phi in phis:
            mine = [r for r in curves.get(regime, []) if abs(float(r["phi"]) - phi) < 1e-9]
            # one line per branch of the S-curve (0 below it, 2 above, 1 the unstable middle)
            for branch in sorted({r["branch"] for r in mine}):
                sel = sorted((r for r in mine if r["branch"] == branch),
                             key=lambda r: float(r["gdot_over_gdot0"]))
                stable = all(r["stable"] == "1" for r in sel)
                ax.plot([float(r["gdot_over_gdot0"]) for r in sel], [float(r["eta_r"]) for r in sel],
                        "-" if stable else ":", color=colours[phi], lw=1.0, alpha=0.8)
            sel = sorted((d for d in pts if d["phi"] == phi), key=lambda d: d["gdot_over_gdot0"])
            ax.errorbar([d["gdot_over_gdot0"] for d in sel], [d["eta_r"] for d in sel],
                        yerr=[d["eta_r_se"] for d in sel], fmt="o", color=colours[phi], mec="k",
                        ms=5, capsize=2, label=r"$\phi = %g$" % phi)
        ax.set(xscale="log", yscale="log", title=titles[regime], xlabel=r"$\dot\gamma/\dot\gamma_0$")
        ax.legend(fontsize=7, loc="upper left")
    axes[0].set_ylabel(r"$\eta_r$")
    fig.suptitle("DEM (points: mean and standard error, %s) and the fitted model at the same "
                 "conditions (lines: stable branches, dotted: unstable)" % sizes, fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--csv", default=os.path.join(REPO, "examples", "flowcurve", "results_fit.csv"))
    ap.add_argument("--tool", default=os.path.join(REPO, "build", "lubeclm-model"))
    ap.add_argument("--outdir", default=HERE)
    ap.add_argument("--free", default=",".join(FREE))
    ap.add_argument("--regimes", default="abc",
                    help="regimes fitted (default abc; e.g. --regimes a --free without alpha_K: "
                         "the viscous constants alone)")
    args = ap.parse_args()
    sets = study.read_sets()
    rows = study.read_csv(args.csv)
    data = [d for d in fit_data(rows, sets) if d["regime"] in args.regimes]
    if len(data) < 10:
        sys.exit(f"fit_dem.py: only {len(data)} usable points in {args.csv}")
    path = lambda name: os.path.join(args.outdir, name)    # noqa: E731
    write_csv(path("dem_fit_data.csv"), data,
              ["phi", "gdot_over_gdot0", "gdot", "sigma_xy", "stderr", "P", "P_stderr",
               "eta_f", "k_n"])
    pdf = pdf_constants(rows)
    fixed = []
    if pdf:
        fixed = ["--set", "pdf_b=%.4f" % pdf[0], "--set", "pdf_c=%.4f" % pdf[2]]
    fitted = path("dem_fit.params.raw")
    done = run([args.tool, "fit", "--params", START] + fixed +
               ["--data", path("dem_fit_data.csv"), "--free", args.free,
                "--params-out", fitted, "--residuals", path("dem_fit_residuals.csv"),
                "--output", path("dem_fit_parameters.csv")])
    print(done.stderr.strip())
    with open(path("dem_fit_parameters.csv")) as f:
        table = list(csv.DictReader(f))
    with open(path("dem_fit_residuals.csv")) as f:
        residuals = list(csv.DictReader(f))
    window = dst_window(args.tool, fitted)
    report(args, rows, data, pdf, table, residuals, done.stderr.strip(), fitted, window)
    curves = model_curves(args.tool, path("dem_fit.params"), data,
                          {reg: (sets[REGIMES[reg]["set"]][3], sets[REGIMES[reg]["set"]][0])
                           for reg in "abc"})
    sizes = ", ".join(sorted({"N = %d, %d packings" % (r["N"], r["seeds"]) for r in rows}))
    draw(curves, data, path("fit_flow_curves.png"), sizes)
    print("wrote " + " ".join(path(n) for n in ("dem_fit.params", "dem_fit_parameters.csv",
                                                   "dem_fit_residuals.csv", "dem_fit_report.md",
                                                   "fit_flow_curves.png")))


def report(args, rows, data, pdf, table, residuals, summary, fitted_raw, window):
    """dem_fit.params (the fitted file with its errors on top) and dem_fit_report.md."""
    out = os.path.join(args.outdir, "dem_fit.params")
    keys = [t["parameter"] for t in table]
    with open(fitted_raw) as f:
        body = f.read()
    os.remove(fitted_raw)
    lines = ["# The constitutive model fitted to our DEM (examples/model/fit_dem.py on",
             "# %s; examples/model/README.md, \"Fit\"). Units: d = rho = F_CL = 1." % os.path.relpath(args.csv, REPO),
             "# " + summary, "# Fitted (standard error from the covariance scaled by the reduced chi^2):"]
    for t in table:
        lines.append("#   %-13s = %.5g +- %.2g" % (t["parameter"], float(t["fitted"]), float(t["std_error"])))
    lines.append("# Correlations: " + ", ".join(
        "%s/%s %.2f" % (a, b, float(t["corr_" + b])) for i, (a, t) in enumerate(zip(keys, table))
        for b in keys[i + 1:] if abs(float(t["corr_" + b])) >= 0.5) + " (|r| >= 0.5 only)")
    if pdf:
        lines.append("# pdf_b, pdf_c: median of the force-PDF fits of the %d regime-(a) points "
                     "(interquartile range %.2g, %.2g)" % (pdf[4], pdf[1], pdf[3]))
    lines.append("# Not constrained by these data, kept from ness_sun_2016.params: every key not "
                 "listed above.")
    with open(out, "w") as f:
        f.write("\n".join(lines) + "\n\n" + body)

    md = ["| constant | fitted | seed / placeholder |", "| --- | --- | --- |"]
    start = {t["parameter"]: float(t["initial"]) for t in table}
    for t in table:
        md.append("| %s | %.4g ± %.2g | %.4g |" % (t["parameter"], float(t["fitted"]),
                                                  float(t["std_error"]), start[t["parameter"]]))
    if pdf:
        md.append("| pdf_b | %.3f (median of %d points, interquartile range %.2f) | 0.75 |"
                  % (pdf[0], pdf[4], pdf[1]))
        md.append("| pdf_c | %.3f (median of %d points, interquartile range %.2f) | 1.5 |"
                  % (pdf[2], pdf[4], pdf[3]))
        md += ["", "Force-PDF constants per phi (median over the regime-(a) points):", "",
               "| phi | " + " | ".join("%g" % phi for phi in pdf[5]) + " |",
               "| --- |" + " --- |" * len(pdf[5]),
               "| pdf_b | " + " | ".join("%.2f" % v[0] for v in pdf[5].values()) + " |",
               "| pdf_c | " + " | ".join("%.2f" % v[1] for v in pdf[5].values()) + " |"]
    md += ["", "| regime | phi | gdot/gdot_0 | eta_r DEM | eta_r model | residual sigma | P DEM | "
           "P model | residual P | f DEM |", "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for d, r in zip(data, residuals):
        model = float(r["sigma_xy_model"]) / (d["eta_f"] * d["gdot"]) if r["sigma_xy_model"] != "nan" else math.nan
        md.append("| %s | %g | %g | %.3g ± %.2g | %.3g | %s | %.3g | %s | %s | %.2f |" % (
            d["regime"], d["phi"], d["gdot_over_gdot0"], d["eta_r"], d["eta_r_se"], model,
            fmt_res(r["residual_sigma"]), d["P"], fmt_num(r["P_model"]), fmt_res(r["residual_P"]),
            d["f"]))
    worst = sorted(zip(data, residuals), key=lambda t: -abs(float(t[1]["residual_sigma"]))
                   if t[1]["residual_sigma"] != "nan" else -1e9)[:5]
    md += ["", "Worst sigma_xy residuals: " + "; ".join(
        "%s phi %g rate %g: %s" % (d["regime"], d["phi"], d["gdot_over_gdot0"], fmt_res(r["residual_sigma"]))
        for d, r in worst)]
    onset, depth = window
    md += ["", "S-curves of the fitted model (viscous limit): from phi = %s; across the unstable "
           "branch gdot/gdot_0 falls by a factor %s." % (
               "%g" % onset if onset is not None else "none below 0.60",
               ", ".join("%.2f at phi %g (sigma_xy d^2/F_CL %.2g-%.2g)" % (d[0], phi, d[1], d[2])
                         for phi, d in depth.items() if phi in PHI_S) or "-")]
    with open(os.path.join(args.outdir, "dem_fit_report.md"), "w") as f:
        f.write("\n".join(md) + "\n")


def fmt_res(v):
    return "unreached" if v == "nan" else "%+.1f" % float(v)


def fmt_num(v):
    return "-" if v == "nan" else "%.3g" % float(v)


if __name__ == "__main__":
    main()
