#!/usr/bin/env python3
# lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
# SPDX-License-Identifier: GPL-2.0-only
"""Reruns an example at its short CI setting and compares its thermo output with the
example's reference log (log.<date>.<name>.g++.<ranks>).

    compare_thermo.py --ref LOG --ranks N --workdir DIR [--mpiexec mpiexec] -- lmp -in ... -var ...

Every run's thermo table (the lines from "Step ..." to "Loop time") must have the same
columns and rows as the reference, and every value must agree within
    |x - x_ref| <= RTOL |x_ref| + ATOL * S,
RTOL = 2e-4, ATOL = 1e-4, S the column's steady-state scale in that run: the largest
|x_ref| over the rows after the first (step 0 of a sheared run is the start-up
transient, often ten times the steady value, and would hide a shift of the steady
state; a one-row run uses its row). Why: the examples print thermo with 5 significant
digits (in.measure: %11.5g), and a rerun on another compiler or with other
optimisation differs from the reference only by round-off, which over these few
hundred to two thousand steps stays far below the printed precision; a value can
still round to the other side of its last digit, hence one unit in the 5th digit
(1e-4 relative) with a factor 2 of margin. The ATOL part covers values that cross
zero (the fluid stress) or start at zero (Z_frictional). A shift of 0.1 % of one
column after step 0 fails (tests/examples/test_compare_thermo.py checks it); a
change of the physics moves eta_r by percents.

Round-off values: a value whose reference and rerun are both below FLOOR = 1e-7 in
magnitude (a minimum gap of -5e-10 after packing, the contact stress of a packing
without contacts, -2e-8) is round-off, not a measurement: it passes whatever its
digits. The examples run in LJ units with lengths of order 1, so 1e-7 is far
below every quantity they report.

Every run that takes steps must print at least MIN_ROWS = 10 thermo rows, in the
reference and in the rerun: a comparison of two or three rows checks the start and
the end and nothing between (a `run 0` prints its one row).

    compare_thermo.py --write --ref LOG ...   (re)writes the reference instead
"""

import argparse
import os
import shutil
import subprocess
import sys

RTOL = 2e-4
ATOL = 1e-4
FLOOR = 1e-7
MIN_ROWS = 10


def steady_scale(rows, k):
    """Largest |value| of column k over the rows after the first (all rows if only one)."""
    steady = rows[1:] if len(rows) > 1 else rows
    return max(abs(row[k]) for row in steady)


def thermo_tables(path):
    """[(columns, rows)] of every run in a LAMMPS log."""
    tables, cols, rows = [], None, []
    with open(path) as f:
        for line in f:
            words = line.split()
            if words and words[0] == "Step" and cols is None:
                cols, rows = words, []
            elif cols is not None and line.startswith("Loop time"):
                tables.append((cols, rows))
                cols = None
            elif cols is not None and words:
                try:
                    rows.append([float(w) for w in words])
                except ValueError:    # a warning inside the table
                    continue
    return tables


def too_few_rows(tables, what):
    """A problem for every run that takes steps but prints fewer than MIN_ROWS rows."""
    return [f"{what}, run {t}: {len(rows)} thermo rows for steps {int(rows[0][0])}-"
            f"{int(rows[-1][0])}, fewer than {MIN_ROWS} (lower the thermo interval)"
            for t, (cols, rows) in enumerate(tables)
            if rows and rows[-1][0] != rows[0][0] and len(rows) < MIN_ROWS]


def compare(ref, new):
    problems = too_few_rows(ref, "reference") + too_few_rows(new, "rerun")
    if len(ref) != len(new):
        return problems + [f"{len(new)} thermo tables, reference has {len(ref)}"]
    for t, ((rc, rr), (nc, nr)) in enumerate(zip(ref, new)):
        if rc != nc:
            problems.append(f"run {t}: columns {nc} differ from the reference {rc}")
            continue
        if len(rr) != len(nr):
            problems.append(f"run {t}: {len(nr)} rows, reference has {len(rr)}")
            continue
        for k, name in enumerate(rc):
            scale = steady_scale(rr, k)
            for rrow, nrow in zip(rr, nr):
                a, b = nrow[k], rrow[k]
                if abs(a) < FLOOR and abs(b) < FLOOR:
                    continue
                if not abs(a - b) <= RTOL * abs(b) + ATOL * scale:
                    problems.append(f"run {t}, step {int(rrow[0])}, {name}: {a:.6g} vs "
                                    f"reference {b:.6g}")
    return problems


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--ref", required=True)
    ap.add_argument("--ranks", type=int, required=True)
    ap.add_argument("--workdir", required=True, help="folder to run in (emptied first)")
    ap.add_argument("--copy", nargs="*", default=[], help="files copied into the folder first")
    ap.add_argument("--mpiexec", default="mpiexec")
    ap.add_argument("--preload", help="LD_PRELOAD for the ranks (sanitizer builds)")
    ap.add_argument("--write", action="store_true", help="write the reference log instead")
    ap.add_argument("command", nargs=argparse.REMAINDER)
    args = ap.parse_args()
    cmd = args.command[1:] if args.command[:1] == ["--"] else args.command

    shutil.rmtree(args.workdir, ignore_errors=True)
    os.makedirs(args.workdir)
    for f in args.copy:
        shutil.copy(f, args.workdir)
    log = os.path.join(args.workdir, "log.lammps")
    preload = ["-x", f"LD_PRELOAD={args.preload}"] if args.preload else []
    full = [args.mpiexec, "-np", str(args.ranks)] + preload + cmd + ["-log", log, "-screen", "none"]
    done = subprocess.run(full, cwd=args.workdir, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"FAILED: {' '.join(full)}\n{done.stdout[-3000:]}\n{done.stderr[-3000:]}")
    with open(log) as f:
        text = f.read()
    if "ERROR" in text or "nan" in text.lower().split():
        sys.exit(f"the run reported an error or NaN: see {log}")
    if args.write:
        short = too_few_rows(thermo_tables(log), "new reference")
        if short:
            sys.exit("\n".join(short))
        shutil.copy(log, args.ref)
        print(f"wrote {args.ref}")
        return
    ref, new = thermo_tables(args.ref), thermo_tables(log)
    if not ref:
        sys.exit(f"{args.ref}: no thermo table")
    problems = compare(ref, new)
    nvalues = sum(len(r) * len(c) for c, r in ref)
    if problems:
        print("\n".join(problems[:40]))
        sys.exit(f"{len(problems)} of {nvalues} thermo values differ from {args.ref}")
    print(f"{nvalues} thermo values in {len(ref)} runs agree with {os.path.basename(args.ref)} "
          f"(rtol {RTOL}, atol {ATOL} x steady column scale, floor {FLOOR})")


if __name__ == "__main__":
    main()
