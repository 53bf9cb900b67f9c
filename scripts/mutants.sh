#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-2.0-only
# Fault injection (doc/robustness.rst, "Fault injection"): each mutant below is a deliberate
# fault applied to a COPY of the source (build-mutants/tree); the plugin and the tests are
# rebuilt in build-mutants/build against the LAMMPS of build/ (cmake/lammps_from_build.cmake,
# as scripts/sanitize.sh does), and the fast tests run. A mutant is caught when at least one
# test fails; the script prints which tests caught each mutant and exits 1 if any mutant
# survived (or if a mutation did not apply: its pattern must occur exactly once).
#
#   scripts/mutants.sh [name...]     (default: every mutant; needs scripts/build.sh first)
#
# Cost on 2 cores: 10 s to 2 min per mutant, 8 min for the flip fault (one to four of our files recompiled, ccache for
# the rest, then the tests). Not run in CI: run it after changing a test or the code a
# mutant touches, and before a release.
set -euo pipefail
cd "$(dirname "$0")/.."
top=$PWD
[ -f build/liblammps.so ] || { echo "mutants.sh: build/liblammps.so missing: run scripts/build.sh first" >&2; exit 1; }

export CCACHE_DIR=${CCACHE_DIR:-$HOME/.cache/ccache}
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD}
export CCACHE_NOHASHDIR=${CCACHE_NOHASHDIR:-1}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

