/* -*- c++ -*- ----------------------------------------------------------
   lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
   SPDX-License-Identifier: GPL-2.0-only

   compute stress/clm (global) and stress/clm/atom (per atom): the stress
   of pair lubricate/clm split into fluid (lubrication) and contact parts,
   contact into normal and tangential.
------------------------------------------------------------------------- */

#ifndef LMP_COMPUTE_STRESS_CLM_H
#define LMP_COMPUTE_STRESS_CLM_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeStressCLM : public Compute {
 public:
  ComputeStressCLM(class LAMMPS *, int, char **);
  ~ComputeStressCLM() override;
  void init() override;
  void compute_array() override;
  void compute_vector() override;
  void compute_peratom() override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

  // rows of the global array
  enum Row { TOTAL, FLUID, CONTACT, CONTACT_NORMAL, CONTACT_TANGENTIAL, KINETIC, NROWS };
  // columns: xx yy zz xy xz yz, then the antisymmetric part xy-yx xz-zx yz-zy
  static constexpr int NCOLS = 9;

 private:
  class PairLubricateCLM *pair;
  bool peratom;                  // the stress/clm/atom style
  char *id_temp;                 // temperature compute of the kinetic part (or null)
  class Compute *temperature;
  double rate;                   // shear rate for eta_r; < 0: from the box deformation
  double **rows;                 // storage of the global array
  int nmax;
  double **stress;               // per-atom output
};

}    // namespace LAMMPS_NS

#endif
