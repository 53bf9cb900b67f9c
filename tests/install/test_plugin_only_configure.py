#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# The plugin-only build (-DLUBECLM_PLUGIN_ONLY=ON) against an installed LAMMPS: this build's
# own LAMMPS, installed with `cmake --install --component Unspecified` (LAMMPS's own install
# rules) into a temporary prefix, configures with the matching source tree (and finds its
# packages), and fails at configure time, with a message naming the problem, for headers of
# another version (a fake source tree), no source tree, or no installed LAMMPS.
#   usage: test_plugin_only_configure.py --build DIR --source REPO --lammps-source DIR --work DIR
import argparse
import os
import pathlib
import shutil
import subprocess
import sys


def configure(repo, build, *args):
    shutil.rmtree(build, ignore_errors=True)
    r = subprocess.run(["cmake", "-S", str(repo), "-B", str(build), "-DLUBECLM_PLUGIN_ONLY=ON",
                        "-DBUILD_TESTING=OFF", *args], capture_output=True, text=True)
    return r.returncode, r.stdout + r.stderr


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--build", required=True)
    p.add_argument("--source", required=True)
    p.add_argument("--lammps-source", required=True)
    p.add_argument("--work", required=True)
    a = p.parse_args()
    work = pathlib.Path(a.work)
    shutil.rmtree(work, ignore_errors=True)
    prefix = work / "lammps"
    subprocess.run(["cmake", "--install", a.build, "--prefix", str(prefix), "--component",
                    "Unspecified"], check=True, stdout=subprocess.DEVNULL)
    problems = []

    rc, out = configure(a.source, work / "ok", f"-DLAMMPS_DIR={prefix}",
                        f"-DLAMMPS_SOURCE_DIR={a.lammps_source}")
    if rc != 0 or "LAMMPS packages:" not in out or "GRANULAR" not in out:
        problems.append(f"matching install and source: exit {rc}\n{out[-2500:]}")

    fake = work / "fake-lammps"
    (fake / "src").mkdir(parents=True)
    (fake / "src/version.h").write_text('#define LAMMPS_VERSION "1 Jan 2020"\n')
    (fake / "src/lammpsplugin.h").write_text("\n")
    cases = [
        ("headers of another version", [f"-DLAMMPS_DIR={prefix}", f"-DLAMMPS_SOURCE_DIR={fake}"],
         "version mismatch"),
        ("no source tree", [f"-DLAMMPS_DIR={prefix}"], "give the LAMMPS source tree"),
        ("no installed LAMMPS", [f"-DLAMMPS_DIR={work / 'nowhere'}",
                                 f"-DLAMMPS_SOURCE_DIR={a.lammps_source}"],
         "no installed LAMMPS found"),
    ]
    for name, args, message in cases:
        rc, out = configure(a.source, work / "fail", *args)
        flat = " ".join(out.split())
        if rc == 0 or message not in flat:
            problems.append(f"{name}: exit {rc}, no '{message}'\n{out[-2500:]}")
    for pr in problems:
        print("FAIL:", pr)
    print(f"test_plugin_only_configure: {1 + len(cases)} configurations, {len(problems)} problem(s)")
    if not problems:
        shutil.rmtree(work, ignore_errors=True)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
