/* -*- c++ -*- ----------------------------------------------------------
   lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
   SPDX-License-Identifier: GPL-2.0-only

   pair_style lubricate/clm/omp: the same pair loop (eval<Sink>) split over
   OpenMP threads of LAMMPS's OPENMP package (package omp N, or -sf omp).
------------------------------------------------------------------------- */

#ifndef LMP_PAIR_LUBRICATE_CLM_OMP_H
#define LMP_PAIR_LUBRICATE_CLM_OMP_H

#include "pair_lubricate_clm.h"
#include "thr_omp.h"

#include <vector>

namespace LAMMPS_NS {

class PairLubricateCLMOMP : public PairLubricateCLM, public ThrOMP {
 public:
  PairLubricateCLMOMP(class LAMMPS *);
  ~PairLubricateCLMOMP() override;
  void compute(int, int) override;
  double memory_usage() override;

  // the thread's share of the forces, torques and tallies (and of the recorded pairs: a
  // list of its own, no atomics)
  struct ThreadSink;
};

}    // namespace LAMMPS_NS

#endif
