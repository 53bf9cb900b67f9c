#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# scripts/install-deps.sh --auto (what scripts/build.sh runs) installs nothing where there is no
# apt, says what the build needs (valgrind included) and succeeds; LUBECLM_NO_DEPS=1 opts out;
# called directly without apt it fails with the same list. (No package is installed here: on
# this machine every package is present, or apt is hidden from the script.)
#   usage: test_install_deps.py <repository top folder>
import os
import pathlib
import subprocess
import sys


def run(top, *args, env):
    return subprocess.run(["/bin/bash", str(top / "scripts/install-deps.sh"), *args],
                          env=env, capture_output=True, text=True, timeout=60)


def main():
    top = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".").resolve()
    no_apt = {"PATH": "/nonexistent"}              # neither apt-get nor dpkg-query
    problems = []
    r = run(top, "--auto", env=no_apt)
    if r.returncode != 0 or "no apt on this machine: nothing installed" not in r.stdout \
            or "valgrind" not in r.stdout or "Use with your own LAMMPS" not in r.stdout:
        problems.append(f"--auto without apt: exit {r.returncode}, {r.stdout!r} {r.stderr!r}")
    r = run(top, "--auto", env=dict(os.environ, LUBECLM_NO_DEPS="1"))
    if r.returncode != 0 or "LUBECLM_NO_DEPS=1: not installing" not in r.stdout:
        problems.append(f"--auto with LUBECLM_NO_DEPS=1: exit {r.returncode}, {r.stdout!r}")
    r = run(top, env=no_apt)
    if r.returncode == 0 or "install the packages yourself" not in r.stderr:
        problems.append(f"without apt, not --auto: exit {r.returncode}, {r.stderr!r}")
    build = (top / "scripts/build.sh").read_text()
    if "install-deps.sh --auto" not in build:
        problems.append("scripts/build.sh does not run install-deps.sh --auto")
    for p in problems:
        print("FAIL:", p)
    print(f"test_install_deps: {len(problems)} problem(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
