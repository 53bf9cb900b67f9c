#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
"""Figures of the Ness & Sun constitutive model, computed by the lubeclm-model tool.

  plot_model.py flow    --tool T --params P --out flow_curves.png [--dem dem.csv]
  plot_model.py inertia --tool T --params P --out onset_vs_inertia.png
  plot_model.py regime  --tool T --params P --out regime_map.png

Only numpy and matplotlib are needed. DEM points (--dem) are read from a CSV with columns
phi, gdot_over_gdot0 and eta_r and drawn over the model lines of the nearest phi colour.
"""
import argparse
import csv
import io
import math
import subprocess
import sys

import os
try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # noqa: E402
    import numpy as np  # noqa: E402
    from matplotlib.colors import ListedColormap  # noqa: E402
    from matplotlib.patches import Patch  # noqa: E402
except ModuleNotFoundError as missing:    # Debian: python3-numpy, python3-scipy, python3-matplotlib
    sys.exit(f"{os.path.basename(sys.argv[0])}: needs the Python module '{missing.name}' "
             "(Debian: apt-get install python3-numpy python3-scipy python3-matplotlib, "
             "or scripts/install-deps.sh)")

FLOW_PHIS = [0.50, 0.53, 0.55, 0.565, 0.575, 0.59]


def run_tool(tool, params, args):
    """Runs lubeclm-model and returns its CSV as a list of dicts."""
    command = [tool] + args[:1] + ["--params", params] + args[1:]
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit("plot_model.py: %s failed:\n%s" % (" ".join(command), done.stderr))
    return list(csv.DictReader(io.StringIO(done.stdout)))


