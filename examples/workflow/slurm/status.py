#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
"""Snakemake cluster-status command of the Slurm profile: prints running, success or
failed for a Slurm job id. Asks squeue first (queued and running jobs), then scontrol
(jobs finished within MinJobAge), then sacct (where accounting is enabled); a job none
of them knows any more is reported failed (its output, done.json, is then missing, and
a rerun resubmits it).

    status.py JOBID
"""

import subprocess
import sys

RUNNING = {"PENDING", "CONFIGURING", "RUNNING", "COMPLETING", "SUSPENDED", "REQUEUED",
           "RESIZING", "SIGNALING", "STAGE_OUT", "REQUEUE_HOLD", "REQUEUE_FED", "RESV_DEL_HOLD",
           "STOPPED"}


def ask(cmd):
    try:
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=60)
    except (OSError, subprocess.TimeoutExpired):
        return None
    return r.stdout.strip() if r.returncode == 0 else None


def state_of(jobid):
    out = ask(["squeue", "-h", "-j", jobid, "-o", "%T"])
    if out:
        return out.split()[0]
    out = ask(["scontrol", "show", "job", "-o", jobid])
    if out:
        for word in out.split():
            if word.startswith("JobState="):
                return word.split("=", 1)[1]
    out = ask(["sacct", "-n", "-X", "-P", "-j", jobid, "-o", "State"])
    if out:
        return out.split()[0].split("|")[0]
    return None


def main():
    jobid = sys.argv[1].split(";")[0]    # --parsable may print "id;cluster"
    state = state_of(jobid)
    if state is None:
        print("failed")
    elif state == "COMPLETED":
        print("success")
    elif state.rstrip("+") in RUNNING:
        print("running")
    else:                                # FAILED, CANCELLED, TIMEOUT, NODE_FAIL, OUT_OF_MEMORY...
        print("failed")


if __name__ == "__main__":
    main()
