#!/usr/bin/env python3
# lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
# SPDX-License-Identifier: GPL-2.0-only
"""Sweep driver of the flow-curve study: phi x gdot/gdot_0 x seed in the seed's
three regimes, plus the h_max sensitivity points and the 2D-constraint run.

    run_study.py [--study reduced|full] [--jobs 2] [--only a,b,c,hmax,constraint2d]

Every point runs `lmp -in in.flowcurve` (or ../constraint2d/in.constraint2d) on one core
in RUNS/<point>/, JOBS at a time, under `nice`. A point whose folder holds done.json
is finished and skipped, so an interrupted study resumes where it stopped; a folder
without it is a partial run and is started again from scratch. Progress: one line per
finished point with done/total and an ETA weighted by each point's atom-steps. At the
end every finished point is summarised (summarize.py: block averages over strain
>= discard) and the seeds of a point combined into one CSV row:

    regime set phi gdot_over_gdot0 St hmax N seeds strain discard
    eta_r eta_fluid eta_contact eta_cn eta_ct P Z_fl Z_fr f A12_fl A12_fr D_x xi
    (each with a _se column), max_overlap, core_hours_per_strain

Standard errors: over seeds (spread / sqrt(n)) when there are 3 or more, else the
block-averaging errors combined. --dry-run lists the points and their cost.
"""

import argparse
import csv
import json
import math
import os
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, HERE)
import summarize  # noqa: E402

PARAMS = os.path.join(REPO, "potentials", "ness_sun_2016.clm")
ETA_F = 1.0      # pair_style lubricate/clm 1.0 in the inputs; d = rho = 1
GDOT_A = 0.05    # regime (a): St fixed, F_CL varied

# the three regimes of the seed: the set of PARAMS, timestep and the swept rates
REGIMES = {
    "a": dict(set="viscous", dt=1e-4, rates=[0.01, 0.03, 0.1, 0.3, 1.0]),
    "b": dict(set="onset_st1", dt=1e-4, rates=[0.01, 0.03, 0.1, 0.3, 1.0]),      # St 0.1-10
    "c": dict(set="onset_st300", dt=3e-7, rates=[3e-6, 1e-5, 3e-5, 1e-4]),       # St 30-1000
}

STUDIES = {
    # ~30-45 minutes on 2 free cores
    "reduced": dict(N=400, strain=3.0, discard=1.0, seeds=[1],
                    phis={"a": [0.50, 0.53, 0.55, 0.57], "b": [0.50, 0.55, 0.57],
                          "c": [0.50, 0.55, 0.57]},
                    limit_phis=[0.59],          # regime (a) at the two limits only
                    hmax=[0.5]),                # phi 0.55, regime (a), both limits
    # the paper's size: N ~ 5000, 20 realizations (see README for its cost)
    "full": dict(N=5000, strain=10.0, discard=2.0, seeds=list(range(1, 21)),
                 phis={"a": [0.45, 0.50, 0.53, 0.55, 0.56, 0.57, 0.58],
                       "b": [0.50, 0.55, 0.57], "c": [0.50, 0.55, 0.57]},
                 limit_phis=[0.59, 0.60], hmax=[0.5]),
}


def read_sets(path):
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


