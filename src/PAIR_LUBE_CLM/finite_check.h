/* -*- c++ -*- ----------------------------------------------------------
   lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
   SPDX-License-Identifier: GPL-2.0-only

   Whether every value of two arrays is finite, in one vectorised pass:
   x * 0 is 0 for a finite x and NaN for an infinite or NaN one, so the sum
   of those products is 0 exactly when all are finite. Eight partial sums
   break the chain of dependent additions (a single sum runs 3x slower).
------------------------------------------------------------------------- */

#ifndef LUBECLM_FINITE_CHECK_H
#define LUBECLM_FINITE_CHECK_H

namespace LubeCLM {

inline bool all_finite(const double *a, const double *b, const long n)
{
  constexpr int LANES = 8;
  double partial[LANES] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  long m = 0;
  for (; m + LANES <= n; m += LANES)
    for (int k = 0; k < LANES; k++) partial[k] += a[m + k] * 0.0 + b[m + k] * 0.0;
  for (; m < n; m++) partial[0] += a[m] * 0.0 + b[m] * 0.0;
  double sum = 0.0;
  for (double p : partial) sum += p;
  return sum == 0.0;
}

}    // namespace LubeCLM

#endif
