/* -*- c++ -*- ----------------------------------------------------------
   lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
   SPDX-License-Identifier: GPL-2.0-only

   compute vcorr/clm: radial correlation c(r) of the window-averaged
   non-affine velocities of fix nonaffine/clm (Ness & Sun, eq.
   "correlation_length"), binned in the pair distance r.
------------------------------------------------------------------------- */

#ifndef LMP_COMPUTE_VCORR_CLM_H
#define LMP_COMPUTE_VCORR_CLM_H

#include "compute.h"

#include <string>

namespace LAMMPS_NS {

class ComputeVcorrCLM : public Compute {
 public:
  // columns of the output array
  enum Column { R_CENTRE, CORRELATION, PAIR_COUNT, NCOLUMNS };

  ComputeVcorrCLM(class LAMMPS *, int, char **);
  ~ComputeVcorrCLM() override;
  void init() override;
  void init_list(int, class NeighList *) override;
  void compute_array() override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  double memory_usage() override;

 private:
  std::string source_id;              // fix nonaffine/clm providing vbar
  class FixNonaffineCLM *source;
  double rmax, bin_width;
  int nbins;

  class NeighList *list;
  double **vbar;                      // vbar of owned and ghost atoms
  int nmax;
  double *local_sums, *total_sums;    // per bin: sum of vbar_i.vbar_j, then pair count

  void find_source();
  void check_ghost_cutoff() const;
  void copy_owned_vbar();
  void tally_pairs();
};

}    // namespace LAMMPS_NS

#endif
