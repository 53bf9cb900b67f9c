#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
"""The points of the flow-curve study and their summary: what only this project knows.
The sweep itself (which point runs where, resume, Slurm) is the Snakemake workflow of
this folder (Snakefile; the study sizes in config/ci.yaml, reduced.yaml, full.yaml).

Points: phi x gdot/gdot_0 x seed in the seed's three regimes, plus the h_max
sensitivity points and the 2D-constraint runs. Each is `lmp -in in.flowcurve` (or
../constraint2d/in.constraint2d) in RUNS/<point>/. The CSV has one row per
(regime, phi, rate, hmax), the seeds of a point combined:

    regime set phi gdot_over_gdot0 St hmax N seeds strain discard
    eta_r eta_fluid eta_contact eta_cn eta_ct P Z_fl Z_fr f A12_fl A12_fr spin eta_asym
    mean_overlap D_x xi (each with a _se column), max_overlap, overlap_flag, kn, dt,
    sample_stride, core_hours_per_strain

Standard errors: over seeds (spread / sqrt(n)) when there are 3 or more, else the
block-averaging errors combined. max_overlap is the largest over the seeds (in d_ij) and
overlap_flag 1 where it is above 2 %; kn and dt are those of the runs, sample_stride the
stride of their time series (summarize.py).

Hard particles (config hard_particle, default true): kn of each flow point from the shear
stress it is expected to reach (expected_stress(): the committed studies made with the sets'
kn, STRESS_TABLES), kn = max(the set's kn, c sigma_xy d / 0.01) with kt = 2/7 kn, and
dt = min(the regime's dt, 0.2 sqrt(m/kn)) (../workflow/run_rules.py). hard_particle: false
runs every point at its set's kn and the regime's dt (results_fit.csv, results_reduced.csv).
A point integrated explicitly (config integrate: nve/sphere) past the squeeze limit is refused.

    study.py --config config/reduced.yaml [--speed 3]    # list the points and their cost
"""

import argparse
import csv
import functools
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(REPO, "examples", "workflow"))
import run_rules  # noqa: E402
import summarize  # noqa: E402

PARAMS = os.path.join(REPO, "potentials", "ness_sun_2016.clm")
ETA_F = 1.0      # pair_style lubricate/clm 1.0 in the inputs; d = rho = 1
GDOT_A = 0.05    # regime (a): St fixed, F_CL varied
DT_C2D = 2e-5    # ../constraint2d/in.constraint2d: explicit (fix setforce), at the resolved step

# the three regimes of the seed: the set of PARAMS and its timestep (the swept rates are
# in the study's config: rates: {a: [...], b: [...], c: [...]})
# (a) at 2e-4: fix nve/sphere/clm takes the lubrication implicitly and the contact spring
# (kn 1e5) allows it (bench/timestep_scan.py: the frictionless limit as explicit 1e-5-5e-5,
# the frictional one within its errors; README, "Timestep")
REGIMES = {
    "a": dict(set="viscous", dt=2e-4),        # gdot/gdot_0 0.01-1 through F_CL, St 0.05
    "b": dict(set="onset_st1", dt=1e-4),      # St 0.1-10
    "c": dict(set="onset_st300", dt=3e-7),    # St 30-1000
}
IMPLICIT = "nve/sphere/clm"    # in.flowcurve's integrator
INERTIAL = ("b", "c")          # the regimes whose frictional branch is inertial (eta_r ~ gdot)

# the stresses the hard-particle rule expects: the committed studies made with the sets' kn
# (hard_particle: false), the fit study first where both have a point
STRESS_TABLES = (os.path.join(HERE, "results_fit.csv"), os.path.join(HERE, "results_reduced.csv"))

COLUMNS = summarize.SERIES[:-1] + ["D_x", "xi"]


