/* -*- c++ -*- ----------------------------------------------------------
   lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
   SPDX-License-Identifier: GPL-2.0-only

   fix nve/sphere/clm: velocity Verlet for finite-size spheres (as fix
   nve/sphere) with the lubrication of pair lubricate/clm taken
   implicitly. Its force is linear in the velocities, F_lub = -R U + (the
   imposed flow's part), R the symmetric positive semi-definite pair
   resistance of all spheres; each step solves
       (M + dt R) dU = dt F        F: every force, as computed
   for all spheres together (preconditioned conjugate gradients, R applied
   pair by pair: lubrication_operator.h), and U advances by dU from one
   half step to the next (half of it in each half kick). That is backward
   Euler in the lubrication at fixed positions, velocity Verlet in
   everything else. Every pair's implicit impulse is equal and opposite,
   so momentum is conserved. doc/fix_nve_sphere_clm.rst has the derivation
   and the evidence.
------------------------------------------------------------------------- */

#ifndef LMP_FIX_NVE_SPHERE_CLM_H
#define LMP_FIX_NVE_SPHERE_CLM_H

#include "fix.h"

#include <vector>

#include "lubrication_operator.h"

namespace LAMMPS_NS {

class FixNVESphereCLM : public Fix {
  template <int DOF> friend struct ImplicitStep;

 public:
  FixNVESphereCLM(class LAMMPS *, int, char **);
  ~FixNVESphereCLM() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void initial_integrate(int) override;
  void final_integrate() override;
  void reset_dt() override;
  double compute_scalar() override;
  double compute_vector(int) override;
  double memory_usage() override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;

 private:
  class PairLubricateCLM *pair;
  double dtv, dtf;
  LubeCLM::ImplicitPart part;    // keyword implicit
  double tolerance;      // of the solve: |r| < tolerance |b| (keyword tol)
  int max_iterations;    // keyword maxiter

  double **kick;    // per atom: dU of the last solve (v, omega), followed into the next half kick
  double **self_resistance;    // per atom: R_ii's velocity block (output), nmax_self rows
  int nmax_self;

  // the system of one step
  std::vector<double> rhs, solution, blocks;    // blocks: per owned (and ghost) atom
  LubeCLM::SolveWork work;
  double *comm_array;    // what forward and reverse communication move, comm_stride per atom
  int comm_stride;

  // what the solves did (this run)
  int last_iterations, most_iterations;
  double last_residual, stiffness;
  bigint steps_solved, iterations_total;

  void solve(bool warm);
  template <int DOF> void solve_system(bool warm);
  void conserve_momentum(int dof);
  template <int DOF> void tally_implicit_virial();
  void half_kick();
};

}    // namespace LAMMPS_NS

#endif
