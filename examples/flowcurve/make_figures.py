#!/usr/bin/env python3
# lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
# SPDX-License-Identifier: GPL-2.0-only
"""Figures of the flow-curve study (the seed's figures, reduced size), from the CSV of
the workflow (Snakefile), with constitutive-model lines from lubeclm-model when it is built.

    make_figures.py [--csv results_reduced.csv] [--runs runs_reduced] [--tool ../../build/lubeclm-model]
                    [--outdir .] [--only FIGURE]

Writes here:
  flow_curves.png           eta_r vs gdot/gdot_0 (a) and vs St (b, c), model lines
  viscosity_vs_phi.png      eta_r and its fluid and contact parts vs phi, both limits
  contact_normal_tangential.png   contact normal and tangential viscosities vs phi
  microstructure_vs_rate.png      Z, |A_12|, D_x, xi vs gdot/gdot_0 (regime a)
  microstructure_vs_phi.png       the same vs phi at gdot/gdot_0 = 0.01 and 1
  strain_dependence.png     contact part of eta_r vs strain at phi = 0.55, both limits,
                            h_max 0.05 and 0.5
                            (needs the run folders)
  ../constraint2d/stress_vs_time.png   the 2D-constraint run (needs its run folder)

A cross marks every point whose largest overlap is above 2 % of d_ij (CSV column
max_overlap): the hard-particle limit is not held there (README.md, "Hard particles").
"""

import argparse
import math
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # noqa: E402
    import numpy as np  # noqa: E402
except ModuleNotFoundError as missing:    # Debian: python3-numpy, python3-scipy, python3-matplotlib
    sys.exit(f"{os.path.basename(sys.argv[0])}: needs the Python module '{missing.name}' "
             "(Debian: apt-get install python3-numpy python3-scipy python3-matplotlib, "
             "or scripts/install-deps.sh)")

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(REPO, "examples", "model"))
sys.path.insert(0, os.path.join(REPO, "examples", "workflow"))
import plot_model  # noqa: E402
import run_rules  # noqa: E402
import study  # noqa: E402
from model_params import PLACEHOLDERS as MODEL_PARAMS, figure_params  # noqa: E402

ST0 = {"a": 0.05, "b": 10.0, "c": 1e7}     # St(gdot_0) of each set (potentials file)
TITLE = {"a": "(a) viscous: St = 0.05, F$_{CL}$ varied",
         "b": "(b) onset near St = 1: St($\\dot\\gamma_0$) = 10",
         "c": "(c) onset near St = 300: St($\\dot\\gamma_0$) = 10$^7$"}


def select(rows, **kw):
    out = [r for r in rows if all(abs(r[k] - v) < 1e-9 if isinstance(v, float) else r[k] == v
                                  for k, v in kw.items())]
    return sorted(out, key=lambda r: (r["phi"], r["gdot_over_gdot0"]))


def error_bars(errors):
    """errorbar's yerr: None where no error is finite (matplotlib fails on all-NaN ones)."""
    return errors if np.isfinite(errors).any() else None


def mark_flagged(ax, rows, x_of, y_of):
    """Cross the points whose largest overlap is above 2 % d_ij, with one legend entry."""
    pts = [r for r in rows if run_rules.overlap_flag(r["max_overlap"])]
    if not pts:
        return
    labelled = run_rules.FLAG_LABEL in ax.get_legend_handles_labels()[1]
    ax.plot([x_of(r) for r in pts], [y_of(r) for r in pts], "x", color="k", ms=8, mew=1.3,
            zorder=5, label=None if labelled else run_rules.FLAG_LABEL)


def colours_of(phis):
    return dict(zip(phis, plt.cm.viridis(np.linspace(0.0, 0.9, len(phis)))))


def model_rows(tool, phis, st0, params=MODEL_PARAMS):
    if not phis or not tool or not os.path.exists(tool):
        return None
    p = plot_model.read_parameters(tool, params)
    eta_f = math.sqrt(p["rho"] * p["F_CL"] / (1.5 * math.pi * st0))
    return plot_model.run_tool(tool, params, ["flow", "--set", "eta_f=%.10g" % eta_f,
                                                    "--phi", ",".join("%g" % q for q in phis)])


