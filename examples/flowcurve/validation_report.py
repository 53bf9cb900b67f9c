#!/usr/bin/env python3
# lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
# SPDX-License-Identifier: GPL-2.0-only
"""The validation report: doc/validation.rst and its figures, from the CSV of the validation
study (config/validation.yaml, made by `make_study.sh validation`).

For every knob of the study (study.KNOBS) and every state (phi, gdot/gdot_0) it tabulates eta_r
with its fluid and contact parts, Z, f and the largest overlap against the knob's values, the
others at their defaults, and gives a verdict: the change of eta_r (and Z) from the default to
the knob's most resolved value (the smallest step, the stiffest kn, the largest N, h_max, the
smallest h_min, St), in per cent of the default, with its standard error (the two points' errors
combined). The verdict reads "unchanged" where the change is within twice its error.

    validation_report.py --csv results_validation.csv [--provenance FILE]
                         [--rst ../../doc/validation.rst] [--figures figures_validation]
                         [--regimes results_regimes.csv]
                         [--lfdem lfdem_comparison.csv lfdem_reference.csv]

With --regimes, a section on the seed's three regimes with hard particles (regimes_section()).
With --lfdem (lfdem_comparison.csv and LF_DEM's own numbers, lfdem_reference.csv), the matched
comparison with LF_DEM on its packings (lfdem_section()).
"""

import argparse
import csv
import math
import os
import sys

try:
    import matplotlib
    import numpy as np

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # noqa: E402
    import matplotlib.ticker  # noqa: E402
except ModuleNotFoundError as missing:    # Debian: python3-matplotlib
    sys.exit(f"{os.path.basename(sys.argv[0])}: needs the Python module '{missing.name}' "
             "(Debian: apt-get install python3-numpy python3-scipy python3-matplotlib, "
             "or scripts/install-deps.sh)")

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, HERE)
import study  # noqa: E402

# the knob's value at the defaults, its axis label, and which end is the most resolved
LABEL = dict(dt="time step / the point's step", explicit="fix nve/sphere, dt",
             kn="kn / the hard-particle rule's kn", N="N", hmax="h_max / d_ij",
             hmin="h_min / d_ij", St="St")
RESOLVED = dict(dt=min, explicit=min, kn=max, N=max, hmax=max, hmin=min, St=min)
LOG_AXIS = {"dt", "kn", "N", "hmax", "hmin", "St"}
COLUMNS = [("eta_r", "eta_r"), ("eta_fluid", "fluid"), ("eta_contact", "contact"),
           ("Z", "Z"), ("f", "f")]


def z_total(r):
    """Z = Z_fl + Z_fr (contacts per particle), its error from both."""
    return r["Z_fl"] + r["Z_fr"], math.hypot(r["Z_fl_se"], r["Z_fr_se"])


def value_of(r, col):
    if col == "Z":
        return z_total(r)
    return r[col], r[col + "_se"]


def default_value(knob, r):
    """The knob's value at a default point (N: the study's)."""
    return r["N"] if knob == "N" else study.KNOB_DEFAULTS.get(knob, math.nan)


def series(rows, knob, phi, rate):
    """[(value, row)] of one state along one knob, the default point included, sorted."""
    same = [r for r in rows if abs(r["phi"] - phi) < 1e-9 and abs(r["gdot_over_gdot0"] - rate) < 1e-9]
    out = [(r["knob_value"], r) for r in same if r["knob"] == knob]
    if knob != "explicit":
        out += [(default_value(knob, r), r) for r in same if r["knob"] == "default"]
    return sorted(out, key=lambda t: t[0])


def change(a, b, col):
    """(b - a)/a in per cent and its error, a and b rows."""
    (va, ea), (vb, eb) = value_of(a, col), value_of(b, col)
    if not va:
        return math.nan, math.nan
    rel = 100.0 * (vb - va) / va
    err = 100.0 * math.hypot(eb / va, vb * ea / va ** 2)
    return rel, err


def verdict_of(rel, err):
    if math.isnan(rel):
        return "not measured"
    word = "unchanged" if abs(rel) <= 2.0 * err else "changed"
    return f"{rel:+.1f} +- {err:.1f} % ({word})"