def study_of(config):
    """The study settings of a workflow config (YAML), numbers made float/int."""
    fl = lambda xs: [float(x) for x in xs]    # noqa: E731 (YAML reads 3e-6 as a string)
    c2d = config.get("constraint2d") or {}
    return dict(name=str(config["study"]), N=int(config["N"]), strain=float(config["strain"]),
                discard=float(config["discard"]), seeds=[int(s) for s in config["seeds"]],
                rates={k: fl(config["rates"].get(k, [])) for k in REGIMES},
                phis={k: fl(config["phis"].get(k, [])) for k in REGIMES},
                limit_phis=fl(config.get("limit_phis", [])), hmax=fl(config.get("hmax", [])),
                force_pdf=bool(config.get("force_pdf", False)),
                hard_particle=bool(config.get("hard_particle", True)),
                integrate=str(config.get("integrate", IMPLICIT)),
                only=list(config.get("only", ["a", "b", "c", "hmax", "constraint2d"])),
                validation=validation_of(config.get("validation") or {}),
                constraint2d=dict(t1=float(c2d.get("t1", 1.0)), t2=float(c2d.get("t2", 2.0)),
                                  strain=float(c2d.get("strain", 3.0)),
                                  nout=int(c2d.get("nout", 5000))))


# The knobs of the validation study (config validation:, doc/validation.rst): each is varied
# alone around the defaults of regime (a), the default value first. dt and kn are factors of
# the point's own (the hard-particle rule's) step and stiffness; explicit is fix nve/sphere at
# the step given (below its squeeze limit 5.5e-5, or refused), the smaller of it and the point's.
KNOBS = ("dt", "explicit", "kn", "N", "hmax", "hmin", "St")
KNOB_DEFAULTS = dict(dt=1.0, kn=1.0, hmax=0.05, hmin=0.001, St=GDOT_A)    # N: the study's


def validation_of(v):
    """The validation block of a config: phis, rates (gdot/gdot_0) and the values of each knob
    beyond its default; N above one_seed_above runs the first seed only."""
    fl = lambda xs: [float(x) for x in xs]    # noqa: E731 (YAML reads 1e-4 as a string)
    return dict(phis=[float(x) for x in v.get("phis", [])],
                rates=[float(x) for x in v.get("rates", [])],
                knobs={k: fl(v.get(k, [])) for k in KNOBS},
                one_seed_above=int(v.get("one_seed_above", 0)))


def read_sets(path=PARAMS):
    """{set: (kn, kt, mu, F_CL)} of a lubricate/clm parameter file."""
    sets = {}
    with open(path) as f:
        for line in f:
            words = line.split("#")[0].split()
            if len(words) == 5:
                sets[words[0]] = tuple(float(w) for w in words[1:])
    return sets


def fmt(x):
    return ("%.6g" % x)


def interpolate(x, points):
    """Piecewise-linear y(x) through points [(x, y)], held constant beyond their ends."""
    points = sorted(points)
    if x <= points[0][0]:
        return points[0][1]
    for (x0, y0), (x1, y1) in zip(points, points[1:]):
        if x <= x1:
            return y0 + (y1 - y0) * (x - x0) / (x1 - x0)
    return points[-1][1]


@functools.lru_cache(maxsize=None)
def measured_stresses(paths=STRESS_TABLES):
    """{(regime, hmax): {phi: {gdot/gdot_0: sigma_xy}}} of study CSVs, the first file's value
    where two have the same point (sigma_xy = eta_f gdot eta_r, gdot = St at rho = d = 1)."""
    table = {}
    for path in paths:
        for r in read_csv(path):
            rates = table.setdefault((r["regime"], r["hmax"]), {}).setdefault(r["phi"], {})
            rates.setdefault(r["gdot_over_gdot0"], ETA_F * r["St"] * r["eta_r"])
    return table


def expected_stress(regime, phi, rate, hmax=0.05, paths=STRESS_TABLES):
    """The shear stress sigma_xy a flow point is expected to reach: ln sigma_xy of the measured
    points of its regime (and h_max, else 0.05) interpolated linearly in ln(gdot/gdot_0) along
    each measured phi, then linearly in phi; beyond the measured phi or rates, the nearest.
    In the inertial regimes (b) and (c) never below the inertial bound: sigma_xy grows as
    gdot^2 (eta_r ~ gdot, Bagnold's frictional inertial branch) from every measured point at a
    lower rate, so that a stress the committed (soft) runs lost to their overlaps, or a rate
    past their last, still gets a hard enough kn."""
    table = measured_stresses(paths)
    by_phi = table.get((regime, hmax)) or table[(regime, 0.05)]
    at_rate = [(q, interpolate(math.log(rate), [(math.log(g), math.log(s)) for g, s in rates.items()]))
               for q, rates in by_phi.items()]
    if regime in INERTIAL:
        at_rate = [(q, max([ln_s] + [math.log(s) + 2.0 * math.log(rate / g)
                                     for g, s in by_phi[q].items() if g <= rate]))
                   for q, ln_s in at_rate]
    return math.exp(interpolate(phi, at_rate))


