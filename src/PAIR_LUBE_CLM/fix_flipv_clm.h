/* -*- c++ -*- ----------------------------------------------------------
   lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
   SPDX-License-Identifier: GPL-2.0-only

   fix flipv/clm: gives atoms that a box flip of fix deform ... remap v
   re-images across a tilted face the velocity shift that remap v gives
   them everywhere else (LAMMPS 4 Feb 2025 Domain::remap_all omits it).
------------------------------------------------------------------------- */

#ifndef LMP_FIX_FLIPV_CLM_H
#define LMP_FIX_FLIPV_CLM_H

#include "fix.h"

namespace LAMMPS_NS {

class FixFlipVCLM : public Fix {
 public:
  FixFlipVCLM(class LAMMPS *, int, char **);
  ~FixFlipVCLM() override;
  int setmask() override;
  void init() override;
  void setup_post_neighbor() override;
  void post_neighbor() override;
  void pre_exchange() override;
  double compute_scalar() override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  double memory_usage() override;

 private:
  int *image_y, *image_z;    // image flags at the last reneighboring, per atom
  bigint corrected;          // atoms corrected so far (all ranks, this rank's share)
};

}    // namespace LAMMPS_NS

#endif