def flow_point(regime, phi, rate, seed, study, sets, hmax=0.05):
    r = REGIMES[regime]
    fcl_set = sets[r["set"]][3]
    gdot0 = fcl_set / (1.5 * math.pi * ETA_F)
    if regime == "a":
        gdot, fcl = GDOT_A, 1.5 * math.pi * ETA_F * GDOT_A / rate
    else:
        gdot, fcl = rate * gdot0, -1.0
    steps = round(study["strain"] / (gdot * r["dt"]))
    nout = max(10, 10 * round(0.01 / (gdot * r["dt"]) / 10))    # a line every strain ~0.01
    name = f"{regime}_phi{fmt(phi)}_rate{fmt(rate)}" + (f"_hmax{fmt(hmax)}" if hmax != 0.05 else "") \
        + f"_seed{seed}"
    var = dict(set=r["set"], gdot=fmt(gdot), fcl=repr(fcl), phi=fmt(phi), N=study["N"],
               seed=seed, strain=study["strain"], dt=r["dt"], nout=nout, hmax=hmax,
               vcorr=1 if hmax == 0.05 else 0)    # c(r)'s ghost cut-off is set for the skin 0.1
    return dict(name=name, kind="flow", regime=regime, set=r["set"], phi=phi, rate=rate,
                St=gdot / ETA_F, hmax=hmax, seed=seed, N=study["N"], strain=study["strain"],
                discard=study["discard"], steps=steps, input="flowcurve/in.flowcurve", var=var)


def points_of(study, only, sets):
    """The points in the order they run: cheap and figure-critical first (regimes c and
    b, the 2D constraint, then regime a at its two limits, its intermediate rates, and
    the h_max points), so that a study stopped early still has every figure."""
    pts = []
    for regime in "cb":
        if regime in only:
            pts += [flow_point(regime, phi, rate, seed, study, sets)
                    for phi in study["phis"][regime] for rate in REGIMES[regime]["rates"]
                    for seed in study["seeds"]]
    if "constraint2d" in only:
        # with the set's friction, and the frictionless control (mu = 0)
        for name, mu in (("constraint2d", 1.0), ("constraint2d_mu0", 0.0)):
            pts.append(dict(name=name, kind="constraint2d", N=study["N"], seed=1,
                            steps=round(3.0 / (GDOT_A * 1e-4)),
                            input="constraint2d/in.constraint2d",
                            var=dict(N=study["N"], mu=mu, tag=name)))
    if "a" in only:
        rates = REGIMES["a"]["rates"]
        limits = [rates[0], rates[-1]]
        pts += [flow_point("a", phi, rate, seed, study, sets)
                for phi in study["phis"]["a"] + study["limit_phis"] for rate in limits
                for seed in study["seeds"]]
        pts += [flow_point("a", phi, rate, seed, study, sets)
                for phi in study["phis"]["a"] for rate in rates[1:-1] for seed in study["seeds"]]
    if "hmax" in only:
        pts += [flow_point("a", 0.55, rate, seed, study, sets, hmax=h)
                for h in study["hmax"] for rate in (0.01, 1.0) for seed in study["seeds"]]
    return pts


def command(p, lmp, plugin, nice):
    cmd = ["nice", "-n", str(nice), lmp, "-in", os.path.join(REPO, "examples", p["input"]),
           "-log", "log.lammps", "-screen", "none", "-var", "exdir", os.path.join(REPO, "examples"),
           "-var", "plugin", plugin, "-var", "params", PARAMS]
    if p["kind"] == "flow":
        cmd += ["-var", "tag", "point"]
    for k, v in p["var"].items():
        cmd += ["-var", k, str(v)]
    return cmd


def hms(seconds):
    seconds = int(seconds)
    return f"{seconds // 3600}h{seconds % 3600 // 60:02d}m{seconds % 60:02d}s"


