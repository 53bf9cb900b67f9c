#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
"""Flow curve at imposed stress and at imposed rate (in.stress_control): the points of a
sweep and the analysis of one run. The sweep itself runs through the Snakemake workflow
of this folder (Snakefile; the sweeps in config/*.yaml):

    snakemake -s examples/stress_control/Snakefile -d examples/stress_control \
              --configfile examples/stress_control/config/phi0.56.yaml -j 2

Each run is averaged over the second half of its strain. Columns of the CSV: control,
phi, imposed, seed, sigma_hat, rate_hat (measured; sigma_hat = sigma_xy/P*, rate_hat =
gdot/gdot_0), their standard errors, eta_r and its error, f (frictional fraction of
contacts), Z_frictional, strain (total), and the fluctuations in time over the same
window: rate_cv (standard deviation of gdot over its mean), f_p5 and f_p95 (percentiles of
f) and episodes (frictional episodes per unit strain: rises of f through 1/2). A state that
switches between the frictionless and the frictional branch shows rate_cv ~ 1, f_p5 ~ 0,
f_p95 ~ 1. eta_r = <sigma_xy>/(eta_f <gdot>) over the window. Errors: standard error of the
mean of 5 blocks of the window. Then mean_overlap (its mean over the window) and max_overlap
(the largest line, in d_ij), overlap_flag (1 above 2 %), the kn and dt of the run and
sample_stride (the stride of its time series). A sweep over several packings (config `seeds`)
has one row per run; combine() gives the mean over packings with the standard error of their
spread.
Config keys beyond the points: kn (contact stiffness, default 1e4), dt (default 1e-4),
rate0 (default 0.05), integrate (default nve/sphere/clm; nve/sphere past the squeeze limit is
refused), min_strain (> 0: every run shears this far in real strain, `strain` then caps its
steps), gain, average (the stress controller's k and gamma_a, defaults 20 and 0.0125) and
profile_strain (> 0: slab profiles of velocity and stress, in.stress_control's profile,
a block mean every that strain at rate0; profiles.py) and hard_particle (default true): kn of each point from the stress it is expected to reach (the
imposed sigma_xy = eta_f etar0 rate0 at imposed stress; the flow-curve study's at imposed
rate), kn = max(kn, c sigma_xy d / 0.01) and dt = min(dt, 0.2 sqrt(m/kn))
(../workflow/run_rules.py); false keeps kn and dt for every point (the committed sweeps).

    sweep.py --config config/phi0.56.yaml      # lists the points
    sweep.py --analyse RUNDIR                  # the averages of one finished run
    sweep.py --table runs_scurve_phi0.58       # the finished runs of a sweep, packings combined
"""
import argparse
import collections
import csv
import glob
import json
import math
import os

import sys
try:
    import numpy as np
except ModuleNotFoundError as missing:    # Debian: python3-numpy, python3-scipy, python3-matplotlib
    sys.exit(f"{os.path.basename(sys.argv[0])}: needs the Python module '{missing.name}' "
             "(Debian: apt-get install python3-numpy python3-scipy python3-matplotlib, "
             "or scripts/install-deps.sh)")

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(REPO, "examples", "flowcurve"))
sys.path.insert(0, os.path.join(REPO, "examples", "workflow"))
import run_rules  # noqa: E402
import study  # noqa: E402

COLUMNS = ["control", "phi", "imposed", "seed", "sigma_hat", "sigma_hat_err", "rate_hat", "rate_hat_err",
           "eta_r", "eta_r_err", "f", "Z_frictional", "strain", "rate_cv", "f_p5", "f_p95", "episodes",
           "mean_overlap", "max_overlap", "overlap_flag", "kn", "dt", "sample_stride"]
FLUCTUATIONS = ("rate_cv", "f_p5", "f_p95", "episodes")
ETA_F = 1.0
# in.stress_control's defaults
KN, DT, RATE0, IMPLICIT = 1.0e4, 1.0e-4, 0.05, "nve/sphere/clm"


def expected_eta_r(sigma_hat):
    """A rough guess (frictionless ~30 to frictional ~800 around sigma_hat ~ 1)
    that only sets F_CL so that each run's rate is near rate0 (its cost)."""
    s = sigma_hat ** 2
    return math.exp(math.log(30.0) + math.log(800.0 / 30.0) * s / (1.0 + s))