def flow_point(regime, phi, rate, seed, study, sets, hmax=0.05, knob=None):
    """One flow point; knob = (name, value) of the validation study changes one setting (name
    and CSV columns knob, knob_value say which)."""
    r = REGIMES[regime]
    name_k, value = knob or (None, None)
    kn_set, fcl_set = sets[r["set"]][0], sets[r["set"]][3]
    gdot0 = fcl_set / (1.5 * math.pi * ETA_F)
    N = int(value) if name_k == "N" else study["N"]
    hmax = value if name_k == "hmax" else hmax
    hmin = value if name_k == "hmin" else KNOB_DEFAULTS["hmin"]
    if regime == "a":
        gdot = value if name_k == "St" else GDOT_A
        fcl = 1.5 * math.pi * ETA_F * gdot / rate
    else:
        gdot, fcl = rate * gdot0, -1.0
    suffix = "" if knob is None else "_" + name_k + fmt(value) + ("x" if name_k in ("dt", "kn") else "")
    name = f"{regime}_phi{fmt(phi)}_rate{fmt(rate)}" + (f"_hmax{fmt(hmax)}" if hmax != 0.05 else "") \
        + ("" if name_k == "hmax" else suffix) + f"_seed{seed}"
    kn, dt, integrate = kn_set, r["dt"], study["integrate"]
    if study["hard_particle"]:
        # a validation point keeps the kn and step of its default point (one knob at a time),
        # but at another St the hardness kn/(sigma_xy d) of its default: sigma_xy ~ gdot there
        sigma = expected_stress(regime, phi, rate, 0.05 if knob else hmax)
        kn = run_rules.hard_particle_kn(sigma * (gdot / GDOT_A if name_k == "St" else 1.0), kn_set)
        dt = run_rules.hard_particle_step(r["dt"], kn)
    if name_k == "kn":
        kn = run_rules.round_significant(kn * value)
        dt = run_rules.hard_particle_step(r["dt"], kn)
    elif name_k == "explicit":
        integrate, dt = "nve/sphere", min(dt, value)
    elif name_k == "dt":
        dt = dt * value
    run_rules.refuse_unstable_explicit(name, integrate, dt, ETA_F)
    steps = round(study["strain"] / (gdot * dt))
    nout = max(10, 10 * round(0.01 / (gdot * dt) / 10))    # a line every strain ~0.01
    var = dict(set=r["set"], gdot=fmt(gdot), fcl=repr(fcl), phi=fmt(phi), N=N,
               seed=seed, strain=study["strain"], dt=dt, nout=nout, hmax=hmax,
               vcorr=1 if hmax == 0.05 else 0)    # c(r)'s ghost cut-off is set for the skin 0.1
    if hmin != KNOB_DEFAULTS["hmin"]:
        var["hmin"] = fmt(hmin)
    if kn != kn_set:
        var["kn"] = fmt(kn)
    if integrate != IMPLICIT:
        var["integrate"] = integrate
    if study.get("force_pdf") and regime == "a":
        # the contact forces of the steady state, every strain 0.25 after the discarded start
        var.update(fdump=round(0.25 / (gdot * dt)), fdelay=round(study["discard"] / (gdot * dt)))
    p = dict(name=name, kind="flow", regime=regime, set=r["set"], phi=phi, rate=rate,
             St=gdot / ETA_F, hmax=hmax, seed=seed, N=N, strain=study["strain"],
             discard=study["discard"], steps=steps, kn=kn, dt=dt, integrate=integrate,
             input="flowcurve/in.flowcurve", var=var)
    if knob is not None:
        p.update(knob=name_k, knob_value=value)
    return p


