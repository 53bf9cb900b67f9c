#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
"""Run one point of a study (one LAMMPS run) for the workflows (examples/*/Snakefile).

    run_point.py --dir RUNS/NAME [--ranks 1] [--nice 10] [--cost ATOM_STEPS]
                 [--point JSON] [--progress RUNS TOTAL_POINTS TOTAL_COST] -- lmp -in ... -var ...

The folder is emptied first (what a partial, interrupted run left), LAMMPS runs in it
with OMP_NUM_THREADS=1 (under `mpirun -np RANKS` when RANKS > 1; --launcher changes
that, e.g. "srun -n {ranks}"), and only when it finished cleanly (exit 0, "Total wall
time" in log.lammps, no ERROR) is done.json written: the point, the wall time, the
host, the LAMMPS version of the log, the git revision and plugin version. done.json is
the output the workflow tracks: a point with it is finished and never rerun.

--progress prints one line per finished point: done/total, elapsed time of this
invocation (CLM_STUDY_START, set by the workflow) and an ETA weighted by atom-steps.
"""

import argparse
import glob
import json
import os
import shlex
import shutil
import socket
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import provenance  # noqa: E402


def finished_log(path):
    if not os.path.exists(path):
        return False
    with open(path, errors="replace") as f:
        text = f.read()
    return "Total wall time" in text and "ERROR" not in text


def progress(runs, total_points, total_cost, name, wall):
    start = float(os.environ.get("CLM_STUDY_START", "0") or 0)
    done_n, done_cost, done_cost_now = 0, 0.0, 0.0
    for path in glob.glob(os.path.join(runs, "*", "done.json")):
        try:
            with open(path) as f:
                d = json.load(f)
        except (OSError, ValueError):
            continue
        done_n += 1
        done_cost += d.get("cost", 0.0)
        if start and d.get("finished", 0) >= start:
            done_cost_now += d.get("cost", 0.0)
    line = f"[{done_n:3d}/{total_points}] {name} in {wall:.0f} s"
    if start:
        elapsed = time.time() - start
        eta = elapsed * max(total_cost - done_cost, 0.0) / done_cost_now if done_cost_now else 0.0
        line += f" | elapsed {provenance.hms(elapsed)} | ETA {provenance.hms(eta)}"
    print(line, flush=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dir", required=True)
    ap.add_argument("--ranks", type=int, default=1)
    ap.add_argument("--launcher", default="mpirun -np {ranks}",
                    help="MPI launcher for RANKS > 1 (default: mpirun -np {ranks})")
    ap.add_argument("--nice", type=int, default=10)
    ap.add_argument("--cost", type=float, default=0.0, help="atom-steps of the point")
    ap.add_argument("--point", default="{}", help="the point's definition (JSON)")
    ap.add_argument("--progress", nargs=3, metavar=("RUNS", "TOTAL_POINTS", "TOTAL_COST"))
    ap.add_argument("command", nargs=argparse.REMAINDER)
    args = ap.parse_args()
    cmd = args.command[1:] if args.command[:1] == ["--"] else args.command
    if not cmd:
        ap.error("no command after --")

    d = os.path.abspath(args.dir)
    name = os.path.basename(d)
    if os.path.isdir(d) and os.listdir(d):
        print(f"partial run {name}: starting it again", flush=True)
        shutil.rmtree(d)
    os.makedirs(d, exist_ok=True)
    launch = shlex.split(args.launcher.format(ranks=args.ranks)) if args.ranks > 1 else []
    full = (["nice", "-n", str(args.nice)] if args.nice else []) + launch + cmd
    env = dict(os.environ, OMP_NUM_THREADS="1")
    t0 = time.time()
    with open(os.path.join(d, "stderr"), "w") as err:
        rc = subprocess.call(full, cwd=d, env=env, stdout=subprocess.DEVNULL, stderr=err)
    wall = time.time() - t0
    log = os.path.join(d, "log.lammps")
    if rc != 0 or not finished_log(log):
        sys.exit(f"FAILED {name} (exit {rc}): see {log} and {d}/stderr")
    record = dict(point=json.loads(args.point), wall_seconds=wall, finished=time.time(),
                  ranks=args.ranks, cost=args.cost, host=socket.gethostname(),
                  slurm_job=os.environ.get("SLURM_JOB_ID"),
                  lammps_version=provenance.lammps_version_of_log(log),
                  git_revision=provenance.git_revision(),
                  plugin_version=provenance.plugin_version(), command=full)
    tmp = os.path.join(d, "done.json.tmp")
    with open(tmp, "w") as f:
        json.dump(record, f, indent=1)
    os.replace(tmp, os.path.join(d, "done.json"))
    if args.progress:
        runs, total_points, total_cost = args.progress
        progress(runs, int(total_points), float(total_cost), name, wall)


if __name__ == "__main__":
    main()