def fmt_value(knob, v):
    return f"{int(v)}" if knob == "N" else f"{v:g}"


def fmt_pm(v, e):
    if math.isnan(v):
        return "--"
    digits = max(0, min(4, 1 - int(math.floor(math.log10(e)))) if e > 0 else 3)
    return f"{v:.{digits}f} +- {e:.{digits}f}"


def rst_table(header, rows):
    widths = [max(len(str(x)) for x in col) for col in zip(header, *rows)]
    line = " ".join("=" * w for w in widths)
    fmt_row = lambda r: " ".join(str(x).ljust(w) for x, w in zip(r, widths))    # noqa: E731
    return "\n".join([line, fmt_row(header), line] + [fmt_row(r) for r in rows] + [line])


def knob_section(knob, rows, states, figdir_rel):
    """The rst of one knob: its table, its verdicts and its figure."""
    table, verdicts = [], []
    for phi, rate in states:
        s = series(rows, knob, phi, rate)
        if not s:
            continue
        for v, r in s:
            table.append([f"{phi:g}", f"{rate:g}", fmt_value(knob, v) + (" (default)" if r["knob"] == "default" else ""),
                          f"{int(r['seeds'])}"] + [fmt_pm(*value_of(r, c)) for c, _ in COLUMNS]
                         + [f"{100 * r['max_overlap']:.2f}", f"{r['kn']:.2g}", f"{r['dt']:.2g}"])
        ref = [r for v, r in s if r["knob"] == "default"]
        ref = ref[0] if ref else None
        if knob == "explicit":
            ref = next((r for r in rows if r["knob"] == "default" and abs(r["phi"] - phi) < 1e-9
                        and abs(r["gdot_over_gdot0"] - rate) < 1e-9), None)
        ends = [t for t in s if t[1] is not ref]
        if ref is None or not ends:
            verdicts.append(f"* phi {phi:g}, gdot/gdot_0 {rate:g}: not measured")
            continue
        v_end, end = RESOLVED[knob](ends, key=lambda t: t[0])
        what = "fix nve/sphere/clm -> fix nve/sphere at dt " + fmt_value(knob, v_end) \
            if knob == "explicit" else f"{fmt_value(knob, default_value(knob, ref))} -> {fmt_value(knob, v_end)}"
        packings = f"{int(ref['seeds'])} and {int(end['seeds'])} packings"
        verdicts.append(f"* phi {phi:g}, gdot/gdot_0 {rate:g} ({what}, {packings}): eta_r "
                        f"{verdict_of(*change(ref, end, 'eta_r'))}, Z {verdict_of(*change(ref, end, 'Z'))}")
    header = ["phi", "gdot/gdot_0", knob, "packings", "eta_r", "fluid", "contact", "Z", "f",
              "max overlap %", "kn", "dt"]
    figure = [] if knob == "explicit" else [   # the explicit points are in the dt figure
        f".. image:: {figdir_rel}/validation_{knob}.png",
        f"   :alt: eta_r, Z and the largest overlap against {knob}", ""]
    return "\n".join([f"Knob: {LABEL[knob]}", "-" * len(f"Knob: {LABEL[knob]}"), "",
                      *verdicts, "", rst_table(header, table), "", *figure])


