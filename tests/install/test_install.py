#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-only
# `cmake --install` of the project (component lubricate-clm) into a temporary prefix gives the
# documented layout (README, "Use with your own LAMMPS"), and the installed example runs from
# there as a user runs it: plugin found through LAMMPS_PLUGIN_PATH, mpirun -np 2, short
# settings; it writes its per-atom and contact dumps and its restart file, and in.continue
# continues from that file (ending where one uninterrupted run of the same strain ends).
#   usage: test_install.py --build DIR --prefix DIR --lmp LMP --mpiexec MPIEXEC [--model]
import argparse
import os
import pathlib
import shutil
import subprocess
import sys


def fail(message):
    print("test_install: FAIL:", message)
    sys.exit(1)


def thermo_lines(log, header=None):
    """Thermo rows (step first) of every run in a LAMMPS log; the column names of each run
    are appended to `header` when a list is given."""
    rows, reading = [], False
    for line in log.read_text().splitlines():
        words = line.split()
        if words[:1] == ["Step"]:
            reading, rows = True, rows + [[]]
            if header is not None:
                header.append(words)
            continue
        if reading and words[:1] == ["Loop"]:
            reading = False
        elif reading and words and words[0].isdigit():
            rows[-1].append(words)
    return rows


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--build", required=True)
    p.add_argument("--prefix", required=True)
    p.add_argument("--lmp", required=True)
    p.add_argument("--mpiexec", required=True)
    p.add_argument("--source", required=True)
    p.add_argument("--model", action="store_true", help="lubeclm-model was built")
    a = p.parse_args()
    prefix = pathlib.Path(a.prefix)
    shutil.rmtree(prefix, ignore_errors=True)
    subprocess.run(["cmake", "--install", a.build, "--prefix", str(prefix),
                    "--component", "lubricate-clm"], check=True, stdout=subprocess.DEVNULL)
    version = pathlib.Path(a.source, "VERSION").read_text().strip()

    layout = ["lib/lubricate-clm/lubricateclmplugin.so",
              "share/lubricate-clm/potentials/ness_sun_2016.clm",
              "share/lubricate-clm/examples/shear/in.shear_phi0.55",
              "share/lubricate-clm/examples/shear/in.continue",
              "share/lubricate-clm/examples/analysis/force_pdf.py",
              "share/doc/lubricate-clm/README.md", "share/doc/lubricate-clm/CHANGELOG.md",
              "share/doc/lubricate-clm/LICENSE", "share/doc/lubricate-clm/pair_lubricate_clm.rst"]
    if a.model:
        layout.append("bin/lubeclm-model")
    for f in layout:
        if not (prefix / f).is_file():
            fail(f"{f} not installed")
    if a.model:
        out = subprocess.run([str(prefix / "bin/lubeclm-model"), "--version"], check=True,
                             capture_output=True, text=True).stdout
        if out.strip() != f"lubeclm-model {version} (lubricate/clm)":
            fail(f"lubeclm-model --version says {out!r}")

    work = prefix.parent / (prefix.name + "-run")
    shutil.rmtree(work, ignore_errors=True)
    shutil.copytree(prefix / "share/lubricate-clm/examples/shear", work)
    env = dict(os.environ, LAMMPS_PLUGIN_PATH=str(prefix / "lib/lubricate-clm"))

    def run(*args):
        r = subprocess.run([a.mpiexec, "-np", "2", a.lmp, *args], cwd=work, env=env,
                           capture_output=True, text=True)
        if r.returncode != 0:
            fail(f"{' '.join(args)} exited with {r.returncode}:\n{r.stdout[-3000:]}\n{r.stderr[-2000:]}")
        return r.stdout

    run("-in", "in.shear_phi0.55", "-var", "N", "300", "-var", "strain", "0.01", "-log", "first.log")
    log = (work / "first.log").read_text()
    if f"lubricate/clm {version} (compiled for LAMMPS" not in log:
        fail("the plugin did not load from LAMMPS_PLUGIN_PATH with its version line")
    atoms = (work / "atoms_phi0.55.dump").read_text().splitlines()
    header = "ITEM: ATOMS id type radius x y z vx vy vz omegax omegay omegaz fluid_xx"
    if not any(line.startswith(header) for line in atoms):
        fail("atoms_phi0.55.dump has no OVITO-readable header " + header)
    contacts = (work / "contact_forces.dump").read_text()
    if "ITEM: ENTRIES id1 id2 Fn Ft" not in contacts:
        fail("contact_forces.dump has no columns id1 id2 Fn Ft")
    if not (work / "restart.shear_phi0.55").is_file():
        fail("no restart file restart.shear_phi0.55")

    run("-in", "in.continue", "-var", "strain", "0.01", "-log", "continued.log")
    if not (work / "restart.shear_phi0.55.continued").is_file():
        fail("in.continue wrote no restart.shear_phi0.55.continued")
    first, continued = thermo_lines(work / "first.log"), thermo_lines(work / "continued.log")
    last, start, end = first[-1][-1], continued[-1][0], continued[-1][-1]
    if start[0] != last[0] or start[1] != last[1]:
        fail(f"the continued run starts at step/strain {start[:2]}, the first run ended at {last[:2]}")
    # the same strain in one run: the continuation follows it (to 1e-3: round-off after the
    # restart, which reorders the atoms, grows to ~1e-4 in 2000 steps); the contact counts
    # to one contact (2/N in Z, one contact's share in f): a contact whose normal force
    # sits at F_CL can switch class on round-off
    n_atoms = 300
    run("-in", "in.shear_phi0.55", "-var", "N", str(n_atoms), "-var", "strain", "0.02",
        "-log", "whole.log")
    headers = []
    whole = {row[0]: row for row in thermo_lines(work / "whole.log", headers)[-1]}
    if end[0] not in whole:
        fail(f"the continued run ended at step {end[0]}, the uninterrupted one has no such step")
    names = headers[-1]
    row = dict(zip(names, (float(v) for v in whole[end[0]])))
    contacts = 0.5 * n_atoms * (row.get("v_Z_fl", 0.0) + row.get("v_Z_fr", 0.0))
    for name, a_, b_ in zip(names[1:], end[1:], whole[end[0]][1:]):
        x, y = float(a_), float(b_)
        if name in ("v_Z_fl", "v_Z_fr"):
            tol = 1.01 * 2.0 / n_atoms    # 1 % for the 5 printed digits
        elif name == "v_f_fr":
            tol = 1.01 / max(contacts - 1.0, 1.0)
        else:
            tol = 1e-3 * max(abs(x), abs(y)) + 1e-12
        if abs(x - y) > tol:
            fail(f"step {end[0]}: {name} continued {x} != uninterrupted {y} (tolerance {tol:.3g}); "
                 f"rows {end} and {whole[end[0]]}")
    print(f"test_install: layout of {len(layout)} files, example and continuation ran "
          f"(step {end[0]}: {' '.join(end[1:4])})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