def run_all(pts, runs, jobs, lmp, plugin, nice):
    total = len(pts)
    todo, done_cost, done_n = [], 0.0, 0
    for p in pts:
        d = os.path.join(runs, p["name"])
        if os.path.exists(os.path.join(d, "done.json")):
            done_n += 1
            continue
        if os.path.isdir(d):
            print(f"partial run {p['name']}: starting it again", flush=True)
            shutil.rmtree(d)
        todo.append(p)
    print(f"{done_n}/{total} points already done, {len(todo)} to run, {jobs} at a time",
          flush=True)
    cost_left = sum(p["N"] * p["steps"] for p in todo)
    start, running, failed = time.time(), [], []
    env = dict(os.environ, OMP_NUM_THREADS="1")
    while todo or running:
        while todo and len(running) < jobs:
            p = todo.pop(0)
            d = os.path.join(runs, p["name"])
            os.makedirs(d)
            proc = subprocess.Popen(command(p, lmp, plugin, nice), cwd=d, env=env,
                                    stdout=subprocess.DEVNULL, stderr=open(os.path.join(d, "stderr"), "w"))
            running.append((proc, p, time.time()))
        time.sleep(1.0)
        for item in list(running):
            proc, p, t0 = item
            if proc.poll() is None:
                continue
            running.remove(item)
            d = os.path.join(runs, p["name"])
            wall = time.time() - t0
            if proc.returncode != 0 or not finished_log(os.path.join(d, "log.lammps")):
                failed.append(p["name"])
                print(f"FAILED {p['name']} (exit {proc.returncode}): see {d}/log.lammps", flush=True)
                continue
            with open(os.path.join(d, "done.json"), "w") as f:
                json.dump(dict(point=p, wall_seconds=wall, command=command(p, lmp, plugin, nice)), f)
            done_n += 1
            done_cost += p["N"] * p["steps"]
            elapsed = time.time() - start
            eta = elapsed * (cost_left - done_cost) / done_cost if done_cost else 0.0
            print(f"[{done_n:3d}/{total}] {p['name']} in {wall:.0f} s | elapsed {hms(elapsed)} | "
                  f"ETA {hms(eta)}", flush=True)
    return failed


def finished_log(path):
    if not os.path.exists(path):
        return False
    with open(path) as f:
        text = f.read()
    return "Total wall time" in text and "ERROR" not in text


COLUMNS = summarize.SERIES[:-1] + ["D_x", "xi"]


def collect(pts, runs):
    """CSV rows: the seeds of each (regime, phi, rate, hmax) combined."""
    groups = {}
    for p in pts:
        if p["kind"] != "flow":
            continue
        d = os.path.join(runs, p["name"])
        if not os.path.exists(os.path.join(d, "done.json")):
            continue
        with open(os.path.join(d, "done.json")) as f:
            wall = json.load(f)["wall_seconds"]
        s = summarize.summarize(d, "point", p["discard"])
        key = (p["regime"], p["phi"], p["rate"], p["hmax"])
        groups.setdefault(key, []).append((p, s, wall))
    rows = []
    for key in sorted(groups):
        items = groups[key]
        p = items[0][0]
        row = dict(regime=p["regime"], set=p["set"], phi=p["phi"], gdot_over_gdot0=p["rate"],
                   St=p["St"], hmax=p["hmax"], N=p["N"], seeds=len(items), strain=p["strain"],
                   discard=p["discard"])
        for c in COLUMNS:
            means = [s[c][0] for _, s, _ in items]
            ses = [s[c][1] for _, s, _ in items]
            n = len(items)
            mean = sum(means) / n
            if n >= 3:
                se = (sum((m - mean) ** 2 for m in means) / (n - 1)) ** 0.5 / n ** 0.5
            else:
                se = sum(e * e for e in ses) ** 0.5 / n
            row[c], row[c + "_se"] = mean, se
        row["max_overlap"] = max(s["max_overlap"][0] for _, s, _ in items)
        row["core_hours_per_strain"] = sum(w for _, _, w in items) / len(items) / 3600 / p["strain"]
        rows.append(row)
    return rows


