/* -*- c++ -*- ----------------------------------------------------------
   lubricate/clm — a LAMMPS plugin for dense non-Brownian suspensions.
   SPDX-License-Identifier: GPL-2.0-only

   The lubrication of all spheres as a linear operator, for the implicit
   step of fix nve/sphere/clm: F_lub = -R U + (terms of the imposed flow),
   U the spheres' velocities and spins, R the sum of the pairs' resistance
   matrices (symmetric, positive semi-definite, zero on a uniform
   translation), or its squeeze mode alone (ImplicitPart).

   R U is applied pair by pair through the functions the pair style's
   force is computed with (squeeze_force(), pair_forces_jo()), on the pairs
   the pair style recorded (LubricatedPair); its block diagonal
   (add_self_block_jo()) is the preconditioner of the conjugate gradients
   that solve (M + dt R) dU = dt F.

   No LAMMPS dependency: tests/test_kernels.cpp calls it directly.
------------------------------------------------------------------------- */

#ifndef LUBECLM_LUBRICATION_OPERATOR_H
#define LUBECLM_LUBRICATION_OPERATOR_H

#include <cmath>
#include <cstddef>
#include <vector>

#include "lubrication_law.h"

namespace LubeCLM {

// What the implicit step takes of the lubrication (fix nve/sphere/clm keyword implicit), and
// its unknowns per sphere:
//   Normal  the squeeze mode, X nn on the relative velocity: v (3 unknowns)
//   Full    the whole pair resistance, translation and rotation: v, omega (6 unknowns)
enum class ImplicitPart { Normal = 3, Full = 6 };

// a symmetric DOF x DOF block, its lower triangle by rows
template <int DOF> constexpr int BLOCK = DOF * (DOF + 1) / 2;
// index of entry (r, k), r >= k, in a packed lower triangle
constexpr int packed_index(int r, int k)
{
  return r * (r + 1) / 2 + k;
}

// The lubricated pairs of the last force evaluation, as the implicit step applies them: for
// pair k its spheres, n = (x_i - x_j)/r, and the resistances of its modes in force per
// velocity (drag included). A mode a law does not write as a pair resistance (the tangential
// law of resistance seed) has coefficient 0 here: the explicit force alone carries it.
// Two parallel arrays: what the squeeze mode reads (every iteration of implicit normal)
// apart from the rest, so that its loop streams 40 bytes a pair, not 104.
struct PairSqueeze {
  int i, j;
  double n[3], squeeze;
};
struct PairTangential {
  double r;    // x_i - x_j = r n
  double sliding, tilt;
  double ai, aj, tilt_t, kappa;    // the radii and the tilt mode's constants (ResistanceCoeffs)
};

struct LubricatedPairs {
  std::vector<PairSqueeze> normal;
  std::vector<PairTangential> tangential;