def validation_points(study, sets):
    """The validation study: at each (phi, gdot/gdot_0) of config validation, the defaults
    (knob "default") and every knob value beyond them, each with the study's seeds (the first
    only for N above one_seed_above). The default points run first, then the knobs in order."""
    v = study["validation"]
    states = [(phi, rate) for phi in v["phis"] for rate in v["rates"]]
    pts = [dict(flow_point("a", phi, rate, seed, study, sets), knob="default", knob_value=0.0)
           for phi, rate in states for seed in study["seeds"]]
    for k in KNOBS:
        for value in v["knobs"][k]:
            seeds = study["seeds"][:1] if k == "N" and v["one_seed_above"] and \
                value > v["one_seed_above"] else study["seeds"]
            pts += [flow_point("a", phi, rate, seed, study, sets, knob=(k, value))
                    for phi, rate in states for seed in seeds]
    return pts


def points_of(study, sets=None):
    """The points in the order they run: cheap and figure-critical first (regimes c and
    b, the 2D constraint, then regime a at its two limits, its intermediate rates, and
    the h_max points), so that a study stopped early still has every figure."""
    sets = sets or read_sets()
    only = study["only"]
    pts = []
    for regime in "cb":
        if regime in only:
            pts += [flow_point(regime, phi, rate, seed, study, sets)
                    for phi in study["phis"][regime] for rate in study["rates"][regime]
                    for seed in study["seeds"]]
    if "constraint2d" in only:
        # with the set's friction, and the frictionless control (mu = 0)
        c2d = study["constraint2d"]
        run_rules.refuse_unstable_explicit("constraint2d", "nve/sphere", DT_C2D, ETA_F)
        for name, mu in (("constraint2d", 1.0), ("constraint2d_mu0", 0.0)):
            var = dict(N=study["N"], mu=mu, tag=name)
            if (c2d["t1"], c2d["t2"], c2d["strain"], c2d["nout"]) != (1.0, 2.0, 3.0, 5000):
                var.update(t1=c2d["t1"], t2=c2d["t2"], strain=c2d["strain"], nout=c2d["nout"])
            pts.append(dict(name=name, kind="constraint2d", N=study["N"], seed=1,
                            steps=round(c2d["strain"] / (GDOT_A * DT_C2D)),
                            input="constraint2d/in.constraint2d", var=var))
    if "a" in only:
        rates = study["rates"]["a"]
        limits = [rates[0], rates[-1]] if len(rates) > 1 else rates
        pts += [flow_point("a", phi, rate, seed, study, sets)
                for phi in study["phis"]["a"] + study["limit_phis"] for rate in limits
                for seed in study["seeds"]]
        pts += [flow_point("a", phi, rate, seed, study, sets)
                for phi in study["phis"]["a"] for rate in rates[1:-1] for seed in study["seeds"]]
    if "validation" in only:
        pts += validation_points(study, sets)
    if "hmax" in only and study["rates"]["a"]:
        rates = study["rates"]["a"]
        pts += [flow_point("a", 0.55, rate, seed, study, sets, hmax=h)
                for h in study["hmax"] for rate in sorted({rates[0], rates[-1]})
                for seed in study["seeds"]]
    return pts


def lmp_args(p, plugin):
    """The LAMMPS command-line arguments of a point (after the lmp binary)."""
    args = ["-in", os.path.join(REPO, "examples", p["input"]), "-log", "log.lammps",
            "-screen", "none", "-var", "exdir", os.path.join(REPO, "examples"),
            "-var", "plugin", plugin, "-var", "params", PARAMS]
    if p["kind"] == "flow":
        args += ["-var", "tag", "point"]
    for k, v in p["var"].items():
        args += ["-var", k, str(v)]
    return args


def summary_of(rundir, p, wall):
    """The per-point summary the CSV is made of: summarize.py's averages, the sampling stride
    of its time series and the wall time."""
    s = summarize.summarize(rundir, "point", p["discard"])
    return dict(point=p, wall_seconds=wall,
                sample_stride=run_rules.sample_stride(os.path.join(rundir, "shear_point.dat")),
                summary={k: [float(m), float(e)] for k, (m, e) in s.items()})


