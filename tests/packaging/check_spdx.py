#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# Every source file of the repository (C++, CMake, shell, Python, LAMMPS inputs excepted) has an
# SPDX-License-Identifier line in its first lines, GPL-2.0-only like LICENSE.
#   usage: check_spdx.py <repository top folder>
import pathlib
import subprocess
import sys

LINE = "SPDX-License-Identifier: GPL-2.0-only"
SUFFIXES = {".cpp", ".h", ".py", ".sh", ".cmake"}
PENDING = set()    # files exempted while another branch rewrites them (none now)


def main():
    top = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".")
    try:
        files = subprocess.run(["git", "-C", str(top), "ls-files"], check=True,
                               capture_output=True, text=True).stdout.split()
    except (OSError, subprocess.CalledProcessError):      # not a git checkout: every file
        files = [str(p.relative_to(top)) for p in top.rglob("*") if p.is_file()
                 and not any(part.startswith((".", "build")) for part in p.relative_to(top).parts)]
    missing = []
    for name in sorted(files):
        path = top / name
        if name in PENDING or not path.is_file():
            continue
        if path.suffix in SUFFIXES or path.name == "CMakeLists.txt" or name == ".ci/run":
            head = path.read_text(errors="replace").splitlines()[:12]
            if not any(LINE in line for line in head):
                missing.append(name)
    for name in missing:
        print("no SPDX line:", name)
    print(f"check_spdx: {len(missing)} file(s) without '{LINE}'")
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(main())
