/* -*- c++ -*- ----------------------------------------------------------
   lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
   SPDX-License-Identifier: GPL-2.0-only

   glibc's vector math library (libmvec) has SIMD variants of log. Declared
   so before its first use (the build defines LUBECLM_LIBMVEC when libmvec
   links), the batched pair loop is vectorised log included; without it that
   loop runs scalar, with the same results.
------------------------------------------------------------------------- */

#ifndef LUBECLM_SIMD_MATH_H
#define LUBECLM_SIMD_MATH_H

#include <cmath>

#if defined(LUBECLM_LIBMVEC)
#pragma omp declare simd notinbranch
extern "C" double log(double) noexcept;
#endif

#endif
