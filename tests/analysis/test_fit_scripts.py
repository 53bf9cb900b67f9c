#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# The analysis scripts of examples/analysis recover known parameters from
# synthetic files in the formats that fix ave/time writes.
#   usage: test_fit_scripts.py <examples/analysis folder>

import os
import re
import subprocess
import sys
import tempfile

try:
    import numpy as np
except ModuleNotFoundError as missing:    # Debian: python3-numpy, python3-scipy, python3-matplotlib
    sys.exit(f"{os.path.basename(sys.argv[0])}: needs the Python module '{missing.name}' "
             "(Debian: apt-get install python3-numpy python3-scipy python3-matplotlib, "
             "or scripts/install-deps.sh)")

scripts = sys.argv[1]


def run(script, *args):
    return subprocess.run([sys.executable, os.path.join(scripts, script), *args],
                          check=True, capture_output=True, text=True).stdout


def number_after(label, text):
    return float(re.search(label + r"\s*=\s*([-+0-9.eE]+)", text).group(1))


def test_vcorr_fit(folder):
    # two blocks of c(r) = 0.3 exp(-r/1.7) with +-2% noise of opposite sign
    # (it cancels in the pair-weighted mean), an empty bin, a negative bin
    k, xi, nbins = 0.3, 1.7, 20
    r = (np.arange(nbins) + 0.5) * 0.25
    exact = k * np.exp(-r / xi)
    noise = 0.02 * np.where(np.arange(nbins) % 2, 1.0, -1.0)
    path = os.path.join(folder, "vcorr.dat")
    with open(path, "w") as f:
        f.write("# Time-averaged data for fix vcout\n# TimeStep Number-of-rows\n"
                "# Row c_vc[1] c_vc[2] c_vc[3]\n")
        for step, sign in ((1000, 1.0), (2000, -1.0)):
            f.write(f"{step} {nbins}\n")
            for b in range(nbins):
                pairs = 0 if b < 2 else 100
                c = 0.0 if b < 2 else exact[b] * (1 + sign * noise[b])
                if b == nbins - 1:
                    c = -0.01
                f.write(f"{b + 1} {r[b]} {c} {pairs}\n")
    out = run("vcorr_fit.py", path)
    assert abs(number_after("k", out) - k) < 1e-6 * k, out
    assert abs(number_after("xi", out) - xi) < 1e-6 * xi, out
    assert "bins fitted: 17" in out, out


def test_msd_fit(folder):
    # <dx^2> = 0.04 strain + 0.01 beyond strain 1, faster growth before
    strain = np.linspace(0.0, 5.0, 51)
    dx2 = np.where(strain >= 1.0, 0.04 * strain + 0.01, 0.05 * strain**2)
    path = os.path.join(folder, "msd.dat")
    with open(path, "w") as f:
        f.write("# Time-averaged data for fix msdout\n"
                "# TimeStep f_na[1] f_na[2] f_na[3] f_na[4]\n")
        for i, (s, m) in enumerate(zip(strain, dx2)):
            f.write(f"{100 * i} {m} {2 * m} {3 * m} {s}\n")
    out = run("msd_fit.py", path, "--discard", "1.0")
    assert abs(number_after("D_x", out) - 0.04) < 1e-9, out
    out = run("msd_fit.py", path, "--discard", "1.0", "--component", "z")
    assert abs(number_after("D_z", out) - 0.12) < 1e-9, out


with tempfile.TemporaryDirectory() as folder:
    test_vcorr_fit(folder)
    test_msd_fit(folder)
print("analysis scripts: ok")
