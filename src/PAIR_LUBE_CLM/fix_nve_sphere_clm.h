/* -*- c++ -*- ----------------------------------------------------------
   lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
   SPDX-License-Identifier: GPL-2.0-only

   fix nve/sphere/clm: velocity Verlet for finite-size spheres (as fix
   nve/sphere) with the stiff part of the lubrication, the squeeze
   resistance of each sphere's pairs at small gaps, taken implicitly in
   the velocity kicks: each kick solves (m I + dt S_i) dv = dt/2 F_i, S_i
   the sum of X_ij n n^T over the sphere's pairs (pair lubricate/clm
   computes it). The explicit step is bounded by m / (6 pi eta a^2 /
   (4 h_min)) per pair and less with several touching partners; this one
   is not. doc/fix_nve_sphere_clm.rst has the derivation and the evidence.
------------------------------------------------------------------------- */

#ifndef LMP_FIX_NVE_SPHERE_CLM_H
#define LMP_FIX_NVE_SPHERE_CLM_H

#include "fix.h"

namespace LAMMPS_NS {

class FixNVESphereCLM : public Fix {
 public:
  FixNVESphereCLM(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void initial_integrate(int) override;
  void final_integrate() override;
  void reset_dt() override;
  double compute_scalar() override;

 private:
  class PairLubricateCLM *pair;
  double dtv, dtf;
  void kick(double **self_squeeze);
};

}    // namespace LAMMPS_NS

#endif
