#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
"""Weak scaling of in.large on this machine: N per rank fixed (one packing of N0 spheres,
replicated rx = ranks times along x, processors grid ranks x 1 x 1, so each rank starts
with the same subdomain), short runs, LAMMPS's timing breakdown per rank count.

    weak_scaling.py [--N0 20000] [--ranks 1,2] [--steps 500] [--repeats 2] [--nice 10]

Prints a Markdown table (the README's) and writes weak_scaling.csv in --workdir: per
rank count the best of --repeats runs: wall time per step, Pair/Neigh/Comm/Modify/Other
shares, ghost atoms per rank, Matom-step/s per rank, parallel efficiency t(1)/t(P).
"""
import argparse
import csv
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.abspath(os.path.join(HERE, "..", ".."))
SECTIONS = ["Pair", "Neigh", "Comm", "Output", "Modify", "Other"]


def parse(log):
    text = open(log).read()
    m = re.search(r"Loop time of ([0-9.e+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", text)
    loop, procs, steps, atoms = float(m.group(1)), int(m.group(2)), int(m.group(3)), int(m.group(4))
    out = dict(ranks=procs, atoms=atoms, steps=steps, loop=loop)
    for s in SECTIONS:    # "Section |  min time  |  avg time  |  max time  |%varavg| %total"
        m = re.search(rf"^{s}\s+\|(.*)$", text, re.M)
        out[s] = float(m.group(1).split("|")[1]) if m else 0.0     # average over ranks, seconds
    m = re.search(r"^Nghost:\s+([0-9.]+) ave", text, re.M)
    out["ghosts"] = float(m.group(1)) if m else float("nan")
    m = re.search(r"([0-9.]+)% CPU use", text)
    out["cpu_use"] = float(m.group(1)) if m else float("nan")
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--N0", type=int, default=20000, help="spheres per rank")
    ap.add_argument("--ranks", default="1,2")
    ap.add_argument("--steps", type=int, default=500)
    ap.add_argument("--repeats", type=int, default=2)
    ap.add_argument("--nice", type=int, default=10)
    ap.add_argument("--lmp", default=os.path.join(REPO, "build", "lmp"))
    ap.add_argument("--plugin", default=os.path.join(REPO, "build", "lubricateclmplugin.so"))
    ap.add_argument("--workdir", default=os.path.join(HERE, "weak_scaling_runs"))
    args = ap.parse_args()
    os.makedirs(args.workdir, exist_ok=True)
    env = dict(os.environ, OMP_NUM_THREADS="1", OMPI_ALLOW_RUN_AS_ROOT="1",
               OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    base = ["nice", "-n", str(args.nice)]
    common = ["-in", os.path.join(HERE, "in.large"), "-var", "plugin", args.plugin,
              "-var", "packing", os.path.join(REPO, "examples", "shear", "in.packing"),
              "-screen", "none"]
    data = os.path.join(args.workdir, f"packing_{args.N0}.data")
    if not os.path.exists(data):
        subprocess.run(base + [args.lmp] + common + ["-var", "N", str(args.N0), "-var", "save", data,
                                                     "-log", data + ".log"],
                       check=True, env=env, cwd=args.workdir)
    rows = []
    for p in [int(r) for r in args.ranks.split(",")]:
        best = None
        for k in range(args.repeats):
            log = os.path.join(args.workdir, f"log.np{p}.{k}")
            mpi = ["mpirun", "-np", str(p), "--bind-to", "core"] if p > 1 else []
            subprocess.run(base + mpi + [args.lmp] + common +
                           ["-var", "data", data, "-var", "rx", str(p), "-var", "px", str(p),
                            "-var", "py", "1", "-var", "pz", "1", "-var", "steps", str(args.steps),
                            "-var", "nout", str(args.steps), "-log", log],
                           check=True, env=env, cwd=args.workdir)
            r = parse(log)
            if best is None or r["loop"] < best["loop"]:
                best = r
        rows.append(best)
    t1 = rows[0]["loop"] / rows[0]["steps"]
    with open(os.path.join(args.workdir, "weak_scaling.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["ranks", "atoms", "atoms_per_rank", "steps", "ms_per_step"] +
                   [s.lower() + "_ms_per_step" for s in SECTIONS] +
                   ["ghosts_per_rank", "matom_steps_per_s_per_rank", "efficiency", "cpu_use_percent"])
        print("| ranks | N | N/rank | ms/step | Pair | Neigh | Comm | Modify | Other+Output | "
              "ghosts/rank | Matom-step/s/rank | efficiency | CPU use |")
        print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
        for r in rows:
            ms = 1e3 * r["loop"] / r["steps"]
            per = {s: 1e3 * r[s] / r["steps"] for s in SECTIONS}
            rate = r["atoms"] / r["ranks"] * r["steps"] / r["loop"] / 1e6
            eff = t1 / (r["loop"] / r["steps"])
            w.writerow([r["ranks"], r["atoms"], r["atoms"] // r["ranks"], r["steps"], f"{ms:.4g}"] +
                       [f"{per[s]:.4g}" for s in SECTIONS] +
                       [f"{r['ghosts']:.0f}", f"{rate:.3g}", f"{eff:.3f}", f"{r['cpu_use']:.1f}"])
            print(f"| {r['ranks']} | {r['atoms']} | {r['atoms'] // r['ranks']} | {ms:.2f} | "
                  f"{per['Pair']:.2f} | {per['Neigh']:.2f} | {per['Comm']:.2f} | {per['Modify']:.2f} | "
                  f"{per['Other'] + per['Output']:.2f} | {r['ghosts']:.0f} | {rate:.2f} | {eff:.2f} | "
                  f"{r['cpu_use']:.0f} % |")


if __name__ == "__main__":
    sys.exit(main())