def points_of(config):
    """The runs of a sweep config: stress points {value, etar0 (default: the rough
    guess), strain (default: the sweep's)} and rate points (a value or {value, strain})."""
    N, phi = int(config["N"]), float(config["phi"])
    seeds = [int(s) for s in config["seeds"]] if "seeds" in config else [int(config["seed"])]
    default_strain = float(config["strain"])
    extra = {k: config[k] for k in ("kn", "min_strain", "dt", "gain", "average", "rate0", "integrate")
             if k in config}
    kn_base, dt_base = float(config.get("kn", KN)), float(config.get("dt", DT))
    rate0, integrate = float(config.get("rate0", RATE0)), str(config.get("integrate", IMPLICIT))
    hard = bool(config.get("hard_particle", True))
    pts = []
    for control in ("stress", "rate"):
        for item, seed in [(i, s) for i in config.get(control) or [] for s in seeds]:
            item = item if isinstance(item, dict) else dict(value=item)
            value = float(item["value"])
            strain = float(item.get("strain", default_strain))
            var = dict(control=control, N=N, phi=phi, strain=strain, seed=seed, **extra)
            if control == "stress":
                etar0 = item.get("etar0")
                guess = float(etar0) if etar0 is not None else expected_eta_r(value)
                var.update(sigma_hat=f"{value:g}", etar0=f"{guess:.6g}")
                sigma = ETA_F * guess * rate0    # the imposed sigma_xy
            else:
                var.update(rate_hat=f"{value:g}")
                # the flow-curve study's regime (a) is this run at gdot 0.05
                sigma = study.expected_stress("a", phi, value) * rate0 / study.GDOT_A
            name = f"{control}_{value:g}" + (f"_seed{seed}" if len(seeds) > 1 else "")
            kn, dt = kn_base, dt_base
            if hard:
                kn = run_rules.hard_particle_kn(sigma, kn_base)
                dt = run_rules.hard_particle_step(dt_base, kn)
            run_rules.refuse_unstable_explicit(name, integrate, dt, ETA_F)
            if kn != kn_base:
                var["kn"] = f"{kn:.6g}"
            if dt != dt_base:
                var["dt"] = f"{dt:.6g}"
            # steps of the run: strain at rate0
            steps = round(strain / (rate0 * dt))
            if "profile_strain" in config:    # slab profiles: a block every strain ~this at rate0
                var["profile"] = 5 * max(1, round(float(config["profile_strain"]) / (rate0 * dt) / 5))
            pts.append(dict(name=name, control=control, value=value, phi=phi, seed=seed,
                            N=N, steps=steps, kn=kn, dt=dt, integrate=integrate, var=var))
    return pts


def lmp_args(p, plugin):
    args = ["-in", os.path.join(HERE, "in.stress_control"), "-log", "log.lammps",
            "-screen", "none", "-var", "plugin", plugin,
            "-var", "packing", os.path.join(REPO, "examples", "shear", "in.packing")]
    for k, v in p["var"].items():
        args += ["-var", k, str(v)]
    return args


def fcl_of(rundir, control):
    """F_CL from the run's log (printed by the input)."""
    with open(os.path.join(rundir, "log.lammps")) as f:
        for line in f:
            if line.startswith(f"{control} control:"):
                return float(line.split("F_CL = ")[1].split(",")[0])
    raise RuntimeError(f"no F_CL in {rundir}/log.lammps")


def control_of(rundir):
    """The control mode of a run, from its time series: in.stress_control writes
    stress_<value>.dat at imposed stress and rate_<value>.dat at imposed rate."""
    found = [c for c in ("stress", "rate") if glob.glob(os.path.join(rundir, f"{c}_*.dat"))]
    if len(found) != 1:
        raise RuntimeError(f"{rundir}: expected one stress_*.dat or rate_*.dat, found "
                           f"{'both' if found else 'neither'}")
    return found[0]


def series_of(rundir, control):
    path, = glob.glob(os.path.join(rundir, f"{control}_*.dat"))
    return path


