#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
"""Our side of the matched comparison with LF_DEM (README.md, "Against LF_DEM"): phi = 0.55,
N = 1000, one packing, frictionless (F_CL = 1e10: no contact reaches it), strain 1, eta_r
averaged over strain 0.5-1 (as LF_DEM's runs are). Separates what LF_DEM, overdamped, does
not have - particle inertia (St) - from what both have but set differently - the contact
stiffness relative to the viscous force, k_hat = kn / (eta_f gdot d) - and the lubrication
range h_max:

  stiffness  St 0.05, k_hat 2e5, 2e6, 2e7 (kn 1e4, 1e5, 1e6), h_max 0.05
  inertia    k_hat 2e6, St 0.05, 0.02, 0.01 (kn 1e5, 4e4, 2e4), h_max 0.05
  range      h_max 0.5 at (St 0.05, k_hat 2e6) and (St 0.01, k_hat 2e6)
  integrator fix nve/sphere/clm at dt 1e-4 against nve/sphere at dt 3e-5 (St 0.05, k_hat 2e6)
  comparison mode  LF_DEM's settings in our units (its kn 1e4 in 6 pi eta a gdot: kn 4712 at
             gdot 0.05, a = 0.5), strain 2 averaged over 0.5-2 as the LF_DEM runs: its contact
             dashpot (pair keyword dashpot, contact.relaxation_time 1e-3/gdot = 0.02) at h_max
             0.05 and 0.5, with and without its regularisation 1/(h + delta) (gap shift), and
             the default model at the same kn; one frictional point with its
             critical-load friction (friction lfdem, mu 1, kt = kn/2, F_CL = 6 pi eta a^2 gdot
             / 100: gdot/gdot_0 = 100), with and without the dashpot

Each run is in.flowcurve in runs_lfdem/NAME (a finished run is not rerun; a run that would
integrate explicitly past the squeeze limit is refused); the table (markdown) goes to standard
output, the numbers to lfdem_comparison.csv, with the sampling stride of each run's series.

    lfdem_comparison.py [--lmp ../../build/lmp] [--only NAME,...] [--nice 5]
                        [--packings seed1.data,seed2.data]

With --packings (LF_DEM's configurations made into data files by lfdem_packing.py) it adds, on
each packing k, the runs packing{k}_default, _dashpot, _default_drag, _dashpot_drag,
_lfdem_no_drag (LF_DEM's dashpot and gap shift), _held_shift_drag (the squeeze held at the floor
inside contacts, gap shift and the drag: LF_DEM's relaxation_time -1) and _lfdem_model (the
dashpot, gap shift and drag), strain 2.
"""
import argparse
import csv
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(REPO, "examples", "workflow"))
import run_point  # noqa: E402
import run_rules  # noqa: E402
import study  # noqa: E402
import summarize  # noqa: E402

PHI, N, SEED, STRAIN, WINDOW = 0.55, 1000, 1, 1.0, 0.5


# LF_DEM's units at gdot = St = 0.05 (eta_f = 1, small radius a = 0.5): force 6 pi eta a^2
# gdot, stiffness 6 pi eta a gdot, time 1/gdot
LFDEM_GDOT = 0.05
LFDEM_KN = 1e4 * 6.0 * math.pi * 0.5 * LFDEM_GDOT       # its contact.kn = 1e4: 4712.4
LFDEM_TR = 1e-3 / LFDEM_GDOT                             # its contact.relaxation_time = 1e-3
LFDEM_FCL = 6.0 * math.pi * 0.25 * LFDEM_GDOT / 100.0    # rate 100 in critical-load units