def knob_figure(knob, rows, states, path):
    """eta_r / eta_r(default), Z and the largest overlap against one knob, a line per state; the
    dt figure also marks fix nve/sphere (hollow) at its step / the point's step."""
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.6))
    for n, (phi, rate) in enumerate(states):
        s = series(rows, knob, phi, rate)
        ref = next((r for _, r in s if r["knob"] == "default"), None)
        if ref is None:
            continue
        colour = f"C{n}"
        marks = [(s, "o", "full", f"phi {phi:g}, {rate:g}")]
        if knob == "dt":
            explicit = [(r["dt"] / ref["dt"], r) for _, r in series(rows, "explicit", phi, rate)]
            marks.append((explicit, "s", "none", None))
        for points, marker, fill, label in marks:
            if not points:
                continue
            x = [v for v, _ in points]
            style = dict(marker=marker, fillstyle=fill, color=colour, capsize=3,
                         linestyle="-" if fill == "full" else "none")
            axes[0].errorbar(x, [r["eta_r"] / ref["eta_r"] for _, r in points],
                             yerr=[r["eta_r_se"] / ref["eta_r"] for _, r in points], label=label, **style)
            axes[1].errorbar(x, [z_total(r)[0] for _, r in points],
                             yerr=[z_total(r)[1] for _, r in points], **style)
            style.pop("capsize")
            axes[2].plot(x, [100 * r["max_overlap"] for _, r in points], **style)
    for ax, name in zip(axes, ["$\\eta_r$ / $\\eta_r$(default)", "Z", "largest overlap (% $d_{ij}$)"]):
        ax.set_xlabel(LABEL[knob])
        ax.set_ylabel(name)
        if knob in LOG_AXIS:
            ax.set_xscale("log")
            ax.xaxis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%g"))
            ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    axes[0].legend(fontsize=7, title="phi, $\\dot\\gamma/\\dot\\gamma_0$", title_fontsize=7)
    if knob == "dt":
        axes[0].set_title("hollow squares: fix nve/sphere", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def weighted_slope(x, y, e):
    """The slope of ln y against ln x, weighted by the errors of ln y (e/y), and its error: for
    3 or more points the fit's, scaled by the reduced chi^2 where that is above 1; for 2 the
    two points' errors combined."""
    lx, ly, sl = np.log(x), np.log(y), np.asarray(e) / np.asarray(y)
    if len(lx) == 2:
        run = lx[1] - lx[0]
        return (ly[1] - ly[0]) / run, math.hypot(sl[0], sl[1]) / abs(run)
    p, cov = np.polyfit(lx, ly, 1, w=1.0 / sl, cov="unscaled")
    chi2 = float(np.sum(((ly - np.polyval(p, lx)) / sl) ** 2)) / (len(lx) - 2)
    return p[0], math.sqrt(cov[0, 0] * max(1.0, chi2))


def onset(sel):
    """St where f first crosses 1/2, interpolated in ln St (NaN if it does not)."""
    for a, b in zip(sel, sel[1:]):
        if a["f"] < 0.5 <= b["f"]:
            t = (0.5 - a["f"]) / (b["f"] - a["f"])
            return math.exp(math.log(a["St"]) + t * (math.log(b["St"]) - math.log(a["St"])))
    return math.nan


def regimes_section(csv_path, figure_rel):
    """The seed's three regimes with hard particles (config/regimes.yaml): per regime and phi the
    onset St (f = 1/2), the frictional points (f >= 0.95), the slope d ln eta_r / d ln St over
    them (1 on Bagnold's inertial branch), Z there against regime (a)'s frictional limit, and the
    largest overlap."""
    rows = [r for r in study.read_csv(csv_path) if r.get("knob", "") in ("", None)]
    title = "The three flow-curve regimes with hard particles"
    lines = [title, "-" * len(title), "",
             f"Study ``examples/flowcurve/config/regimes.yaml`` ({len(rows)} rows, "
             f"{core_hours(rows):.1f} core-hours): the seed's Figs. 2a-c with the hard-particle rule. "
             "Onset: the St (regime (a): the gdot/gdot_0) where f crosses 1/2; the slope is "
             "d ln eta_r / d ln St over the points with f >= 0.95 (1 on the frictional inertial "
             "branch, eta_r ~ gdot), weighted by their errors; Z_fr is against regime (a)'s "
             "frictional limit (gdot/gdot_0 = 1) at the same phi.", "",
             f".. image:: {figure_rel}", "   :alt: flow curves of the three regimes with hard particles", ""]
    table = []
    for regime in "abc":
        for phi in sorted({r["phi"] for r in rows if r["regime"] == regime}):
            sel = sorted([r for r in rows if r["regime"] == regime and r["phi"] == phi and r["hmax"] == 0.05],
                         key=lambda r: r["St"] if regime != "a" else r["gdot_over_gdot0"])
            fr = [r for r in sel if r["f"] >= 0.95]
            ref = [r for r in rows if r["regime"] == "a" and r["phi"] == phi and r["gdot_over_gdot0"] == 1.0]
            z_ratio = ""
            if fr and ref and regime != "a":
                z_ratio = f"{fr[-1]['Z_fr']:.2f} / {ref[0]['Z_fr']:.2f}"
            slope = "--"
            if regime != "a" and len(fr) >= 2:
                m, e = weighted_slope([r["St"] for r in fr], [r["eta_r"] for r in fr],
                                      [r["eta_r_se"] for r in fr])
                slope = f"{m:.2f} +- {e:.2f}"
            if regime == "a":
                x_on = onset([dict(r, St=r["gdot_over_gdot0"]) for r in sel])
            else:
                x_on = onset(sel)
            st_range = f"{fr[0]['St']:g}-{fr[-1]['St']:g}" if regime != "a" and fr else "--"
            table.append([regime, f"{phi:g}", "--" if math.isnan(x_on) else f"{x_on:.3g}",
                          f"{len(fr)}", st_range, slope, f"{max(r['f'] for r in sel):.3f}",
                          z_ratio or "--", f"{100 * max(r['max_overlap'] for r in sel):.2f}",
                          f"{int(sel[0]['seeds'])}"])
    header = ["regime", "phi", "onset", "points f >= 0.95", "their St", "slope", "largest f",
              "Z_fr: top St / (a)", "max overlap %", "packings"]
    return "\n".join(lines + [rst_table(header, table), ""])


# (our run of lfdem_comparison.csv, LF_DEM's run of lfdem_reference.csv, what the pair compares)
LFDEM_PAIRS = (
    ("packing1_lfdem_model", "a", "LF_DEM's model in ours (dashpot, gap shift, drag) against LF_DEM"),
    ("packing2_lfdem_model", "a2", "the same, second packing"),
    ("packing1_held_shift_drag", "d", "lubrication held at contact, gap shift and drag in both"),
    ("packing1_default_drag", "d", "the same without our gap shift"),
    ("packing1_lfdem_no_drag", "e", "LF_DEM's model without its drag in both (LF_DEM sd_coeff 1e-3)"),
    ("packing1_default", "a", "our default model against LF_DEM's default"),
    ("packing2_default", "a2", "the same, second packing"),
)


def lfdem_section(comparison_csv, reference_csv):
    """Our runs on LF_DEM's packings against LF_DEM's own (eta_r with the solvent's 1, as LF_DEM
    reports it), the differences in per cent with their combined error, and the goal's verdict:
    eta_r within 3 % or within twice the combined error, and Z within 5 %."""
    with open(comparison_csv) as f:
        ours = {r["name"]: r for r in csv.DictReader(f)}
    with open(reference_csv) as f:
        theirs = {r["run"]: r for r in csv.DictReader(f)}
    title = "LF_DEM matched on its own packings"
    lines = [title, "-" * len(title), "",
             "Frictionless, phi 0.55, N 1000 (500 + 500 spheres of radii 1 and 1.4 in LF_DEM's units), "
             "h_max 0.05, strain 2 averaged over 0.5-2; LF_DEM a44ac42e run in a scratch folder "
             "(``examples/flowcurve/lfdem_reference.csv``), ours by ``lfdem_comparison.py --packings`` "
             "on the same packings (``lfdem_packing.py``). eta_r includes the solvent's 1 in both. The "
             "goal: eta_r within 3 % (or within twice the combined error) and Z within 5 %.", ""]
    rows = []
    for run, ref, what in LFDEM_PAIRS:
        if run not in ours or ref not in theirs:
            continue
        o, t = ours[run], theirs[ref]
        eta_o, err_o = float(o["eta_r"]) + 1.0, float(o["eta_r_se"])
        eta_t, err_t = float(t["eta_r"]), float(t["eta_r_err"])
        z_o, z_t = float(o["Z"]), float(t["Z"])
        d_eta = 100.0 * (eta_o / eta_t - 1.0)
        e_eta = 100.0 * math.hypot(err_o, eta_o / eta_t * err_t) / eta_t
        d_z = 100.0 * (z_o / z_t - 1.0)
        met = (abs(d_eta) <= 3.0 or abs(d_eta) <= 2.0 * e_eta) and abs(d_z) <= 5.0
        rows.append([what, run, ref, fmt_pm(eta_o, err_o), fmt_pm(eta_t, err_t),
                     f"{d_eta:+.1f} +- {e_eta:.1f}", f"{z_o:.3f}", f"{z_t:.3f}", f"{d_z:+.1f}",
                     "met" if met else "not met"])
    lines += [rst_table(["compares", "ours", "LF_DEM", "eta_r ours", "eta_r LF_DEM", "eta_r %",
                         "Z ours", "Z LF_DEM", "Z %", "goal"], rows), ""]
    return "\n".join(lines)


def core_hours(rows):
    return sum(r["core_hours_per_strain"] * r["strain"] * r["seeds"] for r in rows)


def report(csv_path, figdir, rst_path, provenance=None, regimes=None, lfdem=None):
    rows = study.read_csv(csv_path)
    rows = [r for r in rows if r.get("knob", "") not in ("", None)]
    states = sorted({(r["phi"], r["gdot_over_gdot0"]) for r in rows})
    os.makedirs(figdir, exist_ok=True)
    figdir_rel = os.path.relpath(figdir, os.path.dirname(os.path.abspath(rst_path)))
    knobs = [k for k in study.KNOBS if any(r["knob"] == k for r in rows)]
    for k in knobs:
        if k != "explicit":
            knob_figure(k, rows, states, os.path.join(figdir, f"validation_{k}.png"))
    defaults = [r for r in rows if r["knob"] == "default"]
    d = defaults[0] if defaults else rows[0]
    seeds = sorted({int(r["seeds"]) for r in defaults}) or [0]
    name = os.path.basename(csv_path)[len("results_"):-len(".csv")]
    title = "Validation: convergence in every knob"
    lines = [".. Made by examples/flowcurve/make_study.sh validation (validation_report.py): do not edit.", "",
             title, "=" * len(title), "",
             f"Study: ``examples/flowcurve/config/{name}.yaml``, {len(rows)} rows, "
             f"{core_hours(rows):.1f} core-hours in the points" +
             (f" (provenance: ``{os.path.relpath(provenance, REPO)}``)." if provenance else "."), "",
             "Regime (a) (set ``viscous``: F_CL varied at St 0.05) with hard particles (the "
             f"hard-particle rule's kn and step), fix nve/sphere/clm, N {int(d['N'])}, strain "
             f"{d['strain']:g} averaged over {d['discard']:g}-{d['strain']:g} at an odd stride, "
             f"{'/'.join(str(x) for x in seeds)} packings at the defaults (errors: the spread over "
             "the packings / sqrt(n) for 3 or more, else the block errors). Each knob is varied "
             "alone; its verdict is the change from the default to the knob's most resolved value, "
             "in per cent of the default, and reads unchanged where it is within twice its error.",
             ""]
    for k in knobs:
        lines.append(knob_section(k, rows, states, figdir_rel))
    if regimes:
        figure = os.path.join(os.path.dirname(os.path.abspath(regimes)), "figures_regimes", "flow_curves.png")
        lines.append(regimes_section(regimes, os.path.relpath(figure, os.path.dirname(os.path.abspath(rst_path)))))
    if lfdem:
        lines.append(lfdem_section(*lfdem))
    with open(rst_path, "w") as f:
        f.write("\n".join(lines))


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--csv", default=os.path.join(HERE, "results_validation.csv"))
    ap.add_argument("--provenance", help="the study's provenance file, named in the header")
    ap.add_argument("--rst", default=os.path.join(REPO, "doc", "validation.rst"))
    ap.add_argument("--figures", default=os.path.join(HERE, "figures_validation"))
    ap.add_argument("--regimes", help="the regimes study's CSV (config/regimes.yaml): its section")
    ap.add_argument("--lfdem", nargs=2, metavar=("COMPARISON_CSV", "REFERENCE_CSV"),
                    help="lfdem_comparison.csv and lfdem_reference.csv: the LF_DEM section")
    args = ap.parse_args()
    report(args.csv, args.figures, args.rst, args.provenance, args.regimes, args.lfdem)


if __name__ == "__main__":
    main()