  std::size_t size() const { return normal.size(); }
  void clear()
  {
    normal.clear();
    tangential.clear();
  }
  void add(int i, int j, const double n[3], double r, const ResistanceCoeffs &c, double squeeze,
           double sliding, double tilt)
  {
    normal.push_back({i, j, {n[0], n[1], n[2]}, squeeze});
    tangential.push_back({r, sliding, tilt, c.ai, c.aj, c.tilt_t, c.kappa});
  }
  double memory() const
  {
    return static_cast<double>(normal.capacity()) * sizeof(PairSqueeze) +
        static_cast<double>(tangential.capacity()) * sizeof(PairTangential);
  }
  // the coefficients and resistances of pair_forces_jo() for pair k (drag = 1: included)
  ResistanceCoeffs coeffs(std::size_t k) const
  {
    const PairTangential &t = tangential[k];
    ResistanceCoeffs c{};
    c.ai = t.ai;
    c.aj = t.aj;
    c.tilt_t = t.tilt_t;
    c.kappa = t.kappa;
    return c;
  }
  Resistance resistance(std::size_t k) const
  {
    Resistance r{};
    r.squeeze_i = r.squeeze_j = normal[k].squeeze;
    r.sliding = tangential[k].sliding;
    r.tilt = tangential[k].tilt;
    return r;
  }
};

// The lubrication of pair k for the velocities ui, uj of its spheres (DOF values each: v,
// then omega for Full; Normal takes the squeeze mode alone): the force on i (minus it on j)
// and the torques
struct PairLubricationOf {
  double fi[3], ti[3], tj[3];
};

template <int DOF>
LUBECLM_ALWAYS_INLINE PairLubricationOf lubrication_of(const LubricatedPairs &pairs,
                                                        std::size_t k, const double *ui,
                                                        const double *uj)
{
  static_assert(DOF == 3 || DOF == 6, "Normal (3) or Full (6)");
  const PairSqueeze &p = pairs.normal[k];
  const double vij[3] = {ui[0] - uj[0], ui[1] - uj[1], ui[2] - uj[2]};
  PairLubricationOf out{};
  if (DOF == 3) {
    const double f = squeeze_force(p.squeeze, dot3(vij, p.n));
    for (int m = 0; m < 3; m++) out.fi[m] = f * p.n[m];
    return out;
  }
  const LubricationForces f =
      pair_forces_jo(pairs.coeffs(k), pairs.resistance(k), p.n, vij, ui + 3, uj + 3, 1.0);
  for (int m = 0; m < 3; m++) {
    out.fi[m] = f.fi[m];
    out.ti[m] = f.ti[m];
    out.tj[m] = f.tj[m];
  }
  return out;
}

// y += R u over the pairs (u, y: DOF values per sphere); sphere j receives its share only
// where to_j(j) (its owner's rank adds it otherwise)
template <int DOF, class ToJ>
void add_resistance_product(const LubricatedPairs &pairs, const double *u, double *y, ToJ to_j)
{
  const std::size_t n = pairs.size();
  for (std::size_t k = 0; k < n; k++) {
    const int i = pairs.normal[k].i, j = pairs.normal[k].j;
    const PairLubricationOf f = lubrication_of<DOF>(pairs, k, u + DOF * i, u + DOF * j);
    double *yi = y + DOF * i;
    for (int m = 0; m < 3; m++) yi[m] -= f.fi[m];
    if (DOF == 6)
      for (int m = 0; m < 3; m++) yi[3 + m] -= f.ti[m];
    if (!to_j(j)) continue;
    double *yj = y + DOF * j;
    for (int m = 0; m < 3; m++) yj[m] += f.fi[m];
    if (DOF == 6)
      for (int m = 0; m < 3; m++) yj[3 + m] -= f.tj[m];
  }
}

// blocks (BLOCK<DOF> per sphere) += the pairs' diagonal blocks of R, scaled by c
template <int DOF, class ToJ>
void add_self_blocks(const LubricatedPairs &pairs, double c, double *blocks, ToJ to_j)
{
  const std::size_t n = pairs.size();
  for (std::size_t k = 0; k < n; k++) {
    const PairSqueeze &p = pairs.normal[k];
    double *bi = blocks + BLOCK<DOF> * p.i, *bj = blocks + BLOCK<DOF> * p.j;
    if (DOF == 3) {    // the squeeze mode: X nn for both spheres
      const double x = c * p.squeeze;
      for (int r = 0; r < 3; r++)
        for (int m = 0; m <= r; m++) {
          const double v = x * p.n[r] * p.n[m];
          bi[packed_index(r, m)] += v;
          if (to_j(p.j)) bj[packed_index(r, m)] += v;
        }
      continue;
    }
    const PairTangential &t = pairs.tangential[k];
    const ResistanceCoeffs coeffs = pairs.coeffs(k);
    const double sq = c * p.squeeze, sl = c * t.sliding, ti = c * t.tilt;
    add_self_block_jo(coeffs, sq, sl, ti, p.n, true, bi);
    if (to_j(p.j)) add_self_block_jo(coeffs, sq, sl, ti, p.n, false, bj);
  }
}

// the mass block of a sphere (mass m; moment of inertia inertia, for the spin unknowns)
template <int DOF> void add_mass_block(double m, double inertia, double block[BLOCK<DOF>])
{
  for (int r = 0; r < DOF; r++) block[packed_index(r, r)] += r < 3 ? m : inertia;
}

// The inverse of a symmetric positive definite block, in place (packed lower triangle): its
// Cholesky factor L (A = L L^T), W = L^-1, and A^-1 = W^T W. The preconditioner is applied
// every iteration, as a product; this costs DOF square roots and divisions. False when the
// block is not positive definite.
template <int DOF> bool invert_block(double a[BLOCK<DOF>])
{
  double l[BLOCK<DOF>], inv_diag[DOF];
#pragma GCC unroll 6
  for (int r = 0; r < DOF; r++) {
#pragma GCC unroll 6
    for (int k = 0; k < r; k++) {
      double s = a[packed_index(r, k)];
      for (int m = 0; m < k; m++) s -= l[packed_index(r, m)] * l[packed_index(k, m)];
      l[packed_index(r, k)] = s * inv_diag[k];
    }
    double s = a[packed_index(r, r)];
    for (int m = 0; m < r; m++) s -= l[packed_index(r, m)] * l[packed_index(r, m)];
    if (!(s > 0.0)) return false;
    l[packed_index(r, r)] = std::sqrt(s);
    inv_diag[r] = 1.0 / l[packed_index(r, r)];
  }
  double w[BLOCK<DOF>];
#pragma GCC unroll 6
  for (int r = 0; r < DOF; r++) {
    w[packed_index(r, r)] = inv_diag[r];
#pragma GCC unroll 6
    for (int c = 0; c < r; c++) {
      double s = 0.0;
      for (int k = c; k < r; k++) s += l[packed_index(r, k)] * w[packed_index(k, c)];
      w[packed_index(r, c)] = -inv_diag[r] * s;
    }
  }
#pragma GCC unroll 6
  for (int r = 0; r < DOF; r++)
#pragma GCC unroll 6
    for (int c = 0; c <= r; c++) {
      double s = 0.0;
      for (int k = r; k < DOF; k++) s += w[packed_index(k, r)] * w[packed_index(k, c)];
      a[packed_index(r, c)] = s;
    }
  return true;
}

// y = A x for a symmetric block A (packed lower triangle)
template <int DOF> void block_product(const double a[BLOCK<DOF>], const double x[DOF], double y[DOF])
{
  for (int r = 0; r < DOF; r++) {
    double s = 0.0;
    for (int k = 0; k < DOF; k++) s += a[r >= k ? packed_index(r, k) : packed_index(k, r)] * x[k];
    y[r] = s;
  }
}

/* ----------------------------------------------------------------------
   Preconditioned conjugate gradients for A x = b, A symmetric positive
   definite. The Problem supplies
     size()                the number of unknowns here (x, b, r, z: that long)
     apply(p, q)           q = A p, and returns p . q (p and q may be longer:
                           ghost parts)
     precondition(r, z)    z = P^-1 r, and returns r . z
   each dot product the sum over every unknown (all ranks), taken in the
   same pass as the vector (one pass over the data less per iteration).
   Converged when |r|_P < tol |b|_P, the norms of the preconditioner
   (|r|_P^2 = r . P^-1 r). x holds the start (warm) or is set to 0.
------------------------------------------------------------------------- */

struct SolveResult {
  int iterations;
  double residual;    // |r|_P / |b|_P at the end (0 for b = 0; NaN for a non-finite system)
  bool converged;
};

struct SolveWork {
  std::vector<double> r, z, p, q;
};

template <class Problem>
SolveResult conjugate_gradient(Problem &problem, const std::vector<double> &b,
                               std::vector<double> &x, bool warm, double tol, int max_iterations,
                               SolveWork &w)
{
  const std::size_t n = problem.size();
  double *r = w.r.data(), *z = w.z.data(), *p = w.p.data(), *q = w.q.data();
  const double bb = problem.precondition(b.data(), z);
  if (!std::isfinite(bb)) return {0, NAN, false};
  if (bb == 0.0) {
    for (std::size_t k = 0; k < n; k++) x[k] = 0.0;
    return {0, 0.0, true};
  }
  double rz = bb;
  if (warm) {
    for (std::size_t k = 0; k < n; k++) p[k] = x[k];
    problem.apply(p, q);
    for (std::size_t k = 0; k < n; k++) r[k] = b[k] - q[k];
    rz = problem.precondition(r, z);
  } else {
    for (std::size_t k = 0; k < n; k++) {
      x[k] = 0.0;
      r[k] = b[k];
    }
  }
  double rz_old = 0.0;
  const double target = tol * tol * bb;
  int it = 0;
  while (rz > target) {
    if (!std::isfinite(rz)) return {it, NAN, false};
    if (it == max_iterations) return {it, std::sqrt(rz / bb), false};
    if (it == 0) {
      for (std::size_t k = 0; k < n; k++) p[k] = z[k];
    } else {
      const double beta = rz / rz_old;
      for (std::size_t k = 0; k < n; k++) p[k] = z[k] + beta * p[k];
    }
    const double pq = problem.apply(p, q);
    if (!(pq > 0.0)) return {it, std::isfinite(pq) ? std::sqrt(rz / bb) : NAN, false};
    const double alpha = rz / pq;
    for (std::size_t k = 0; k < n; k++) {
      x[k] += alpha * p[k];
      r[k] -= alpha * q[k];
    }
    rz_old = rz;
    rz = problem.precondition(r, z);
    it++;
  }
  return {it, std::sqrt(std::fmax(rz, 0.0) / bb), true};
}

}    // namespace LubeCLM

#endif
