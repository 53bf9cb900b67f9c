#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
"""force_pdf.py recovers a known distribution: contact forces drawn from the seed's
PDF with b = 0.75, c = 1.5 (fixed seed), written as a dump local file."""
import math
import os
import sys
import tempfile

try:
    import numpy as np
except ModuleNotFoundError as missing:    # Debian: python3-numpy, python3-scipy, python3-matplotlib
    sys.exit(f"{os.path.basename(sys.argv[0])}: needs the Python module '{missing.name}' "
             "(Debian: apt-get install python3-numpy python3-scipy python3-matplotlib, "
             "or scripts/install-deps.sh)")

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "examples", "analysis"))
import force_pdf  # noqa: E402

B, C, P, D = 0.75, 1.5, 2.0, 1.0


def sample(n, rng):
    # rejection sampling from exp(-c theta) (the envelope, since 1 - b e^{-t^2} <= 1)
    out = []
    while len(out) < n:
        t = rng.exponential(1.0 / C, size=n)
        keep = rng.random(n) < (1 - B * np.exp(-t ** 2))
        out.extend(t[keep])
    return np.array(out[:n])


def main():
    rng = np.random.default_rng(20161)
    theta = sample(60000, rng)
    # split |F_c| into normal and tangential parts at random angles
    angle = rng.random(theta.size) * 0.5 * math.pi
    fmag = theta * P * D ** 2
    fn, ft = fmag * np.cos(angle), fmag * np.sin(angle)
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "forces.dump")
        with open(path, "w") as fh:
            fh.write("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ENTRIES\n%d\n" % theta.size)
            fh.write("ITEM: BOX BOUNDS pp pp pp\n0 1\n0 1\n0 1\nITEM: ENTRIES c_p[1] c_p[2]\n")
            for a, b in zip(fn, ft):
                fh.write(f"{a:.10g} {b:.10g}\n")
        rows = force_pdf.read_dump_local(path)
    got = np.hypot(rows[:, 0], rows[:, 1]) / (P * D ** 2)
    b, c, err, _, _ = force_pdf.fit(got)
    print(f"b {b:.4f} +- {err[0]:.4f} (true {B}), c {c:.4f} +- {err[1]:.4f} (true {C})")
    assert abs(b - B) < 4 * err[0] + 0.02, "b not recovered"
    assert abs(c - C) < 4 * err[1] + 0.02, "c not recovered"
    # the closed-form tail against direct numerical integration of the PDF
    t = np.linspace(0.8, 40.0, 400001)
    numeric = np.trapz(force_pdf.pdf(t, B, C), t)
    assert abs(force_pdf.tail(0.8, B, C) - numeric) < 1e-7, "tail integral"
    assert abs(force_pdf.tail(0.0, B, C) - 1.0) < 1e-12, "normalisation"
    # and against the counted fraction of the sample
    assert abs(force_pdf.tail(0.8, B, C) - np.mean(got > 0.8)) < 0.01
    print("force_pdf: distribution recovered")
    return 0


if __name__ == "__main__":
    sys.exit(main())
