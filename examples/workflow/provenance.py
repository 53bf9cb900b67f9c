#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
"""Provenance of a study, shared by the workflows (examples/*/Snakefile): the git
revision of the checkout, the LAMMPS version of the binary, the plugin version (the
file VERSION) and
a record file written beside a study's CSV.

    provenance.py [--lmp build/lmp]      # prints the three versions
"""

import argparse
import json
import os
import re
import socket
import subprocess
import time

REPO = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))


def plugin_version(repo=REPO):
    """The plugin's version: the file VERSION of the checkout (what the plugin prints when
    it loads and CMakeLists.txt builds with)."""
    try:
        with open(os.path.join(repo, "VERSION")) as f:
            v = f.read().strip()
    except OSError:
        return "unknown"
    return v if re.match(r"^[0-9][0-9.]*$", v) else "unknown"


def git_revision(repo=REPO):
    """`git describe --always --dirty` of the checkout ("unknown" outside git)."""
    try:
        out = subprocess.run(["git", "-C", repo, "describe", "--always", "--dirty"],
                             capture_output=True, text=True, timeout=30).stdout.strip()
    except (OSError, subprocess.TimeoutExpired):
        out = ""
    return out or "unknown"


def lammps_version_of_log(path):
    """The version a LAMMPS log starts with: 'LAMMPS (4 Feb 2025)' -> '4 Feb 2025'."""
    try:
        with open(path) as f:
            for line in f:
                m = re.match(r"LAMMPS \((.*)\)", line)
                if m:
                    return m.group(1)
    except OSError:
        pass
    return "unknown"


def lammps_version(lmp):
    """The version `lmp -h` prints ('4 Feb 2025 - Update 1' -> as printed)."""
    try:
        out = subprocess.run([lmp, "-h"], capture_output=True, text=True, timeout=60,
                             env=dict(os.environ, OMP_NUM_THREADS="1")).stdout
    except (OSError, subprocess.TimeoutExpired):
        return "unknown"
    m = re.search(r"Large-scale Atomic/Molecular Massively Parallel Simulator - (.*)", out)
    return m.group(1).strip() if m else "unknown"


def hms(seconds):
    seconds = int(round(seconds))
    return f"{seconds // 3600}h{seconds % 3600 // 60:02d}m{seconds % 60:02d}s"


def write(path, study, lmp, points, extra=()):
    """The provenance file beside a CSV. points: [(name, done.json dict)] of the finished
    points; each done.json has wall_seconds, finished (epoch), host, lammps_version."""
    lines = [f"study: {study}",
             f"git revision: {git_revision()}",
             f"LAMMPS version: {lammps_version(lmp)} ({lmp})",
             f"plugin version: {plugin_version()} (lubricate/clm, file VERSION)",
             f"written: {time.strftime('%Y-%m-%d %H:%M:%S UTC', time.gmtime())} on "
             f"{socket.gethostname()}"]
    lines += list(extra)
    if points:
        starts = [d["finished"] - d["wall_seconds"] for _, d in points]
        ends = [d["finished"] for _, d in points]
        core = sum(d["wall_seconds"] * d.get("ranks", 1) for _, d in points)
        stamp = lambda t: time.strftime("%Y-%m-%d %H:%M:%S UTC", time.gmtime(t))  # noqa: E731
        lines += [f"points: {len(points)}, first start {stamp(min(starts))}, last finish "
                  f"{stamp(max(ends))} (span {hms(max(ends) - min(starts))}), "
                  f"{core / 3600:.3g} core-hours in the points",
                  "",
                  "point  wall_seconds  ranks  host  lammps_version  git_revision  finished"]
        for name, d in sorted(points):
            lines.append(f"{name}  {d['wall_seconds']:.1f}  {d.get('ranks', 1)}  "
                         f"{d.get('host', '?')}  {d.get('lammps_version', '?')!r}  "
                         f"{d.get('git_revision', '?')}  {stamp(d['finished'])}")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--lmp", default=os.path.join(REPO, "build", "lmp"))
    args = ap.parse_args()
    print(json.dumps(dict(git_revision=git_revision(), lammps_version=lammps_version(args.lmp),
                          plugin_version=plugin_version()), indent=1))


if __name__ == "__main__":
    main()