def flow_curves(rows, tool, out, params=MODEL_PARAMS):
    fig, axes = plt.subplots(1, 3, figsize=(13.0, 4.2))
    for ax, regime in zip(axes, "abc"):
        pts = select(rows, regime=regime, hmax=0.05)
        phis = sorted({r["phi"] for r in pts})
        col = colours_of(phis)
        st0 = ST0[regime]
        x_of = (lambda r: r["gdot_over_gdot0"]) if regime == "a" else (lambda r: r["St"])
        model = model_rows(tool, phis, st0, params)
        if model:
            for phi in phis:
                for x, y, stable in plot_model.branches(model, phi):
                    xx = x if regime == "a" else st0 * x
                    ax.plot(xx, y, color=col[phi], ls="-" if stable else "--", lw=1.0, alpha=0.7)
        for phi in phis:
            sel = [r for r in pts if r["phi"] == phi]
            ax.errorbar([x_of(r) for r in sel], [r["eta_r"] for r in sel],
                        yerr=error_bars([r["eta_r_se"] for r in sel]), fmt="o-", color=col[phi], mec="k",
                        ms=5, capsize=2, label=r"$\phi = %g$" % phi)
        mark_flagged(ax, pts, x_of, lambda r: r["eta_r"])
        xs = [x_of(r) for r in pts] or [1.0]
        ys = [r["eta_r"] for r in pts] or [1.0]
        ax.set_xlim(min(xs) / 10, max(xs) * 10)
        ax.set_ylim(min(ys) / 5, max(ys) * 10)
        if regime == "a":
            ax.set_xlabel(r"$\dot\gamma/\dot\gamma_0$")
        else:
            ax.axvline(st0, color="k", ls=":", lw=1)
            ax.set_xlabel(r"St $= \rho d^2\dot\gamma/\eta_f$  (dotted: $\dot\gamma_0$)")
        ax.set(xscale="log", yscale="log", title=TITLE[regime])
        ax.legend(fontsize=8, loc="upper left")
    axes[0].set_ylabel(r"$\eta_r = \sigma_{xy}/\eta_f\dot\gamma$")
    fitted = os.path.abspath(params) != os.path.abspath(MODEL_PARAMS)
    fig.suptitle("DEM (points, standard errors) and constitutive model (lines, %s; dashed: "
                 "unstable branch)" % ("fitted constants, " + os.path.basename(params) if fitted
                                       else "placeholder constants"), fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


LIMITS = [(0.01, "s", "frictionless, $\\dot\\gamma/\\dot\\gamma_0 = 0.01$"),
          (1.0, "o", "frictional, $\\dot\\gamma/\\dot\\gamma_0 = 1$")]


def versus_phi(ax, rows, key, colour, label, absval=False, marker_override=None):
    for rate, marker, name in LIMITS:
        sel = select(rows, regime="a", hmax=0.05, gdot_over_gdot0=rate)
        y = np.array([r[key] for r in sel])
        ax.errorbar([r["phi"] for r in sel], np.abs(y) if absval else y,
                    yerr=error_bars([r[key + "_se"] for r in sel]), fmt=(marker_override or marker) + "-",
                    color=colour, mfc=colour if rate == 1.0 else "white", capsize=2,
                    label=f"{label}, {name}")
        mark_flagged(ax, sel, lambda r: r["phi"], lambda r: abs(r[key]) if absval else r[key])


def divergence(rows, rate):
    """phi_c of eta_r = A (phi_c - phi)^-2 fitted (eta_r^-1/2 linear in phi, weighted by the
    errors) to the points of one limit that are in that state: frictionless (f < 0.1) at
    rate 0.01, frictional and flowing (f > 0.9, phi < 0.59) at rate 1. (phi_c, A, phis)."""
    sel = [r for r in select(rows, regime="a", hmax=0.05, gdot_over_gdot0=rate)
           if (r["f"] < 0.1 if rate < 0.1 else (r["f"] > 0.9 and r["phi"] < 0.585))]
    if len(sel) < 3:
        return None
    phi = np.array([r["phi"] for r in sel])
    y = np.array([r["eta_r"] for r in sel]) ** -0.5
    w = 1.0 / (0.5 * y * np.array([r["eta_r_se"] for r in sel]) / np.array([r["eta_r"] for r in sel]))
    slope, intercept = np.polyfit(phi, y, 1, w=w)
    return -intercept / slope, slope ** -2, phi


def viscosity_vs_phi(rows, out):
    fig, ax = plt.subplots(figsize=(6.0, 4.5))
    for key, colour, label in [("eta_r", "k", "total"), ("eta_contact", "C3", "contact"),
                               ("eta_fluid", "C0", "fluid")]:
        versus_phi(ax, rows, key, colour, label)
    for rate, name in [(0.01, "frictionless"), (1.0, "frictional")]:
        fit = divergence(rows, rate)
        if fit:
            phi_c, amp, phis = fit
            x = np.linspace(phis.min(), min(phi_c - 0.003, 0.595), 50)
            ax.plot(x, amp / (phi_c - x) ** 2, ":", color="0.4", lw=1)
            ax.annotate(r"%s: $\phi_c = %.3f$" % (name, phi_c), (x[-1], amp / (phi_c - x[-1]) ** 2),
                        fontsize=7, color="0.3", ha="right", va="bottom")
            print(f"{name} branch: eta_r = {amp:.3g} (phi_c - phi)^-2, phi_c = {phi_c:.4f} "
                  f"(fitted to phi = {', '.join('%g' % q for q in phis)})")
    ax.set_ylim(bottom=0.5)
    finish(fig, ax, out, 7, yscale="log", xlabel=r"$\phi$", ylabel=r"viscosity / $\eta_f$",
           title="Viscosity contributions (regime a); open: frictionless")


def normal_tangential(rows, out):
    fig, ax = plt.subplots(figsize=(6.0, 4.5))
    for key, colour, label in [("eta_cn", "C3", "contact normal"),
                               ("eta_ct", "C2", "contact tangential")]:
        versus_phi(ax, rows, key, colour, label)
    ax.set_ylim(bottom=1e-2)
    finish(fig, ax, out, 7, yscale="log", xlabel=r"$\phi$",
           ylabel=r"contact viscosity / $\eta_f$",
           title="Normal and tangential contact stress (regime a)")


MICRO = [("Z", r"$Z$"), ("A12", r"$|A_{12}|$"), ("D_x", r"$D_x$ ($d^2$ per strain)"),
         ("xi", r"$\xi$ ($d$)")]


def micro_panel(ax, rows, key, x_key, groups):
    for g, colour, style in groups:
        sel = [r for r in rows if g(r)]
        sel.sort(key=lambda r: r[x_key])
        x = [r[x_key] for r in sel]
        if key in ("Z", "A12"):
            for sub, marker, name in [("_fl", "s", "frictionless"), ("_fr", "o", "frictional")]:
                y = np.array([r[key + sub] for r in sel])
                keep = np.array([r["Z" + sub] for r in sel]) > 0.05 if key == "A12" else \
                    np.ones(len(sel), bool)
                ax.errorbar(np.array(x)[keep], np.abs(y)[keep],
                            yerr=error_bars(np.array([r[key + sub + "_se"] for r in sel])[keep]),
                            fmt=marker + style, color=colour, capsize=2, ms=4,
                            label=f"{g.__doc__}, {name}")
                mark_flagged(ax, [r for r, k in zip(sel, keep) if k], lambda r: r[x_key],
                             lambda r: abs(r[key + sub]))
        else:
            ax.errorbar(x, [r[key] for r in sel], yerr=error_bars([r[key + "_se"] for r in sel]),
                        fmt="o" + style, color=colour, capsize=2, ms=4, label=g.__doc__)
            mark_flagged(ax, sel, lambda r: r[x_key], lambda r: r[key])


def labelled(text, fn):
    fn.__doc__ = text
    return fn


def micro_figure(rows, groups, x_key, xlabel, title, out):
    """Z, |A_12|, D_x and xi against x_key, one line per group."""
    fig, axes = plt.subplots(1, 4, figsize=(15.0, 3.8))
    for ax, (key, label) in zip(axes, MICRO):
        micro_panel(ax, rows, key, x_key, groups)
        ax.set(xscale="log" if x_key == "gdot_over_gdot0" else "linear", xlabel=xlabel,
               ylabel=label)
    axes[0].legend(fontsize=6)
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def microstructure(rows, out_rate, out_phi):
    pts = select(rows, regime="a", hmax=0.05)
    phis = sorted({r["phi"] for r in pts if r["gdot_over_gdot0"] == 0.03})
    col = colours_of(phis)
    groups = [(labelled(r"$\phi=%g$" % phi, lambda r, phi=phi: r["phi"] == phi), col[phi], "-")
              for phi in phis]
    micro_figure(pts, groups, "gdot_over_gdot0", r"$\dot\gamma/\dot\gamma_0$",
                 "Microstructure across the frictional transition (regime a; squares: "
                 "frictionless contacts, circles: frictional)", out_rate)
    groups = [(labelled("rate 0.01", lambda r: r["gdot_over_gdot0"] == 0.01), "C0", "--"),
              (labelled("rate 1", lambda r: r["gdot_over_gdot0"] == 1.0), "C3", "-")]
    micro_figure([r for r in pts if r["gdot_over_gdot0"] in (0.01, 1.0)], groups, "phi",
                 r"$\phi$", "Microstructure vs volume fraction in the frictionless (0.01) and "
                 "frictional (1) limits (regime a)", out_phi)


def finish(fig, ax, out, legend_size=8, **settings):
    ax.set(**settings)
    ax.legend(fontsize=legend_size)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def series(path):
    return np.atleast_2d(np.loadtxt(path, comments="#"))


def strain_dependence(runs, out):
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    found = False
    for rate, colour in [(0.01, "C0"), (1.0, "C3")]:
        for hmax, style in [(0.05, "-"), (0.5, "--")]:
            name = f"a_phi0.55_rate{rate:g}" + (f"_hmax{hmax:g}" if hmax != 0.05 else "") + "_seed1"
            path = os.path.join(runs, name, "shear_point.dat")
            if not os.path.exists(path):
                continue
            found = True
            d = series(path)
            print(f"{path}: {run_rules.describe_sampling(run_rules.series_sampling(path))}")
            # the contact part: the total's fluid part swings through zero sample to sample
            ax.plot(d[:, 1], d[:, 4], style, color=colour, lw=1,
                    label=r"$\dot\gamma/\dot\gamma_0 = %g$, $h_{max} = %g\,d_{ij}$" % (rate, hmax))
    if not found:
        plt.close(fig)
        return False
    finish(fig, ax, out, yscale="log", xlabel=r"strain $\dot\gamma t$",
           ylabel=r"contact part of $\eta_r$ (samples of strain 0.01)",
           title=r"Start-up from a fresh packing, $\phi = 0.55$")
    return True


def constraint2d(runs, out):
    found = [(name, title) for name, title in
             [("constraint2d", r"friction above $F_{CL}$ ($\mu = 1$)"),
              ("constraint2d_mu0", r"frictionless contacts ($\mu = 0$)")]
             if os.path.exists(os.path.join(runs, name, f"shear_{name}.dat"))]
    if not found:
        return False
    fig, axes = plt.subplots(1, len(found), figsize=(6.5 * len(found), 4.5), squeeze=False)
    for ax, (name, title) in zip(axes[0], found):
        path = os.path.join(runs, name, f"shear_{name}.dat")
        d = series(path)
        print(f"{path}: {run_rules.describe_sampling(run_rules.series_sampling(path))}")
        for col, colour, label in [(2, "k", "total"), (4, "C3", "contact"), (3, "C0", "fluid")]:
            ax.plot(d[:, 1], d[:, col], color=colour, lw=1, label=label)
        ax.axvspan(1.0, 2.0, color="0.85", label="z velocity and force zeroed")
        ax.set_yscale("symlog", linthresh=10.0)    # the baseline ~20 and the peak ~1e4 both show
        ax.set(xlabel=r"strain $\dot\gamma t$", ylabel=r"viscosity / $\eta_f$",
               title=r"2D constraint, $\phi = 0.55$, $\dot\gamma/\dot\gamma_0 = 0.01$: " + title)
        ax.title.set_fontsize(9)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return True


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--csv", default=os.path.join(HERE, "results_reduced.csv"))
    ap.add_argument("--runs", default=os.path.join(HERE, "runs_reduced"))
    ap.add_argument("--tool", default=os.path.join(REPO, "build", "lubeclm-model"))
    ap.add_argument("--outdir", default=HERE, help="folder of the PNGs (default: here)")
    ap.add_argument("--params", default=figure_params(),
                    help="constants of the model lines (default: ../model/dem_fit.params, the "
                         "fit to our DEM; ../model/ness_sun_2016.params before there is one)")
    ap.add_argument("--constraint2d-png",
                    default=os.path.join(HERE, "..", "constraint2d", "stress_vs_time.png"))
    ap.add_argument("--only", choices=FIGURES,
                    help="draw this figure only (the workflow's rule per figure)")
    args = ap.parse_args()
    want = lambda name: args.only in (None, name)    # noqa: E731
    out = lambda name: os.path.join(args.outdir, name)    # noqa: E731
    os.makedirs(args.outdir, exist_ok=True)
    rows = study.read_csv(args.csv)
    written = []
    for name, fn in [("flow_curves.png", lambda o: flow_curves(rows, args.tool, o, args.params)),
                     ("viscosity_vs_phi.png", lambda o: viscosity_vs_phi(rows, o)),
                     ("contact_normal_tangential.png", lambda o: normal_tangential(rows, o))]:
        if want(name[:-4]):
            fn(out(name))
            written.append(name)
    if want("microstructure"):
        microstructure(rows, out("microstructure_vs_rate.png"), out("microstructure_vs_phi.png"))
        written += ["microstructure_vs_rate.png", "microstructure_vs_phi.png"]
    if want("strain_dependence") and strain_dependence(args.runs, out("strain_dependence.png")):
        written.append("strain_dependence.png")
    if want("constraint2d") and constraint2d(args.runs, args.constraint2d_png):
        written.append(args.constraint2d_png)
    if args.only and not written:
        sys.exit(f"make_figures.py: no data for {args.only} in {args.runs}")
    print("wrote " + " ".join(written))


FIGURES = ["flow_curves", "viscosity_vs_phi", "contact_normal_tangential", "microstructure",
           "strain_dependence", "constraint2d"]


if __name__ == "__main__":
    main()
