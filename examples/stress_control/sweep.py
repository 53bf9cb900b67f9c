#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
"""Flow curve at imposed stress and at imposed rate (in.stress_control).

Runs every point (two LAMMPS processes at a time), averages each run over the
second half of its strain, writes sweep.csv, then plots it with plot_sweep.py.

    ./sweep.py --lmp ../../build/lmp --plugin ../../build/lubricateclmplugin.so

Columns of sweep.csv: control, phi, sigma_hat, rate_hat (imposed or measured,
sigma_hat = sigma_xy/P*, rate_hat = gdot/gdot_0), their standard errors, eta_r
and its error, f (frictional fraction of contacts), Z_frictional, strain (total).
Errors: standard error of the mean of 5 blocks of the averaged window.
"""
import argparse
import concurrent.futures
import csv
import math
import os
import subprocess

import sys
try:
    import numpy as np
except ModuleNotFoundError as missing:    # Debian: python3-numpy, python3-scipy, python3-matplotlib
    sys.exit(f"{os.path.basename(sys.argv[0])}: needs the Python module '{missing.name}' "
             "(Debian: apt-get install python3-numpy python3-scipy python3-matplotlib, "
             "or scripts/install-deps.sh)")

HERE = os.path.dirname(os.path.abspath(__file__))


def expected_eta_r(sigma_hat):
    """A rough guess (frictionless ~30 to frictional ~800 around sigma_hat ~ 1)
    that only sets F_CL so that each run's rate is near rate0 (its cost)."""
    s = sigma_hat ** 2
    return math.exp(math.log(30.0) + math.log(800.0 / 30.0) * s / (1.0 + s))


def run_point(args, control, value, etar0=None):
    tag = f"{control}_{value:g}"
    var = ["-var", "control", control, "-var", "N", str(args.N), "-var", "phi", str(args.phi),
           "-var", "strain", str(args.strain), "-var", "seed", str(args.seed),
           "-var", "plugin", args.plugin]
    if control == "stress":
        guess = etar0 if etar0 is not None else expected_eta_r(value)
        var += ["-var", "sigma_hat", f"{value:g}", "-var", "etar0", f"{guess:.6g}"]
        datfile = f"stress_{args.phi}_{value:g}_1.0.dat"
    else:
        var += ["-var", "rate_hat", f"{value:g}"]
        datfile = f"rate_{args.phi}_2.0_{value:g}.dat"
    cmd = [args.lmp, "-in", "in.stress_control", "-log", f"log.{tag}", "-screen", "none"] + var
    subprocess.run(cmd, cwd=args.workdir, check=True)
    return control, value, analyse(os.path.join(args.workdir, datfile), args)


def analyse(path, args):
    data = np.loadtxt(path)
    strain, gdot, sigma, f, z = data[:, 1], data[:, 2], data[:, 3], data[:, 4], data[:, 5]
    keep = strain >= 0.5 * strain[-1]
    blocks = np.array_split(np.flatnonzero(keep), 5)
    g = np.array([gdot[b].mean() for b in blocks])
    s = np.array([sigma[b].mean() for b in blocks])
    eta = s / g    # eta_f = 1
    sem = lambda a: a.std(ddof=1) / math.sqrt(len(a))
    fcl = args.FCL_of(path)
    gdot0 = fcl / (1.5 * math.pi)
    return dict(sigma_hat=s.mean() / fcl, sigma_hat_err=sem(s) / fcl,
                rate_hat=g.mean() / gdot0, rate_hat_err=sem(g) / gdot0,
                eta_r=eta.mean(), eta_r_err=sem(eta), f=f[keep].mean(), Z_frictional=z[keep].mean(),
                strain=strain[-1])


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--lmp", default=os.path.join(HERE, "../../build/lmp"))
    p.add_argument("--plugin", default=os.path.join(HERE, "../../build/lubricateclmplugin.so"))
    p.add_argument("--model", default=os.path.join(HERE, "../../build/lubeclm-model"))
    p.add_argument("--N", type=int, default=300)
    p.add_argument("--phi", type=float, default=0.56)
    p.add_argument("--strain", type=float, default=2.5)
    p.add_argument("--seed", type=int, default=12345)
    p.add_argument("--stress", default="0.05,0.1,0.2,0.3,0.5,0.8,1.3,2,4,10",
                   help="imposed sigma_xy/P* values")
    p.add_argument("--rate", default="0.01,0.03,0.1,0.3,1", help="imposed gdot/gdot_0 values")
    p.add_argument("--etar0", default=None,
                   help="expected eta_r of each --stress value (default: a rough guess); only "
                        "sets F_CL, hence the rate, St and the strain a run reaches")
    p.add_argument("--append", action="store_true",
                   help="merge into an existing --output (rows of the same point are replaced)")
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--workdir", default=HERE)
    p.add_argument("--output", default=os.path.join(HERE, "sweep.csv"))
    args = p.parse_args()
    args.lmp, args.plugin = os.path.abspath(args.lmp), os.path.abspath(args.plugin)

    def fcl_of(path):
        # F_CL from the run's log (printed by the input)
        name = os.path.basename(path)
        control, _, sig, rate = name[:-4].split("_")
        log = os.path.join(args.workdir, f"log.{control}_{float(sig if control == 'stress' else rate):g}")
        for line in open(log):
            if line.startswith(f"{control} control:"):
                return float(line.split("F_CL = ")[1].split(",")[0])
        raise RuntimeError(f"no F_CL in {log}")
    args.FCL_of = fcl_of

    stress = [float(v) for v in args.stress.split(",") if v]
    guesses = [float(v) for v in args.etar0.split(",")] if args.etar0 else [None] * len(stress)
    if len(guesses) != len(stress):
        p.error("--etar0 needs one value per --stress value")
    points = [("stress", v, g) for v, g in zip(stress, guesses)] + \
             [("rate", float(v), None) for v in args.rate.split(",") if v]
    rows = []
    if args.append and os.path.exists(args.output):
        new = {(c, v) for c, v, _ in points}
        rows = [r for r in csv.DictReader(open(args.output))
                if (r["control"], float(r["imposed"])) not in new]
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        for control, value, result in pool.map(lambda cvg: run_point(args, *cvg), points):
            rows.append(dict(control=control, phi=args.phi, imposed=value, **result))
            print(control, value, {k: round(v, 5) for k, v in result.items()}, flush=True)
    rows.sort(key=lambda r: (r["control"] != "stress", float(r["imposed"])))
    with open(args.output, "w", newline="") as out:
        writer = csv.DictWriter(out, fieldnames=list(rows[0].keys()))
        writer.writeheader()
        writer.writerows(rows)
    subprocess.run(["/usr/bin/python3", os.path.join(HERE, "plot_sweep.py"), args.output,
                    "--model", args.model, "--phi", str(args.phi)], check=True)


if __name__ == "__main__":
    main()
