#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
"""Benchmark pair_style lubricate/clm against the closest stock LAMMPS setup, in one run.

For each packing size N and volume fraction phi, the same sheared bidisperse packing is
run with
  (a) pair_style lubricate/clm (newton on, half list), and
  (b) pair_style hybrid/overlay gran/hooke/history (listed first: lubricate/poly listed first
      leaves the ghost velocities in the peculiar frame and corrupts the contact forces) +
      lubricate/poly flaglog 1 flagfld 0 with per-type-pair cutinner/cutoff equal to
      r_i + r_j + hmin d_ij and r_i + r_j + hmax d_ij (newton off: lubricate/poly needs it),
with the same dt, skin and neighbour settings, on 1 and 2 MPI ranks (and the /omp variant
with 2 threads when it exists), each repeated; prints a table of the median and spread of
Matom-step/s, the Pair share, the memory per rank, the ratio (a)/(b), and the time per unit
strain at the main example's rate (gdot = 0.05) and each row's dt; then the kernel's targets
(README "Speed") with their status.

    bench/run_bench.py [--sizes 1000 5000 20000 100000] [--phis 0.55 0.58] [--repeats 3]
                       [--steps 2000] [--skin 0.1] [--lmp build/lmp] [--plugin build/lubricateclmplugin.so]
                       [--styles stock clm clm/omp [clm/seed] [clm/implicit]] [--csv bench/results.csv]
                       [--dt 1e-4] [--implicit-dt 2e-4] [--append] [--tag NAME]

The explicit styles run at --dt, clm/implicit and clm/implicit-full (fix nve/sphere/clm,
implicit normal and full) at --implicit-dt; the
time per unit strain is that of the row's dt. The integrator comparison of the README
("Timestep") is --sizes 5000 --phis 0.55 --styles clm clm/implicit --dt 5e-5 --append
(explicit at its squeeze limit, 5.5e-5), and the same with --plugin of another build and
--tag to label its rows.

Packings are made once by examples/shear/in.packing and cached in bench/work/.
"""
import argparse
import csv
import os
import re
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(HERE)
GDOT = 0.05
KN, KT, MU, ETA = 1.0e4, 2857.0, 1.0, 1.0
HMIN, HMAX = 0.001, 0.05
SKIN = 0.1
DIAMETERS = {1: 1.0, 2: 1.4}