def span(pts, runs):
    """The study's wall time over all invocations: first start to last finish of its
    points, and the core time they took."""
    starts, ends, core = [], [], 0.0
    for p in pts:
        done = os.path.join(runs, p["name"], "done.json")
        if os.path.exists(done):
            with open(done) as f:
                wall = json.load(f)["wall_seconds"]
            ends.append(os.path.getmtime(done))
            starts.append(ends[-1] - wall)
            core += wall
    if not ends:
        return "no point finished"
    stamp = lambda t: time.strftime("%H:%M:%S UTC", time.gmtime(t))    # noqa: E731
    return (f"study span: {stamp(min(starts))} to {stamp(max(ends))} = "
            f"{hms(max(ends) - min(starts))} wall, {core / 3600:.3g} core-hours in the points")


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--study", choices=STUDIES, default="reduced")
    ap.add_argument("--jobs", type=int, default=2, help="points run at once (one core each)")
    ap.add_argument("--only", default="a,b,c,hmax,constraint2d",
                    help="comma list of a, b, c, hmax, constraint2d")
    ap.add_argument("--runs", help="folder of the runs (default runs_STUDY here)")
    ap.add_argument("--csv", help="output CSV (default results_STUDY.csv here)")
    ap.add_argument("--lmp", default=os.path.join(REPO, "build", "lmp"))
    ap.add_argument("--plugin", default=os.path.join(REPO, "build", "lubricateclmplugin.so"))
    ap.add_argument("--nice", type=int, default=10)
    ap.add_argument("--dry-run", action="store_true",
                    help="list the points and their cost at --speed, run nothing")
    ap.add_argument("--speed", type=float, default=3.0,
                    help="Matom-step/s of one core, for --dry-run's core-hours (default 3)")
    ap.add_argument("--no-run", action="store_true",
                    help="only summarise the points finished so far into the CSV")
    args = ap.parse_args()

    study = STUDIES[args.study]
    pts = points_of(study, args.only.split(","), read_sets(PARAMS))
    runs = os.path.abspath(args.runs or os.path.join(HERE, f"runs_{args.study}"))
    out_csv = args.csv or os.path.join(HERE, f"results_{args.study}.csv")
    if args.dry_run:
        hours = lambda n: n / (args.speed * 1e6) / 3600    # noqa: E731
        for p in pts:
            cost = p["N"] * p["steps"]
            print(f"{p['name']:40s} {p['steps']:9d} steps  {cost:.3g} atom-steps  "
                  f"{hours(cost):.3g} core-h ({hours(cost) / p.get('strain', 3.0):.3g} per strain)")
        total = sum(p["N"] * p["steps"] for p in pts)
        print(f"{len(pts)} points, {total:.3g} atom-steps, {hours(total):.4g} core-hours at "
              f"{args.speed} Matom-step/s")
        return
    for f in (args.lmp, args.plugin):
        if not os.path.exists(f):
            sys.exit(f"run_study.py: {f} not found (build first: scripts/build.sh)")
    os.makedirs(runs, exist_ok=True)
    t0 = time.time()
    revision = subprocess.run(["git", "-C", REPO, "describe", "--always", "--dirty"],
                              capture_output=True, text=True).stdout.strip() or "unknown"
    failed = [] if args.no_run else run_all(pts, runs, args.jobs, args.lmp, args.plugin,
                                            args.nice)
    rows = collect(pts, runs)
    if rows:
        with open(out_csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0]))
            w.writeheader()
            for r in rows:
                w.writerow({k: (("%.6g" % v) if isinstance(v, float) else v) for k, v in r.items()})
        with open(os.path.splitext(out_csv)[0] + ".provenance.txt", "w") as f:
            f.write(f"command: {' '.join(sys.argv)}\n(from {os.getcwd()})\n"
                    f"git revision: {revision}\nlmp: {args.lmp}\n"
                    f"points: {len(pts)} ({len(rows)} CSV rows), failed: {len(failed)}\n"
                    f"wall time of this invocation: {hms(time.time() - t0)}\n"
                    f"{span(pts, runs)}\n"
                    f"finished: {time.strftime('%Y-%m-%d %H:%M:%S UTC', time.gmtime())}\n")
        print(f"wrote {out_csv} ({len(rows)} rows) after {hms(time.time() - t0)}")
    if failed:
        sys.exit(f"{len(failed)} points failed: {' '.join(failed)}")


if __name__ == "__main__":
    main()