P=src/PAIR_LUBE_CLM
# name | file | pattern (fixed string) | replacement | what the fault is
MUTANTS=(
  "swap-stress-rows|$P/compute_stress_clm.cpp|rows[FLUID][k] = fluid * scale;|rows[FLUID][k] = tangential * scale; rows[CONTACT_TANGENTIAL][k] = fluid * scale; continue;|stress/clm: the fluid and contact-tangential rows swapped"
  "squeeze-half|$P/lubrication_law.h|return {2.0 * p * p / s3,|return {p * p / s3,|the Reynolds (1/xi) term of the squeeze X11A without its factor 2"
  "contact-torque-sign|$P/contact_law.h|out.ti[k] = -radi * (rinv * tor[k]);|out.ti[k] = radi * (rinv * tor[k]);|the contact torque on atom i with the wrong sign"
  "no-history-reset|$P/pair_lubricate_clm_eval.h|shear[0] = shear[1] = shear[2] = 0.0;|(void) shear;|the tangential spring kept when a contact opens"
  "no-flip-velocity-shift|$P/fix_flipv_clm.cpp|v[i][0] -= dy * h_rate[5] + dz * h_rate[4];|v[i][0] -= dz * h_rate[4];|fix flipv/clm: no Lees-Edwards velocity shift of the atoms a box flip re-images"
  "lfdem-as-clm|$P/contact_law.h|c.mu * (fn - c.fcl)|c.mu * fn|friction lfdem: the Coulomb limit of friction clm"
  "peratom-half-lost|$P/pair_lubricate_clm.cpp|vatom_part[j][6 * part + k] += 0.5 * v[k];|vatom_part[j][6 * part + k] += 0.0 * v[k];|stress/clm/atom: atom j of a pair does not get its half"
  "implicit-product-j-sign|$P/lubrication_operator.h|for (int m = 0; m < 3; m++) yj[m] += f.fi[m];|for (int m = 0; m < 3; m++) yj[m] -= f.fi[m];|the implicit step's R u: sphere j gets the force of sphere i (not equal and opposite)"
  "self-block-coupling-sign|$P/lubrication_law.h|sign * a * (sliding + sign * t * kappa * tilt);|sign * a * (sliding - sign * t * kappa * tilt);|the preconditioner's translation-rotation block with the tilt mode's sign flipped"
  "implicit-spin-inertia|$P/fix_nve_sphere_clm.cpp|qi[k] = (k < 3 ? m : spin) * pi[k] + a * qi[k];|qi[k] = m * pi[k] + a * qi[k];|implicit full: the spins' mass block is the mass, not the moment of inertia"
  "no-momentum-projection|$P/fix_nve_sphere_clm.cpp|if (igroup == 0) conserve_momentum(DOF);|(void) 0;|the implicit step's momentum left at the solver's residual"
  "no-implicit-virial|$P/fix_nve_sphere_clm.cpp|if (pair->vflag_either) tally_implicit_virial<DOF>();|(void) 0;|the stress reports the lubrication of the step's start velocity, not the implicit force"
  "normal-law-tangential|$P/lubrication_law.h|if (set != ResistanceSet::Normal) {|if (true) {|resistance normal keeps the tangential modes"
  "radius-growth-unchecked|$P/pair_lubricate_clm.cpp|if (radius[i] > maxrad[type[i]])|if (false)|a sphere grown during a run (fix adapt) silently loses lubrication beyond the stale cut-off"
  "dashpot-factor-half|$P/lubrication_law.h|return 4.0 * kn * relaxation_time /|return 2.0 * kn * relaxation_time /|dashpot: LF_DEM's normal dashpot at half its strength (relaxation in 2 t_r)"
  "dashpot-never-applied|$P/pair_lubricate_clm_eval.h|if (h < 0.0 && g.dashpot > 0.0)|if (h < -1.0 && g.dashpot > 0.0)|dashpot: the squeeze held at the floor inside contacts, the keyword ignored"
  "gap-shift-ignored|$P/pair_lubricate_clm_eval.h|const double heff = gap_shift && h > 0.0 ? h + g.hmin : std::max(h, g.hmin);|const double heff = std::max(h, g.hmin);|gap shift: the floor law, the keyword ignored"
  "stress-runaway-limit-loose|$P/fix_deform_stress_clm.h|static constexpr double MAX_STEP_STRAIN = 0.01;|static constexpr double MAX_STEP_STRAIN = 0.5;|deform/stress/clm: a runaway rate stopped only at half a box per step (with the check removed a runaway hangs fix deform, so this is the mutant that a test can catch in time)"
  "fabric-2d-as-3d|$P/compute_contacts_clm.cpp|const int dims = domain->dimension;|const int dims = 3;|contacts/clm: the 2d fabric made traceless with I/3 (A_zz = -1/3)"
  "radius-zero-unchecked|$P/pair_lubricate_clm.cpp|if (!(radius[i] > 0.0))|if (false)|a radius-0 atom lubricated with h_min = 0"
  "finite-check-blind|$P/finite_check.h|return sum == 0.0;|return true;|a non-finite force integrated to the end of the run (the per-step check sees nothing)"
  "adapted-values-unchecked|$P/pair_lubricate_clm.cpp|if (!in_range)|if (false)|fix adapt may set kn < 0 (an attracting contact)"
  "keyword-twice-allowed|$P/input_args.h|if (std::find(seen.begin(), seen.end(), key) != seen.end())|if (false)|a keyword given twice: the last value silently wins"
  "file-set-twice-allowed|$P/clm_parameter_file.cpp|if (std::find(known.begin(), known.end(), set) != known.end())|if (false)|a parameter file with a set given twice read silently"
  "file-value-strtod|$P/clm_parameter_file.cpp|utils::is_double(word) ? std::strtod(word.c_str(), nullptr) : NAN|std::strtod(word.c_str(), nullptr)|a parameter file's values read by strtod (hex floats accepted)"
  "stress-group-ignored|$P/compute_stress_clm.cpp|if (!peratom && igroup != 0)|if (false)|stress/clm of a group reports the whole system's stress"
  "history-delete-unguarded|$P/pair_lubricate_clm.cpp|if (modify->get_fix_by_id(id)) modify->delete_fix(id);|modify->delete_fix(id);|the pair's destructor deletes a history fix the input already unfixed (an exception from a destructor ends the program)"
  "stokes-drag-sign|$P/stokes_drag.h|f[k] = translation * (u_inf[k] - v[k]);|f[k] = translation * (v[k] - u_inf[k]);|drag: the one-body drag pushes the sphere along its slip (energy injected)"
  "stokes-drag-spin-frame|$P/stokes_drag.h|spin[2] = -0.5 * g_xy;|spin[2] = 0.0;|drag: the rotational drag against the lab frame, not the flow's vorticity"
  "drag-not-restarted|$P/pair_lubricate_clm.cpp|stokes_drag_on = (flags[2] & DRAG_FLAG) != 0;|stokes_drag_on = false;|drag: the keyword lost when a restart file is read"
  "implicit-dt-factor-half|$P/fix_nve_sphere_clm.cpp|ImplicitStep<DOF> step{this, 2.0 * dtf};|ImplicitStep<DOF> step{this, dtf};|the implicit step solves (M + dt/2 R) dU = dt/2 F (issue 29: passed every GoogleTest then)"
  "dashpot-not-restarted|$P/pair_lubricate_clm.cpp|if (dashpot_time > 0.0) fwrite(&dashpot_time, sizeof(double), 1, fp);|(void) 0;|dashpot: its time left out of restart files"
)
# the tests in this order, fastest first; a mutant's run stops at the first test that fails
# (the one reported as catching it; later tests may catch it too). Every GoogleTest program
# (the implicit step's long physics runs, 400 s, last), then the examples against their
# reference logs (a ctest regex: all of them)
TESTS=(kernels pair_resistance lubrication_operator stress_controller stress_split two_sphere
       stock_reference computes errors parameter_file write_data implicit_step invariants
       stress_control decomposition nonaffine vcorr sheared_rotation batched_kernel
       implicit_step_physics 'example_.*')

