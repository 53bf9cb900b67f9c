/* -*- c++ -*- ----------------------------------------------------------
   lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
   SPDX-License-Identifier: GPL-2.0-only

   The per-pair laws are inlined into the pair loops even where the
   compiler's size heuristics would not: a call returns a struct of 15
   doubles through memory, and the batched loop only vectorises what is
   inlined into it.
------------------------------------------------------------------------- */

#ifndef LUBECLM_INLINE_H
#define LUBECLM_INLINE_H

#if defined(__GNUC__)
#define LUBECLM_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define LUBECLM_ALWAYS_INLINE inline
#endif

#endif
