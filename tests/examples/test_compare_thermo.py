#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
"""The reference-log comparer (compare_thermo.py) must flag small changes of the steady state:
for every reference log of the examples, each column of the last run shifted by 0.1 % on
every row after step 0 (and a single row shifted by 0.1 %) is reported, while the
unperturbed log and values changed below the printed precision pass; round-off values
below the floor pass whatever their digits; a run with steps but fewer than 10 thermo rows
is flagged, a one-row `run 0` is not.

    test_compare_thermo.py compare_thermo.py EXAMPLES_DIR
"""

import copy
import glob
import importlib.util
import os
import sys


def load(path):
    spec = importlib.util.spec_from_file_location("compare_thermo", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def perturbed(tables, t, k, factor, rows=None):
    out = copy.deepcopy(tables)
    cols, rr = out[t]
    for i, row in enumerate(rr):
        if i == 0:
            continue
        if rows is None or i in rows:
            row[k] *= factor
    return out


def main():
    ct = load(sys.argv[1])
    logs = sorted(glob.glob(os.path.join(sys.argv[2], "*", "log.*.g++.[12]")))
    assert logs, "no reference logs found"
    failures, checked = [], 0
    for log in logs:
        ref = ct.thermo_tables(log)
        name = os.path.basename(log)
        if ct.compare(ref, ref):
            failures.append(f"{name}: the log does not agree with itself")
        t = len(ref) - 1    # the sheared run
        cols, rows = ref[t]
        if len(rows) < 2:
            failures.append(f"{name}: the last run has {len(rows)} rows")
            continue
        for k, col in enumerate(cols):
            if col == "Step":
                continue
            after = [abs(r[k]) for r in rows[1:]]
            if max(after) < ct.FLOOR:
                continue    # a column that is zero or round-off after step 0
            checked += 1
            # 0.1 % on every row after step 0
            if not ct.compare(ref, perturbed(ref, t, k, 1.001)):
                failures.append(f"{name}: 0.1 % shift of {col} after step 0 passes")
            # 0.1 % on the one row where the column is largest after step 0
            big = 1 + after.index(max(after))
            if not ct.compare(ref, perturbed(ref, t, k, 1.001, rows={big})):
                failures.append(f"{name}: 0.1 % change of {col} at one row passes")
            # a change below the printed precision (1e-6 relative) passes
            if ct.compare(ref, perturbed(ref, t, k, 1 + 1e-6)):
                failures.append(f"{name}: a 1e-6 relative change of {col} fails")
    def table(col, values):    # one run, a row every 100 steps
        return [(["Step", col], [[100 * i, v] for i, v in enumerate(values)])]
    # round-off values pass; a value above the floor does not
    gap = table("gap", [-5.5e-10] + [3e-12] * 10)
    if ct.compare(gap, table("gap", [-4e-13] + [-8e-11] * 10)):
        failures.append("round-off values below the floor were flagged")
    if not ct.compare(gap, table("gap", [-5.5e-10] + [3e-12] * 9 + [1e-3])):
        failures.append("a value above the floor was not compared")
    # the steady-state scale, not the step-0 peak: 382 at step 0, ~36 after
    peak = table("eta", [382.87] + [34.797, 36.892] * 5)
    if not ct.compare(peak, perturbed(peak, 0, 1, 1.002)):
        failures.append("a 0.2 % shift after a large step-0 transient passes")
    # at least 10 rows per run that takes steps, in the reference and in the rerun
    short = table("eta", [382.87, 34.797, 36.892])
    if not ct.compare(short, short):
        failures.append("a run with steps and only 3 thermo rows passes")
    if not ct.compare(peak, [(c, r[:9]) for c, r in peak]):
        failures.append("a rerun with 9 of the reference's 11 rows passes")
    single = table("gap", [-5.5e-10])
    if ct.compare(single, single):
        failures.append("a one-row run 0 is flagged")
    if checked < 20:
        failures.append(f"only {checked} columns checked")
    if failures:
        print("\n".join(failures))
        sys.exit(f"{len(failures)} failures")
    print(f"compare_thermo.py flags 0.1 % shifts of {checked} columns in {len(logs)} logs")


if __name__ == "__main__":
    main()