def analyse(rundir, control):
    """Averages of one run over the second half of its strain (the overlaps NaN for a series
    written before in.stress_control recorded them)."""
    data = np.atleast_2d(np.loadtxt(series_of(rundir, control)))
    strain, gdot, sigma, f, z = data[:, 1], data[:, 2], data[:, 3], data[:, 4], data[:, 5]
    keep = strain >= 0.5 * strain[-1]
    blocks = np.array_split(np.flatnonzero(keep), 5)
    g = np.array([gdot[b].mean() for b in blocks])
    s = np.array([sigma[b].mean() for b in blocks])
    sem = lambda a: a.std(ddof=1) / math.sqrt(len(a))    # noqa: E731
    fcl = fcl_of(rundir, control)
    gdot0 = fcl / (1.5 * math.pi)
    window, rates = f[keep], gdot[keep]
    s_mean, s_err, g_mean, g_err = s.mean(), sem(s), g.mean(), sem(g)
    # eta_r = <sigma_xy> / (eta_f <gdot>), eta_f = 1: a rheometer's viscosity, also of a state
    # that stalls and flows in turn (a mean of ratios would weigh the stalls without bound)
    eta = s_mean / g_mean
    rises = np.count_nonzero((window[1:] > 0.5) & (window[:-1] <= 0.5))
    mean_ov, max_ov = (data[keep, 6].mean(), data[keep, 7].max()) if data.shape[1] >= 8 else (math.nan,) * 2
    return dict(sigma_hat=s_mean / fcl, sigma_hat_err=s_err / fcl,
                rate_hat=g_mean / gdot0, rate_hat_err=g_err / gdot0,
                eta_r=eta, eta_r_err=eta * math.hypot(s_err / s_mean, g_err / g_mean),
                f=window.mean(), Z_frictional=z[keep].mean(),
                strain=strain[-1], rate_cv=rates.std() / rates.mean(),
                f_p5=np.percentile(window, 5), f_p95=np.percentile(window, 95),
                episodes=rises / (strain[-1] - strain[keep][0]),
                mean_overlap=mean_ov, max_overlap=max_ov, overlap_flag=run_rules.overlap_flag(max_ov))


def combine(rows):
    """One row per (control, imposed): the mean over the packings (seeds) and the standard
    error of their spread (the block error of the one run when there is a single seed)."""
    groups = {}
    for r in rows:
        groups.setdefault((r["control"], float(r["imposed"])), []).append(r)
    out = []
    for (control, imposed), items in sorted(groups.items(), key=lambda t: (t[0][0] != "stress", t[0][1])):
        row = dict(control=control, phi=items[0]["phi"], imposed=imposed, seeds=len(items))
        for key in ("sigma_hat", "rate_hat", "eta_r"):
            values = np.array([float(r[key]) for r in items])
            row[key] = values.mean()
            row[key + "_err"] = (values.std(ddof=1) / math.sqrt(len(values)) if len(values) > 1
                                 else float(items[0][key + "_err"]))
        # the fluctuations and overlaps: older CSVs lack them
        present = lambda key: all(r.get(key) not in (None, "") for r in items)    # noqa: E731
        for key in ("f", "Z_frictional", "strain", "mean_overlap") + FLUCTUATIONS:
            if present(key):
                row[key] = float(np.mean([float(r[key]) for r in items]))
        for key in ("max_overlap", "overlap_flag"):
            if present(key):
                row[key] = max(float(r[key]) for r in items)
        for key in ("kn", "dt", "sample_stride"):
            if present(key):
                row[key] = float(items[0][key])
        row["min_strain"] = min(float(r["strain"]) for r in items)
        out.append(row)
    return out


def decreasing_branch(rows, resolved=3.0):
    """The decreasing branch of the flow curve at imposed stress, over combined rows
    (combine()): of all pairs of states a, b with measured sigma_a < sigma_b and gdot_a >
    gdot_b, the one whose fall gdot_a - gdot_b is the most standard errors (the two added in
    quadrature). Returns (errors, a, b, resolved: errors >= resolved), or None when the rate
    never falls as the stress rises."""
    states = sorted((r for r in rows if r["control"] == "stress"), key=lambda r: float(r["sigma_hat"]))
    best = None
    for i, a in enumerate(states):
        for b in states[i + 1:]:
            fall = float(a["rate_hat"]) - float(b["rate_hat"])
            if fall <= 0.0 or float(b["sigma_hat"]) <= float(a["sigma_hat"]):
                continue
            err = math.hypot(float(a["rate_hat_err"]), float(b["rate_hat_err"]))
            errors = fall / err if err > 0.0 else math.inf
            if best is None or errors > best[0]:
                best = (errors, a, b)
    return None if best is None else best + (best[0] >= resolved,)


def verdict(branch):
    """decreasing_branch()'s answer in words: (sentence, short form for a figure title)."""
    if not branch:
        return "no decreasing branch: the rate rises with the stress at every state", "none"
    errors, a, b, resolved = branch
    state = "resolved" if resolved else "not resolved"
    return ("decreasing branch (%s): gdot/gdot_0 %.4g +- %.2g at sigma_xy/P* %.3g -> %.4g +- %.2g "
            "at %.3g, a fall of %.1f standard errors"
            % (state, float(a["rate_hat"]), float(a["rate_hat_err"]), float(a["sigma_hat"]),
               float(b["rate_hat"]), float(b["rate_hat_err"]), float(b["sigma_hat"]), errors),
            "%.1f standard errors (%s)" % (errors, state))


