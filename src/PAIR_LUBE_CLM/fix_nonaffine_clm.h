/* -*- c++ -*- ----------------------------------------------------------
   lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
   SPDX-License-Identifier: GPL-2.0-only

   fix nonaffine/clm: integrates each particle's non-affine displacement,
   the time integral of its velocity minus the streaming velocity of the
   deforming box (and minus the group mean of that difference), and keeps
   window-averaged non-affine velocities for compute vcorr/clm.
------------------------------------------------------------------------- */

#ifndef LMP_FIX_NONAFFINE_CLM_H
#define LMP_FIX_NONAFFINE_CLM_H

#include "fix.h"

namespace LAMMPS_NS {

class FixNonaffineCLM : public Fix {
 public:
  // columns of the per-atom output array
  enum Column { DX, DY, DZ, VBAR_X, VBAR_Y, VBAR_Z, NCOLUMNS };

  FixNonaffineCLM(class LAMMPS *, int, char **);
  ~FixNonaffineCLM() override;
  int setmask() override;
  void init() override;
  void post_integrate() override;
  double compute_vector(int) override;

  void write_restart(FILE *) override;
  void restart(char *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  double memory_usage() override;

  // steps per averaging window (0: no window averages)
  int window_steps() const { return window; }

 private:
  int window;
  double strain;              // accumulated shear strain, sum of h_rate[5]/ly * dt
  double window_time;         // time integrated into the current window
  bigint window_count;        // steps integrated into the current window

  double **output;            // per atom: dx dy dz vbar_x vbar_y vbar_z
  double **window_sum;        // per atom: non-affine displacement in the current window

  void parse_keywords(int, char **);
  void group_mean_fluctuation(double mean[3]) const;
  void fluctuation(int i, double dv[3]) const;
  void close_window();
};

}    // namespace LAMMPS_NS

#endif