def runs(packings=()):
    """(name, St, kn, h_max, dt, integrate, extra): fix nve/sphere/clm (the lubrication
    implicit) at dt 1e-4 (5e-5 for kn 1e6), within the contact limit 0.2 sqrt(m/kn) (1.0e-4 for
    kn 1e6); one explicit run (nve/sphere) at dt 3e-5, below its squeeze limit 5.5e-5, as the
    check; the comparison-mode runs with their in.flowcurve variables in extra."""
    imp = "nve/sphere/clm"
    out = []
    for kn, dt in ((1e4, 1e-4), (1e5, 1e-4), (1e6, 5e-5)):
        out.append(("St0.05_k%.0e_h0.05" % (kn / 0.05), 0.05, kn, 0.05, dt, imp, {}))
    for st in (0.02, 0.01):
        out.append(("St%g_k2e+06_h0.05" % st, st, 2e6 * st, 0.05, 1e-4, imp, {}))
    for st in (0.05, 0.01):
        out.append(("St%g_k2e+06_h0.5" % st, st, 2e6 * st, 0.5, 1e-4, imp, {}))
    out.append(("St0.05_k2e+06_h0.05_explicit_dt3e-05", 0.05, 1e5, 0.05, 3e-5, "nve/sphere", {}))
    long = dict(strain=2.0)
    dashpot = dict(long, dashpot=LFDEM_TR)
    friction = dict(friction="lfdem", fcl=LFDEM_FCL, ktratio=0.5)
    for hmax in (0.05, 0.5):
        out.append((f"lfdem_mode_h{hmax:g}", LFDEM_GDOT, LFDEM_KN, hmax, 2e-4, imp, dashpot))
        out.append((f"default_lfdem_kn_h{hmax:g}", LFDEM_GDOT, LFDEM_KN, hmax, 2e-4, imp, long))
    # the dashpot and LF_DEM's regularisation 1/(h + delta) outside contacts (pair keyword gap shift)
    shifted = dict(dashpot, gap="shift")
    for hmax in (0.05, 0.5):
        out.append((f"lfdem_mode_shift_h{hmax:g}", LFDEM_GDOT, LFDEM_KN, hmax, 2e-4, imp, shifted))
    out.append(("lfdem_mode_clm", LFDEM_GDOT, LFDEM_KN, 0.05, 2e-4, imp, dict(dashpot, **friction)))
    out.append(("lfdem_mode_shift_clm", LFDEM_GDOT, LFDEM_KN, 0.05, 2e-4, imp, dict(shifted, **friction)))
    out.append(("default_lfdem_kn_clm", LFDEM_GDOT, LFDEM_KN, 0.05, 2e-4, imp, dict(long, **friction)))
    # on LF_DEM's own packings (data files of lfdem_packing.py): our default, LF_DEM's contact
    # dashpot, each with its one-body drag, and LF_DEM's model without and with its drag
    modes = (("default", {}), ("dashpot", dict(dashpot=LFDEM_TR)), ("default_drag", dict(drag="yes")),
             ("dashpot_drag", dict(dashpot=LFDEM_TR, drag="yes")),
             ("lfdem_no_drag", dict(dashpot=LFDEM_TR, gap="shift")),
             ("held_shift_drag", dict(gap="shift", drag="yes")),
             ("lfdem_model", dict(dashpot=LFDEM_TR, gap="shift", drag="yes")))
    for k, path in enumerate(packings, 1):
        for mode, extra in modes:
            out.append((f"packing{k}_{mode}", LFDEM_GDOT, LFDEM_KN, 0.05, 2e-4, imp,
                        dict(long, datafile=os.path.abspath(path), **extra)))
    return out


def point_of(name, st, kn, hmax, dt, integrate, extra=None):
    """The in.flowcurve run of one comparison (study.lmp_args), refused past the explicit
    squeeze limit; extra: its strain and in.flowcurve variables beyond the frictionless default
    (dashpot, gap, friction, fcl, ktratio)."""
    extra = dict(extra or {})
    run_rules.refuse_unstable_explicit(name, integrate, dt, study.ETA_F)
    strain = extra.pop("strain", STRAIN)
    nout = max(10, 10 * round(0.01 / (st * dt) / 10))
    var = dict(gdot=repr(st), fcl="1e10", kn=repr(kn), phi=repr(PHI), N=N, seed=SEED,
               strain=repr(strain), dt=repr(dt), nout=nout, hmax=repr(hmax), vcorr=0,
               integrate=integrate)
    var.update({k: repr(v) if isinstance(v, float) else v for k, v in extra.items()})
    return dict(kind="flow", input="flowcurve/in.flowcurve", strain=strain, var=var)