# their programs (and the plugin they load): only these are built in the scratch folder
TARGETS=(lubricateclmplugin test_kernels test_pair_resistance test_lubrication_operator
         test_stress_controller stress_split two_sphere stock_reference computes errors
         parameter_file write_data implicit_step invariants stress_control decomposition nonaffine
         vcorr sheared_rotation batched_kernel)

want=("$@")
tree=build-mutants/tree
bld=build-mutants/build
rm -rf "$tree"
mkdir -p "$tree"
# every file of the checkout that git tracks or would track (working-tree versions; no
# build folders or study runs); tar keeps the times, so a rerun rebuilds only what changed
git ls-files -z --cached --others --exclude-standard |
  tar --null -T - --ignore-failed-read -cf - | tar -xf - -C "$tree"
# the files the mutants touch get a new time: an interrupted run may have left a mutant's
# objects behind (recompiling the original is a ccache hit)
for m in "${MUTANTS[@]}"; do touch "$tree/$(cut -d'|' -f2 <<<"$m")"; done
cmake -S "$tree" -B "$bld" -DLUBECLM_LAMMPS_BUILD_DIR="$top/build" >/dev/null
echo "mutants.sh: building the unmutated copy in $bld"
cmake --build "$bld" -j "$(nproc)" --target "${TARGETS[@]}" >build-mutants/original.build.log 2>&1

report=build-mutants/report.txt
: > "$report"
survived=0
for m in "${MUTANTS[@]}"; do
  IFS='|' read -r name file pattern replacement what <<<"$m"
  if [ ${#want[@]} -gt 0 ] && [[ ! " ${want[*]} " == *" $name "* ]]; then continue; fi
  cp "$file" "$tree/$file"    # the original
  count=$(grep -cF -- "$pattern" "$tree/$file" || true)
  if [ "$count" != 1 ]; then
    echo "mutants.sh: $name: pattern found $count times in $file (must be once)" >&2
    exit 1
  fi
  PATTERN=$pattern REPLACEMENT=$replacement /usr/bin/python3 - "$tree/$file" <<'EOF'
import os, sys
path = sys.argv[1]
text = open(path).read()
open(path, "w").write(text.replace(os.environ["PATTERN"], os.environ["REPLACEMENT"], 1))
EOF
  start=$SECONDS
  if ! cmake --build "$bld" -j "$(nproc)" --target "${TARGETS[@]}" >"build-mutants/$name.build.log" 2>&1; then
    caught="(does not compile: see build-mutants/$name.build.log)"
    survived=$((survived + 1))
  else
    caught=""
    for t in "${TESTS[@]}"; do
      if ! ctest --test-dir "$bld" -R "^$t\$" --output-on-failure >"build-mutants/$name.ctest.log" 2>&1; then
        caught="$t "
        break
      fi
    done
    if [ -z "$caught" ]; then caught="SURVIVED"; survived=$((survived + 1)); fi
  fi
  cp "$file" "$tree/$file"    # undo (a new time: the mutant's objects are rebuilt)
  line="$name | $what | caught by: $caught| $((SECONDS - start)) s"
  echo "$line" | tee -a "$report"
done
# leave the scratch build at the unmutated source
cmake --build "$bld" -j "$(nproc)" --target "${TARGETS[@]}" >/dev/null 2>&1 || true
if [ "$survived" -gt 0 ]; then
  echo "mutants.sh: $survived mutant(s) not caught (see $report)" >&2
  exit 1
fi
echo "mutants.sh: every mutant caught (table in $report)"