def read_parameters(tool, params):
    done = subprocess.run([tool, "params", "--params", params], capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit("plot_model.py: cannot read %s:\n%s" % (params, done.stderr))
    values = {}
    for line in done.stdout.splitlines():
        line = line.split("#")[0].strip()
        if "=" in line:
            key, value = (s.strip() for s in line.split("=", 1))
            try:
                values[key] = float(value)
            except ValueError:
                values[key] = value
    return values


def branches(rows, phi):
    """(x, eta_r, stable) arrays of each branch of one volume fraction."""
    out = {}
    for r in rows:
        if abs(float(r["phi"]) - phi) > 1e-9:
            continue
        b = out.setdefault(int(r["branch"]), ([], [], r["stable"] == "1"))
        b[0].append(float(r["gdot_over_gdot0"]))
        b[1].append(float(r["eta_r"]))
    return [(np.array(x), np.array(y), s) for x, y, s in out.values()]


def draw_flow_curves(ax, rows, phis, x_of=lambda x: x):
    colours = plt.cm.viridis(np.linspace(0.0, 0.9, len(phis)))
    for phi, colour in zip(phis, colours):
        first = True
        for x, y, stable in branches(rows, phi):
            ax.plot(x_of(x), y, color=colour, ls="-" if stable else "--", lw=1.6,
                    label=r"$\phi = %.3g$" % phi if first else None)
            first = False
    return colours


def read_dem(path):
    with open(path) as f:
        rows = [r for r in csv.DictReader(f)]
    return [(float(r["phi"]), float(r["gdot_over_gdot0"]), float(r["eta_r"])) for r in rows]


def plot_flow(args):
    p = read_parameters(args.tool, args.params)
    rows = run_tool(args.tool, args.params,
                    ["flow", "--phi", ",".join(str(phi) for phi in FLOW_PHIS)])
    fig, ax = plt.subplots(figsize=(6.0, 4.5))
    colours = draw_flow_curves(ax, rows, FLOW_PHIS)
    if args.dem:
        for phi, x, y in read_dem(args.dem):
            nearest = int(np.argmin([abs(phi - q) for q in FLOW_PHIS]))
            ax.plot(x, y, "o", color=colours[nearest], mec="k", ms=5)
    # Constant shear stress sigma_xy = P*: eta_r = P* / (eta_f gdot_0 x).
    x = np.logspace(-3, 2, 50)
    gdot_0 = p["F_CL"] / (1.5 * math.pi * p["eta_f"] * p["d"] ** 2)
    ax.plot(x, p["P_star"] / (p["eta_f"] * gdot_0 * x), "k:", lw=1,
            label=r"$\sigma_{xy} = P^*$")
    ax.set(xscale="log", yscale="log", xlim=(1e-3, 1e2), ylim=(3, 3e4),
           xlabel=r"$\dot\gamma/\dot\gamma_0$", ylabel=r"$\eta_r = \sigma_{xy}/\eta_f\dot\gamma$",
           title="Model flow curves (dashed: unstable branch)")
    ax.legend(fontsize=8, loc="upper left", ncol=2)
    fig.tight_layout()
    fig.savefig(args.out, dpi=args.dpi)


def plot_inertia(args):
    """The seed's Fig. 2: the same onset stress reached at St << 1, ~ 1 and ~ 300."""
    p = read_parameters(args.tool, args.params)
    phis = [0.50, 0.55, 0.575]
    fig, axes = plt.subplots(1, 3, figsize=(11.0, 3.8), sharey=True)
    for ax, st0 in zip(axes, [2e-3, 1.0, 300.0]):
        # St(gdot_0) = rho d^2 gdot_0 / eta_f = rho F_CL / (1.5 pi eta_f^2)
        eta_f = math.sqrt(p["rho"] * p["F_CL"] / (1.5 * math.pi * st0))
        rows = run_tool(args.tool, args.params,
                        ["flow", "--set", "eta_f=%.10g" % eta_f,
                         "--phi", ",".join(str(phi) for phi in phis)])
        to_st = st0  # St = St(gdot_0) * gdot/gdot_0
        draw_flow_curves(ax, rows, phis, x_of=lambda x: to_st * x)
        ax.axvline(st0, color="k", ls=":", lw=1)
        ax.set(xscale="log", yscale="log", xlim=(st0 * 1e-3, st0 * 1e3), ylim=(1, 1e6),
               xlabel="St", title=r"St$(\dot\gamma_0) = %g$, $\eta_f = %.3g$" % (st0, eta_f))
    axes[0].set_ylabel(r"$\eta_r$")
    axes[0].legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    fig.savefig(args.out, dpi=args.dpi)


CATEGORIES = [
    ("viscous frictionless", "#9ecae1"),
    ("viscous frictional", "#3182bd"),
    ("inertial frictionless", "#fdae6b"),
    ("inertial frictional", "#e6550d"),
    ("soft", "#a1d99b"),
    ("quasistatic, shear-jammed", "#bcbddc"),
    ("quasistatic, jammed", "#756bb1"),
    ("several states (S-curve)", "#fb6a4a"),
    ("no state on grid", "#ffffff"),
]


def category(r):
    if int(r["n_solutions"]) == 0:
        return len(CATEGORIES) - 1
    if int(r["n_solutions"]) > 1:
        return 7
    if r["regime"] == "quasistatic":
        return 5 if r["jamming"] == "shear_jammed" else 6
    if r["regime"] == "soft":
        return 4
    base = 0 if r["regime"] == "viscous" else 2
    return base + (1 if r["friction"] == "frictional" else 0)


def plot_regime(args):
    p = read_parameters(args.tool, args.params)
    rows = run_tool(args.tool, args.params,
                    ["regime", "--phi-range", "0.45:0.66:64", "--rate-range", "1e-4:1e7:89"])
    phis = sorted({float(r["phi"]) for r in rows})
    rates = sorted({float(r["gdot_over_gdot0"]) for r in rows})
    grid = np.full((len(rates), len(phis)), len(CATEGORIES) - 1)
    for r in rows:  # one row per state; cells with several states share one category
        i = rates.index(float(r["gdot_over_gdot0"]))
        j = phis.index(float(r["phi"]))
        grid[i, j] = category(r)
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    cmap = ListedColormap([c for _, c in CATEGORIES])
    ax.pcolormesh(edges(phis, False), edges(rates, True), grid, cmap=cmap,
                  vmin=-0.5, vmax=len(CATEGORIES) - 0.5, shading="flat")
    for phi, name in [(p["phi_m"], r"$\phi_m$"), (p["phi_0"], r"$\phi_0$")]:
        ax.axvline(phi, color="k", lw=0.8, ls="--")
        ax.text(phi + 0.002, 2e-4, name, ha="left", va="bottom")
    ax.set(yscale="log", xlabel=r"$\phi$", ylabel=r"$\dot\gamma/\dot\gamma_0$",
           xlim=(phis[0], phis[-1]), ylim=(rates[0], rates[-1]))
    gdot_0 = p["F_CL"] / (1.5 * math.pi * p["eta_f"] * p["d"] ** 2)
    st0 = p["rho"] * p["d"] ** 2 * gdot_0 / p["eta_f"]
    secondary = ax.secondary_yaxis("right", functions=(lambda x: x * st0, lambda s: s / st0))
    secondary.set_ylabel("St")
    used = sorted(set(grid.ravel()))
    ax.legend(handles=[Patch(color=CATEGORIES[k][1], label=CATEGORIES[k][0]) for k in used
                       if k != len(CATEGORIES) - 1],
              fontsize=7, loc="upper left", framealpha=0.9)
    ax.set_title("Regime map at imposed rate")
    fig.tight_layout()
    fig.savefig(args.out, dpi=args.dpi)


def edges(centres, logarithmic):
    c = np.log(centres) if logarithmic else np.array(centres)
    mid = 0.5 * (c[1:] + c[:-1])
    e = np.concatenate([[2 * c[0] - mid[0]], mid, [2 * c[-1] - mid[-1]]])
    return np.exp(e) if logarithmic else e


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("figure", choices=["flow", "inertia", "regime"])
    parser.add_argument("--tool", default="build/lubeclm-model")
    parser.add_argument("--params", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--dem", help="CSV of DEM points: phi, gdot_over_gdot0, eta_r")
    parser.add_argument("--dpi", type=int, default=100)
    args = parser.parse_args()
    {"flow": plot_flow, "inertia": plot_inertia, "regime": plot_regime}[args.figure](args)


if __name__ == "__main__":
    main()