def run_one(lmp, name, st, kn, hmax, dt, integrate, extra, nice):
    rundir = os.path.join(HERE, "runs_lfdem", name)
    point = point_of(name, st, kn, hmax, dt, integrate, extra)
    if run_point.finished_log(os.path.join(rundir, "log.lammps")):
        return rundir
    os.makedirs(rundir, exist_ok=True)
    plugin = os.path.join(os.path.dirname(lmp), "lubricateclmplugin.so")
    print(f"running {name} ...", file=sys.stderr, flush=True)
    subprocess.run(["nice", "-n", str(nice), lmp] + study.lmp_args(point, plugin), cwd=rundir,
                   check=True)
    return rundir


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--lmp", default=os.path.join(REPO, "build", "lmp"))
    ap.add_argument("--only", help="comma-separated run names")
    ap.add_argument("--nice", type=int, default=5)
    ap.add_argument("--packings", default="",
                    help="comma-separated data files of LF_DEM's packings (lfdem_packing.py)")
    args = ap.parse_args()
    packings = [p for p in args.packings.split(",") if p]
    only = set(args.only.split(",")) if args.only else None
    rows = []
    for name, st, kn, hmax, dt, integrate, extra in runs(packings):
        if only and name not in only:
            continue
        rundir = run_one(args.lmp, name, st, kn, hmax, dt, integrate, extra, args.nice)
        s = summarize.summarize(rundir, "point", WINDOW, blocks=5)
        rows.append(dict(name=name, St=st, kn=kn, k_hat=kn / st, hmax=hmax, dt=dt, integrate=integrate,
                         dashpot=extra.get("dashpot", 0.0), friction=extra.get("friction", "none"),
                         gap=extra.get("gap", "floor"), drag=extra.get("drag", "no"),
                         packing=os.path.basename(extra.get("datafile", "in.packing")),
                         strain=extra.get("strain", STRAIN),
                         eta_r=s["eta_r"][0], eta_r_se=s["eta_r"][1],
                         eta_fluid=s["eta_fluid"][0], eta_fluid_se=s["eta_fluid"][1],
                         eta_contact=s["eta_contact"][0], eta_contact_se=s["eta_contact"][1],
                         Z=s["Z_fl"][0] + s["Z_fr"][0], f=s["f"][0], mean_overlap=s["mean_overlap"][0],
                         max_overlap=s["max_overlap"][0],
                         overlap_flag=run_rules.overlap_flag(s["max_overlap"][0]),
                         sample_stride=run_rules.sample_stride(os.path.join(rundir, "shear_point.dat"))))
    # the CSV keeps the rows of runs not rerun here (--only), in the order of runs()
    path = os.path.join(HERE, "lfdem_comparison.csv")
    kept = {}
    if os.path.exists(path):
        with open(path) as f:
            kept = {r["name"]: r for r in csv.DictReader(f)}
    kept.update({r["name"]: {k: ("%.6g" % v if isinstance(v, float) else v) for k, v in r.items()}
                 for r in rows})
    order = [run[0] for run in runs(packings)]
    names = list(dict.fromkeys(k for r in [rows[0]] + list(kept.values()) for k in r)) if rows else []
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=names, restval="")
        w.writeheader()
        for name in sorted(kept, key=lambda n: order.index(n) if n in order else len(order)):
            w.writerow(kept[name])
    print("| run | St | k_hat = kn/(eta_f gdot d) | h_max | integration, dt | dashpot | friction | "
          "strain | eta_r | fluid | contact | Z | f | largest overlap / d_ij | sampling stride |")
    print("| --- " * 15 + "|")
    for r in rows:
        print("| %s | %g | %.3g | %g | %s, %g | %g | %s | %g | %.2f ± %.2f | %.2f ± %.2f | %.2f ± %.2f | "
              "%.3f | %.3f | %.4f | %g |" % (
                  r["name"], r["St"], r["k_hat"], r["hmax"], r["integrate"], r["dt"], r["dashpot"],
                  r["friction"], r["strain"], r["eta_r"], r["eta_r_se"], r["eta_fluid"], r["eta_fluid_se"],
                  r["eta_contact"], r["eta_contact_se"], r["Z"], r["f"], r["max_overlap"],
                  r["sample_stride"]))


if __name__ == "__main__":
    main()