def rows_of(summaries):
    """CSV rows: the seeds of each (regime, phi, rate, hmax) combined. summaries: the
    dicts of summary_of() of the finished flow points (a summary written before a column
    existed gives NaN there)."""
    groups = {}
    for item in summaries:
        p = item["point"]
        key = (p["regime"], p["phi"], p["rate"], p["hmax"], p.get("knob", ""),
               str(p.get("knob_value", "")))
        s = dict.fromkeys(summarize.SERIES + ["D_x", "xi"], (math.nan, math.nan))
        s.update({k: tuple(v) for k, v in item["summary"].items()})
        groups.setdefault(key, []).append((p, s, item["wall_seconds"], item.get("sample_stride", math.nan)))
    rows = []
    for key in sorted(groups):
        items = sorted(groups[key], key=lambda t: t[0]["seed"])
        p, stride = items[0][0], items[0][3]
        columns = COLUMNS + [c for c in ("pdf_b", "pdf_c") if all(c in s for _, s, _, _ in items)]
        row = dict(regime=p["regime"], set=p["set"], phi=p["phi"], gdot_over_gdot0=p["rate"],
                   St=p["St"], hmax=p["hmax"], N=p["N"], seeds=len(items), strain=p["strain"],
                   discard=p["discard"])
        if "knob" in p:
            row.update(knob=p["knob"], knob_value=p["knob_value"])
        for c in columns:
            means = [s[c][0] for _, s, _, _ in items]
            ses = [s[c][1] for _, s, _, _ in items]
            n = len(items)
            mean = sum(means) / n
            if n >= 3:
                se = (sum((m - mean) ** 2 for m in means) / (n - 1)) ** 0.5 / n ** 0.5
            else:
                se = sum(e * e for e in ses) ** 0.5 / n
            row[c], row[c + "_se"] = mean, se
        row["max_overlap"] = max(s["max_overlap"][0] for _, s, _, _ in items)
        row["overlap_flag"] = run_rules.overlap_flag(row["max_overlap"])
        row["kn"], row["dt"] = float(p.get("kn", math.nan)), float(p.get("dt", math.nan))
        row["sample_stride"] = stride
        row["core_hours_per_strain"] = sum(w for _, _, w, _ in items) / len(items) / 3600 / p["strain"]
        rows.append(row)
    return rows


def write_csv(rows, path):
    with open(path, "w", newline="") as f:
        names = list(dict.fromkeys(k for r in rows for k in r))    # pdf_* of regime (a) only
        w = csv.DictWriter(f, fieldnames=names, restval="")
        w.writeheader()
        for r in rows:
            w.writerow({k: (("%.6g" % v) if isinstance(v, float) else v) for k, v in r.items()})


def read_csv(path):
    """A study CSV (write_csv) back as numbers: every column but regime and set is a float,
    and an empty cell (pdf_* outside regime (a)) is NaN."""
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return [{k: (v if k in ("regime", "set", "knob") else float(v) if v != "" else math.nan)
             for k, v in r.items()} for r in rows]


def main():
    import yaml
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--config", default=os.path.join(HERE, "config", "reduced.yaml"))
    ap.add_argument("--speed", type=float, default=3.0,
                    help="Matom-step/s of one core, for the core-hours (default 3)")
    args = ap.parse_args()
    with open(args.config) as f:
        study = study_of(yaml.safe_load(f))
    pts = points_of(study)
    hours = lambda n: n / (args.speed * 1e6) / 3600    # noqa: E731
    for p in pts:
        cost = p["N"] * p["steps"]
        print(f"{p['name']:40s} {p['steps']:9d} steps  {cost:.3g} atom-steps  "
              f"{hours(cost):.3g} core-h ({hours(cost) / p.get('strain', 3.0):.3g} per strain)"
              + (f"  kn {p['kn']:.3g} dt {p['dt']:.3g}" if p["kind"] == "flow" else ""))
    total = sum(p["N"] * p["steps"] for p in pts)
    print(f"{len(pts)} points, {total:.3g} atom-steps, {hours(total):.4g} core-hours at "
          f"{args.speed} Matom-step/s")


if __name__ == "__main__":
    main()
