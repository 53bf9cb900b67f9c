#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
"""Largest stable timestep of examples/shear/in.shear_phi0.55 (its parameters: phi 0.55,
N 1000, kn 1e5, St 0.05), in either limit (--rate 0.01 frictionless, 1 frictional).

Runs the example at each dt for the same strain (default 1; averages over its second half)
and reports per dt: the mean eta_r and its fluid and contact parts (block errors), the
line-to-line spread of the fluid part (each line the mean over strain 0.01 of samples on an
odd stride, which it reports), Z, f, the largest overlap, and whether dt is past the explicit
squeeze limit 0.5 m/(6 pi eta_f a_sq(h_min)) = 5.5e-5 (../examples/workflow/run_rules.py),
and the cost: minutes per unit strain of the shear run (its LAMMPS loop time over its strain,
on --ranks ranks; run it on an idle machine).
The fluid part is what an unstable step shows first: the squeeze resistance at h_min
integrated explicitly makes the lubrication forces of touching pairs alternate from step to
step, and their stress with them, long before anything blows up. A dt is called stable when
the run is finite, the spread of the fluid part is within 2x that of the smallest dt and its
mean within 3 combined errors (or 5 %) of the smallest dt's. A benchmark, not a study: it
runs explicit steps past the limit on purpose (studies refuse them) and says which.

    bench/timestep_scan.py [--dts 1e-5 3e-5 5e-5 1e-4] [--rate 0.01] [--strain 1] [--N 1000]
                           [--integrate nve/sphere/clm]   # the integration fix (default nve/sphere)
"""
import argparse
import math
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(TOP, "examples", "flowcurve"))
sys.path.insert(0, os.path.join(TOP, "examples", "workflow"))
import run_rules  # noqa: E402
import summarize  # noqa: E402

GDOT, ETA_F = 0.05, 1.0    # the example's shear rate and fluid viscosity


def example_vars(args, dt):
    """The -var settings of the example's run at dt: a series line every strain 0.01 (nout a
    multiple of 10, so that in.measure's odd sampling stride is 5 or 25, not every step)."""
    nout = max(10, 10 * round(0.01 / (GDOT * dt) / 10))
    return dict(N=args.N, rate=args.rate, strain=args.strain, dt=repr(dt), vcorr=0, nout=nout,
                integrate=args.integrate)


def run(args, dt, work):
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    cmd = ([] if args.ranks == 1 else ["mpirun", "-np", str(args.ranks)]) + [
        args.lmp, "-in", "in.shear_phi0.55", "-log", "log.lammps", "-screen", "none",
        "-var", "plugin", args.plugin]
    for k, v in example_vars(args, dt).items():
        cmd += ["-var", k, str(v)]
    subprocess.run(cmd, cwd=work, env=env, capture_output=True, text=True)
    log = open(os.path.join(work, "log.lammps"), errors="replace").read()
    if "Total wall time" not in log or "ERROR" in log:
        return None
    path = os.path.join(work, "shear_phi0.55.dat")
    series = summarize.read_series(path)
    if not all(math.isfinite(v) for v in series.ravel()):
        return None
    window = series[series[:, 1] >= 0.5 * args.strain]
    col = {name: 2 + k for k, name in enumerate(summarize.SERIES)}
    out = {}
    for name in ("eta_r", "eta_fluid", "eta_contact", "Z_fl", "Z_fr", "f"):
        out[name] = summarize.block_average(window[:, col[name]], 5)
    out["fluid_spread"] = float(window[:, col["eta_fluid"]].std())
    out["max_overlap"] = float(series[:, col["max_overlap"]].max())
    out["stride"] = run_rules.sample_stride(path)
    # the shear run is the last loop of the log (the packing's come first)
    loop = [float(line.split()[3]) for line in log.splitlines() if line.startswith("Loop time of")]
    out["minutes_per_strain"] = loop[-1] / 60.0 / args.strain
    return out


def parser():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--dts", type=float, nargs="+", default=[1e-5, 3e-5, 5e-5, 1e-4])
    p.add_argument("--rate", type=float, default=0.01)
    p.add_argument("--strain", type=float, default=1.0)
    p.add_argument("--N", type=int, default=1000)
    p.add_argument("--ranks", type=int, default=1)
    p.add_argument("--integrate", default="nve/sphere",
                   help="integration fix style (the example's -var integrate; default nve/sphere)")
    p.add_argument("--lmp", default=os.path.join(TOP, "build", "lmp"))
    p.add_argument("--plugin", default=os.path.join(TOP, "build", "lubricateclmplugin.so"))
    return p


def main():
    args = parser().parse_args()
    args.lmp, args.plugin = os.path.abspath(args.lmp), os.path.abspath(args.plugin)
    explicit = args.integrate == "nve/sphere"
    limit = run_rules.explicit_squeeze_limit(ETA_F)
    print(f"rate {args.rate:g}, N {args.N}, strain {args.strain:g} (averages over its second half), "
          f"integration {args.integrate}"
          + (f", explicit squeeze limit {limit:.3g}" if explicit else ", lubrication implicit"))
    print("| dt | past squeeze limit | sampling stride | eta_r | fluid | fluid spread | contact | Z | f "
          "| largest overlap / d_ij | minutes per unit strain | stable |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    ref = None
    for dt in sorted(args.dts):
        past = ("yes" if dt > limit else "no") if explicit else "-"
        work = tempfile.mkdtemp(prefix="dtscan")
        for f in ("in.shear_phi0.55", "in.packing", "in.measure"):
            shutil.copy(os.path.join(TOP, "examples", "shear", f), work)
        r = run(args, dt, work)
        shutil.rmtree(work)
        if r is None:
            print(f"| {dt:g} | {past} | | not finite | | | | | | | | no |", flush=True)
            continue
        (fl, fl_se) = r["eta_fluid"]
        if ref is None:
            ref = r
        rf, rf_se = ref["eta_fluid"]
        stable = (r["fluid_spread"] <= 2.0 * ref["fluid_spread"] and
                  abs(fl - rf) <= max(3.0 * math.hypot(fl_se, rf_se), 0.05 * abs(rf)))
        z = r["Z_fl"][0] + r["Z_fr"][0]
        print(f"| {dt:g} | {past} | {r['stride']:g} | {r['eta_r'][0]:.4g} ± {r['eta_r'][1]:.2g} | "
              f"{fl:.4g} ± {fl_se:.2g} | "
              f"{r['fluid_spread']:.3g} | {r['eta_contact'][0]:.4g} ± {r['eta_contact'][1]:.2g} | "
              f"{z:.3f} | {r['f'][0]:.3f} | {r['max_overlap']:.4f} | "
              f"{r['minutes_per_strain']:.3g} | {'yes' if stable else 'no'} |",
              flush=True)


if __name__ == "__main__":
    sys.exit(main())