def mpirun(ranks, threads=1):
    env = dict(os.environ, OMP_NUM_THREADS=str(threads), OMPI_ALLOW_RUN_AS_ROOT="1",
               OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    cmd = ["mpirun", "-np", str(ranks)]
    if ranks > os.cpu_count():
        cmd.append("--oversubscribe")
    if threads > 1:
        # Open MPI binds a rank to one core by default: its threads would share it
        cmd += ["--bind-to", "none"]
    return cmd, env


def run_lammps(args, script, ranks, threads=1, extra=()):
    cmd, env = mpirun(ranks, threads)
    cmd += [args.lmp, "-in", script, "-log", "none", "-var", "plugin", args.plugin, *extra]
    out = subprocess.run(cmd, cwd=os.path.dirname(script), env=env, capture_output=True, text=True)
    if out.returncode != 0 or "ERROR" in out.stdout:
        sys.exit(f"run failed: {' '.join(cmd)}\n{out.stdout[-2000:]}\n{out.stderr[-2000:]}")
    return out.stdout


def packing_input(n, phi, data):
    """The LAMMPS input that writes the packing of N spheres at phi to the file data."""
    return (f"plugin load ${{plugin}}\nvariable N equal {n}\nvariable phi equal {phi}\n"
            f"variable seed equal 4242\ninclude {TOP}/examples/shear/in.packing\n"
            f"write_data {data}\n")


def packing(args, n, phi):
    work = os.path.join(HERE, "work")
    os.makedirs(work, exist_ok=True)
    data = os.path.join(work, f"packing_N{n}_phi{phi}.data")
    if not os.path.exists(data):
        script = os.path.join(work, "in.make_packing")
        with open(script, "w") as fh:
            fh.write(packing_input(n, phi, data))
        run_lammps(args, script, 2)
    return data


def pair_lines(style):
    """(commands before the box, pair commands) of a style"""
    if style in ("clm", "clm/omp", "clm/seed", "clm/implicit", "clm/implicit-full"):
        name = "lubricate/clm/omp" if style == "clm/omp" else "lubricate/clm"
        # clm/seed: the paper's typeset law (the default before the pair resistance with
        # rotation), to measure what the rotational terms cost
        law = " resistance seed" if style == "clm/seed" else ""
        # with the OPENMP package, the integrator and the neighbour build run
        # threaded too, as `-sf omp` would make them
        package = "package omp 2\nsuffix omp\n" if style == "clm/omp" else ""
        return (package + "newton on\n", f"pair_style {name} {ETA} hmin {HMIN} hmax {HMAX}{law}\n"
                f"pair_coeff * * {KN} {KT} {MU} 0.0\n")
    lines = [f"pair_style hybrid/overlay gran/hooke/history {KN} {KT} 0.0 0.0 {MU} 0 "
             f"lubricate/poly {ETA} 1 0 1.0 1.1 1 0\n", "pair_coeff * * gran/hooke/history\n"]
    for i in (1, 2):
        for j in (1, 2):
            if j < i:
                continue
            ai, aj = DIAMETERS[i] / 2, DIAMETERS[j] / 2
            dij = 2 * ai * aj / (ai + aj)
            lines.append(f"pair_coeff {i} {j} lubricate/poly {ai + aj + HMIN * dij:.10g} "
                         f"{ai + aj + HMAX * dij:.10g}\n")
    return ("newton off\n", "".join(lines))


INTEGRATORS = {"clm/implicit": "nve/sphere/clm", "clm/implicit-full": "nve/sphere/clm implicit full"}


def step_of(args, style):
    return args.implicit_dt if style in INTEGRATORS else args.dt


def bench_input(args, data, style, steps):
    """The LAMMPS input of one timed run (no time series: the timing is what it measures)."""
    newton, pair = pair_lines(style)
    return ("plugin load ${plugin}\n" + newton +
            "units lj\natom_style sphere\natom_modify map array\ncomm_modify vel yes\n"
            f"read_data {data}\n" + pair +
            f"neighbor {args.skin} bin\nneigh_modify delay 0 every 1 check yes\n"
            f"velocity all ramp vx 0.0 $({GDOT}*ly) y 0.0 $(ly) sum no\n"
            f"fix integrate all {INTEGRATORS.get(style, 'nve/sphere')}\n"
            f"fix shear all deform 1 xy erate {GDOT} remap v\n"
            f"timestep {step_of(args, style)}\nthermo 1000\nrun {args.warmup} post no\n"
            f"run {steps}\n")


def bench_script(args, data, style, steps):
    script = os.path.join(HERE, "work", f"in.bench_{style.replace('/', '_')}")
    with open(script, "w") as fh:
        fh.write(bench_input(args, data, style, steps))
    return script


def parse(stdout):
    value, unit = re.findall(r"Performance: .*?, ([0-9.eE+-]+) ([kMG])atom-step/s", stdout)[-1]
    perf = float(value) * {"k": 1e-3, "M": 1.0, "G": 1e3}[unit]
    pair = re.findall(r"^Pair\s*\|.*\|\s*([0-9.]+)\s*$", stdout, re.M)[-1]
    mem = re.findall(r"memory allocation \(min/avg/max\) = [0-9.]+ \| ([0-9.]+) \|", stdout)[-1]
    return float(perf), float(pair), float(mem)


def parser():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--sizes", type=int, nargs="+", default=[1000, 5000, 20000, 100000])
    p.add_argument("--phis", type=float, nargs="+", default=[0.55, 0.58])
    p.add_argument("--ranks", type=int, nargs="+", default=[1, 2])
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--steps", type=int, default=2000, help="timed steps at most")
    p.add_argument("--atom-steps", type=float, default=4e6,
                   help="timed steps = min(--steps, max(200, this / N)): seconds per run")
    p.add_argument("--warmup", type=int, default=100)
    p.add_argument("--skin", type=float, default=SKIN, help="neighbour skin (both styles)")
    p.add_argument("--styles", nargs="+", default=["stock", "clm", "clm/omp"],
                   help="stock, clm, clm/omp, clm/seed (the typeset law), clm/implicit "
                        "(fix nve/sphere/clm instead of nve/sphere), clm/implicit-full "
                        "(fix nve/sphere/clm implicit full)")
    p.add_argument("--lmp", default=os.path.join(TOP, "build", "lmp"))
    p.add_argument("--plugin", default=os.path.join(TOP, "build", "lubricateclmplugin.so"))
    p.add_argument("--csv", default=os.path.join(HERE, "results.csv"))
    p.add_argument("--dt", type=float, default=1.0e-4, help="timestep of the explicit styles")
    p.add_argument("--implicit-dt", type=float, default=2.0e-4,
                   help="timestep of clm/implicit (fix nve/sphere/clm)")
    p.add_argument("--append", action="store_true", help="add the rows to the CSV")
    p.add_argument("--tag", default="", help="appended to the style names in the table and CSV")
    return p


def main():
    args = parser().parse_args()
    args.lmp, args.plugin = os.path.abspath(args.lmp), os.path.abspath(args.plugin)

    rows = []
    speeds = {}    # (N, phi, style, ranks) -> median Matom-step/s, for the targets
    header = ("N", "phi", "style", "ranks", "threads", "Matom-step/s", "spread", "Pair %",
              "MB/rank", "ratio clm/stock", "hours/strain", "dt")
    print("| " + " | ".join(header) + " |")
    print("|" + "---|" * len(header))
    for n in args.sizes:
        for phi in args.phis:
            data = packing(args, n, phi)
            results = {}
            for style in args.styles:
                steps = min(args.steps, max(200, int(args.atom_steps / n)))
                script = bench_script(args, data, style, steps)
                for ranks in args.ranks:
                    threads = 2 if style.endswith("/omp") else 1
                    if style.endswith("/omp") and ranks > 1:
                        continue
                    samples = [parse(run_lammps(args, script, ranks, threads))
                               for _ in range(args.repeats)]
                    speed = statistics.median(s[0] for s in samples)
                    spread = max(s[0] for s in samples) - min(s[0] for s in samples)
                    pair = statistics.median(s[1] for s in samples)
                    mem = statistics.median(s[2] for s in samples)
                    results[(style, ranks)] = speed
                    speeds[(n, phi, style, ranks)] = speed
                    base = results.get(("stock", ranks))
                    ratio = speed / base if base and style != "stock" else float("nan")
                    dt = step_of(args, style)
                    hours = n / (speed * 1e6) / (GDOT * dt) / 3600.0
                    row = (n, phi, style + args.tag, ranks, threads, f"{speed:.3f}",
                           f"{spread:.3f}", f"{pair:.1f}", f"{mem:.1f}", f"{ratio:.2f}",
                           f"{hours:.4f}", f"{dt:g}")
                    rows.append(row)
                    print("| " + " | ".join(str(v) for v in row) + " |", flush=True)
            # the ratio needs stock first when it was listed after clm: fill it in
            for i, row in enumerate(rows):
                if row[0] == n and row[1] == phi and row[2] != "stock":
                    base = results.get(("stock", row[3]))
                    if base:
                        rows[i] = row[:9] + (f"{float(row[5]) / base:.2f}",) + row[10:]
    old = []
    if args.append and os.path.exists(args.csv):
        with open(args.csv) as fh:
            old = list(csv.reader(fh))[1:]
    with open(args.csv, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(header)
        w.writerows(old + rows)
    print(f"\nwrote {args.csv}")
    print_targets(speeds)


# the targets of the kernel (README "Speed"): (what, measured value or None, bar)
def targets(speeds):
    def get(n, phi, style, ranks):
        return speeds.get((n, phi, style, ranks))

    def ratio(a, b):
        return a / b if a is not None and b else None

    out = []
    clm1 = get(5000, 0.55, "clm", 1)
    out.append(("N = 5000, phi = 0.55, 1 rank: clm / stock", ratio(clm1, get(5000, 0.55, "stock", 1)), 8.0))
    out.append(("N = 5000, phi = 0.55, 1 rank: clm Matom-step/s", clm1, 8.0))
    for phi in (0.55, 0.58):
        out.append((f"N = 1e5 / N = 5000 throughput, phi = {phi}, 1 rank",
                    ratio(get(100000, phi, "clm", 1), get(5000, phi, "clm", 1)), 0.8))
    out.append(("N = 5000, phi = 0.55: /omp 2 threads / 1 thread",
                ratio(get(5000, 0.55, "clm/omp", 1), clm1), 1.7))
    out.append(("N = 5000, phi = 0.55: 2 ranks / 1 rank", ratio(get(5000, 0.55, "clm", 2), clm1), 1.8))
    return out


def print_targets(speeds):
    print("\n| target | bar | measured | status |\n|---|---|---|---|")
    for what, value, bar in targets(speeds):
        if value is None:
            print(f"| {what} | >= {bar:g} | not run | - |")
        else:
            print(f"| {what} | >= {bar:g} | {value:.2f} | {'met' if value >= bar else 'missed'} |")


if __name__ == "__main__":
    main()