def row_of(point, rundir):
    """The CSV row of one finished run of a point (points_of()): its averages, kn and dt, and
    the sampling stride of its series (NaN where a point or series predates them)."""
    return dict(control=point["control"], phi=point["phi"], imposed=point["value"], seed=point["seed"],
                **{k: v if k == "overlap_flag" else float(v)
                   for k, v in analyse(rundir, point["control"]).items()},
                kn=float(point.get("kn", math.nan)), dt=float(point.get("dt", math.nan)),
                sample_stride=run_rules.sample_stride(series_of(rundir, point["control"])))


def finished_rows(runs):
    """One row per finished run (done.json) of a sweep's run folder, e.g. runs_scurve_phi0.58:
    the CSV rows of a sweep that is still going."""
    rows = []
    for done in sorted(glob.glob(os.path.join(runs, "*", "done.json"))):
        with open(done) as f:
            rows.append(row_of(json.load(f)["point"], os.path.dirname(done)))
    return rows


def markdown_table(rows):
    """The imposed-stress states of combined rows (combine()) as a Markdown table: the means
    over packings with their errors, and the fluctuations in time where the CSV has them."""
    g = lambda x, n=3: f"{float(x):.{n}g}"    # noqa: E731
    head = ["imposed sigma_xy/P*", "packings", "sigma_xy/P*", "gdot/gdot_0", "eta_r", "f", "Z_fr",
            "rate CV", "f (5-95 %)", "episodes per strain", "min strain", "largest overlap / d_ij"]
    lines = ["| " + " | ".join(head) + " |", "|" + " --- |" * len(head)]
    for r in rows:
        if r["control"] != "stress":
            continue
        has = all(k in r for k in FLUCTUATIONS)
        cells = [g(r["imposed"]), str(r["seeds"]), f"{g(r['sigma_hat'])} ± {g(r['sigma_hat_err'], 2)}",
                 f"{float(r['rate_hat']):.4f} ± {g(r['rate_hat_err'], 2)}",
                 f"{float(r['eta_r']):.0f} ± {g(r['eta_r_err'], 2)}", f"{float(r['f']):.2f}",
                 f"{float(r['Z_frictional']):.2f}",
                 f"{r['rate_cv']:.2f}" if has else "",
                 f"{r['f_p5']:.2f}-{r['f_p95']:.2f}" if has else "",
                 f"{r['episodes']:.1f}" if has else "", f"{float(r['min_strain']):.1f}",
                 overlap_cell(r)]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def overlap_cell(row):
    """The largest overlap of a combined row for the table, marked where flagged (blank in a
    CSV without it)."""
    if "max_overlap" not in row or math.isnan(float(row["max_overlap"])):
        return ""
    return f"{float(row['max_overlap']):.3f}" + (" (> 2 %)" if float(row["overlap_flag"]) else "")


def sampling_of_runs(runs):
    """The sampling strides of the series of a sweep's finished runs, in words."""
    counts = collections.Counter()
    for done in sorted(glob.glob(os.path.join(runs, "*", "done.json"))):
        rundir = os.path.dirname(done)
        counts[run_rules.series_sampling(series_of(rundir, control_of(rundir)))] += 1
    return "; ".join(f"{run_rules.describe_sampling(k)}: {n} run(s)" for k, n in counts.items())


def write_csv(rows, path):
    rows = sorted(rows, key=lambda r: (r["control"] != "stress", float(r["imposed"]), int(r["seed"])))
    with open(path, "w", newline="") as out:
        writer = csv.DictWriter(out, fieldnames=COLUMNS)
        writer.writeheader()
        writer.writerows(rows)


def main():
    import yaml
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--config", default=os.path.join(HERE, "config", "phi0.56.yaml"))
    p.add_argument("--analyse", metavar="RUNDIR")
    p.add_argument("--table", metavar="RUNS", help="a sweep's run folder: its finished runs")
    args = p.parse_args()
    if args.table:
        rows = combine(finished_rows(args.table))
        print(markdown_table(rows))
        print(verdict(decreasing_branch(rows))[0])
        print("series:", sampling_of_runs(args.table))
        return
    if args.analyse:
        control = control_of(args.analyse)
        series = series_of(args.analyse, control)
        print(f"series: {run_rules.describe_sampling(run_rules.series_sampling(series))}")
        for k, v in analyse(args.analyse, control).items():
            print(f"{k:14s} {v:.6g}")
        return
    with open(args.config) as f:
        for pt in points_of(yaml.safe_load(f)):
            print(f"{pt['name']:14s} {pt['steps']:8d} steps  " +
                  " ".join(f"{k}={v}" for k, v in pt["var"].items()))


if __name__ == "__main__":
    main()
