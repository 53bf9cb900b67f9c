#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# The project's Python scripts are run one way: `#!/usr/bin/env python3` (Debian's python3 with
# python3-numpy, python3-scipy, python3-matplotlib); a script that needs a missing module says
# which one and how to get it, instead of a traceback (checked with numpy, then matplotlib,
# made unimportable).
#   usage: check_python_scripts.py <repository top folder>
import pathlib
import subprocess
import sys

BLOCK = ("import runpy, sys\nsys.modules[{module!r}] = None\n"
         "sys.argv = [{path!r}, '--help']\nrunpy.run_path({path!r}, run_name='__main__')\n")


def main():
    top = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".")
    bad = []
    scripts = sorted(p for d in ("examples", "bench", "tests") for p in (top / d).rglob("*.py")
                     if "__pycache__" not in p.parts)
    checked = 0
    for path in scripts:
        text = path.read_text()
        if not text.startswith("#!/usr/bin/env python3\n"):
            bad.append(f"{path.relative_to(top)}: first line is not #!/usr/bin/env python3")
        # numpy, or matplotlib for a script that plots only (some import it lazily)
        for module in ("numpy",) if "\n    import numpy" in text else ("matplotlib",):
            if f"\n    import {module}" not in text:
                continue
            checked += 1
            r = subprocess.run([sys.executable, "-c", BLOCK.format(module=module, path=str(path.resolve()))],
                               capture_output=True, text=True, cwd=path.parent, timeout=120)
            if r.returncode == 0 or "Traceback" in r.stderr or \
                    "needs the Python module '" not in r.stderr:
                bad.append(f"{path.relative_to(top)} without {module}: exit {r.returncode}, "
                           f"stderr {r.stderr.strip()[-300:]!r}")
    for b in bad:
        print("FAIL:", b)
    print(f"check_python_scripts: {len(scripts)} scripts, {checked} missing-module runs, "
          f"{len(bad)} problem(s)")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
