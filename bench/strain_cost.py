#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
"""Wall time per unit strain of every example at its default size (README "Speed" and each
example's README).

Each example input runs with its defaults, except for a short strain, twice (strains s1 < s2)
on the given ranks; the difference of the two wall times over s2 - s1 is the time per unit
strain with the set-up (packing, equilibration) taken out:

    bench/strain_cost.py [--ranks 2] [--examples shear flowcurve ...] [--lmp build/lmp]
                         [--plugin build/lubricateclmplugin.so]

The stress-controlled example counts strain at its reference rate (its step count is
strain/(rate0 dt)); the large one (N = 1e5) starts from bench/work's packing of
bench/run_bench.py (made there if missing) and counts steps.
"""
import argparse
import os
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(HERE)
sys.path.insert(0, HERE)
import run_bench  # noqa: E402

GDOT = 0.05               # every example's St
DT_LARGE = 2.0e-4         # the default timestep of in.large (its length is counted in steps)

# name: (folder, input, fixed variables, variable that sets the length, its two values,
#        strain per unit of that variable)
EXAMPLES = {
    "shear": ("shear", "in.shear_phi0.55", {}, "strain", (0.02, 0.1), 1.0),
    "flowcurve": ("flowcurve", "in.flowcurve", {}, "strain", (0.02, 0.1), 1.0),
    "stress_control": ("stress_control", "in.stress_control", {}, "strain", (0.02, 0.1), 1.0),
    # the z-frozen window early, so that both lengths run all three stages
    "constraint2d": ("constraint2d", "in.constraint2d", {"t1": "0.005", "t2": "0.01"}, "strain",
                     (0.015, 0.035), 1.0),
    "large": ("large", "in.large", {}, "steps", (100, 400), GDOT * DT_LARGE),
}


def wall_time(args, work, script, variables):
    cmd, env = run_bench.mpirun(args.ranks)
    cmd += [args.lmp, "-in", script, "-log", "none", "-screen", "none", "-var", "plugin", args.plugin]
    for k, v in variables.items():
        cmd += ["-var", k, str(v)]
    t0 = time.perf_counter()
    out = subprocess.run(cmd, cwd=work, env=env, capture_output=True, text=True)
    elapsed = time.perf_counter() - t0
    if out.returncode != 0:
        sys.exit(f"run failed: {' '.join(cmd)}\n{out.stdout[-2000:]}\n{out.stderr[-2000:]}")
    return elapsed


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--ranks", type=int, default=2)
    p.add_argument("--examples", nargs="+", default=list(EXAMPLES))
    p.add_argument("--lmp", default=os.path.join(TOP, "build", "lmp"))
    p.add_argument("--plugin", default=os.path.join(TOP, "build", "lubricateclmplugin.so"))
    args = p.parse_args()
    args.lmp, args.plugin = os.path.abspath(args.lmp), os.path.abspath(args.plugin)

    print("| example | N | ranks | minutes per unit strain |\n|---|---|---|---|")
    for name in args.examples:
        folder, script, fixed, knob, (a, b), strain_per_unit = EXAMPLES[name]
        variables = dict(fixed)
        if name == "large":
            # run_bench's packing: the same model and density as the example's own
            variables["data"] = run_bench.packing(args, 100000, 0.55)
        # a copy of the example folder next to it (the inputs' relative paths hold; their
        # outputs stay out of the repository's folders), removed afterwards
        work = os.path.join(TOP, "examples", f".strain_cost_{name}")
        shutil.rmtree(work, ignore_errors=True)
        shutil.copytree(os.path.join(TOP, "examples", folder), work,
                        ignore=shutil.ignore_patterns("runs_*", "log.*", "*.png", "*.csv"))
        try:
            times = [wall_time(args, work, script, dict(variables, **{knob: v})) for v in (a, b)]
        finally:
            shutil.rmtree(work, ignore_errors=True)
        per_strain = (times[1] - times[0]) / ((b - a) * strain_per_unit)
        n = {"shear": 1000, "large": 100000}.get(name, 400)
        print(f"| {name} | {n} | {args.ranks} | {per_strain / 60:.3g} |", flush=True)


if __name__ == "__main__":
    main()
