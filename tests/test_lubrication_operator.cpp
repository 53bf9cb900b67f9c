// SPDX-License-Identifier: GPL-2.0-only
// The implicit step's linear algebra (lubrication_operator.h), without LAMMPS:
// - a pair's diagonal blocks (add_self_block_jo) are those of its 12x12 resistance matrix,
//   built by applying unit velocities to pair_forces_jo() (the force law itself);
// - the operator R of a cluster of unequal spheres, applied pair by pair, is symmetric,
//   positive semi-definite, zero on a uniform translation, and its forces sum to zero
//   (momentum), checked on its dense matrix;
// - the inverse of a 6x6 block (the preconditioner) against GSL's Cholesky solve;
// - conjugate_gradient() on (M + a R) x = b against GSL's dense solve, warm start, b = 0,
//   a non-finite b and the iteration cap.

#include "lubrication_operator.h"

#include <gsl/gsl_eigen.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_matrix.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace LubeCLM;

namespace {

const double PI = 3.14159265358979323846;
const double DRAG = 6 * PI;    // eta_f = 1

// a pair (i, j) at gap h along a unit vector n, as the pair style records it
void record(LubricatedPairs &pairs, int i, int j, double ai, double aj, double h,
            const double n[3], ResistanceSet law)
{
  const ResistanceCoeffs c = resistance_coeffs(ai, aj, law, PumpForm::KimKarrila);
  const Resistance r = resistance(c, h);
  pairs.add(i, j, n, h + ai + aj, c, DRAG * r.squeeze_i, DRAG * r.sliding, DRAG * r.tilt);
}

void unit(double v[3], std::mt19937 &g)
{
  std::normal_distribution<double> gauss;
  for (int k = 0; k < 3; k++) v[k] = gauss(g);
  const double norm = std::sqrt(dot3(v, v));
  for (int k = 0; k < 3; k++) v[k] /= norm;
}

// the dense matrix of y = R u over n spheres, column by column
template <int DOF = 6>
std::vector<std::vector<double>> dense(const LubricatedPairs &pairs, int n)
{
  const int size = DOF * n;
  std::vector<std::vector<double>> R(size, std::vector<double>(size, 0.0));
  for (int col = 0; col < size; col++) {
    std::vector<double> u(size, 0.0), y(size, 0.0);
    u[col] = 1.0;
    add_resistance_product<DOF>(pairs, u.data(), y.data(), [](int) { return true; });
    for (int row = 0; row < size; row++) R[row][col] = y[row];
  }
  return R;
}

double largest(const std::vector<std::vector<double>> &R)
{
  double m = 0.0;
  for (const auto &row : R)
    for (double v : row) m = std::max(m, std::fabs(v));
  return m;
}

// the packed lower triangle of a block, as a full 6x6 entry
double packed(const double *block, int r, int k)
{
  if (k > r) std::swap(r, k);
  return block[r * (r + 1) / 2 + k];
}

// a cluster of n spheres (radii 0.5 and 0.7) and its lubricated pairs: positions random in a
// small box, every pair closer than 0.3 a gap (overlaps clamped at h_min, as in the style)
struct Cluster {
  int n;
  std::vector<double> radius, x;
  LubricatedPairs pairs;
};

Cluster cluster(int n, ResistanceSet law, unsigned seed)
{
  std::mt19937 g(seed);
  std::uniform_real_distribution<double> uniform(0.0, 2.2);
  Cluster c{n, {}, {}, {}};
  for (int i = 0; i < n; i++) {
    c.radius.push_back(i % 3 ? 0.5 : 0.7);
    for (int k = 0; k < 3; k++) c.x.push_back(uniform(g));
  }
  for (int i = 0; i < n; i++)
    for (int j = i + 1; j < n; j++) {
      double del[3];
      for (int k = 0; k < 3; k++) del[k] = c.x[3 * i + k] - c.x[3 * j + k];
      const double r = std::sqrt(dot3(del, del));
      const double ai = c.radius[i], aj = c.radius[j];
      const double h = r - ai - aj, dij = pair_diameter(ai, aj);
      if (h > 0.3 * dij) continue;
      const double nvec[3] = {del[0] / r, del[1] / r, del[2] / r};
      record(c.pairs, i, j, ai, aj, std::max(h, 0.001 * dij), nvec, law);
    }
  return c;
}

}    // namespace

// add_self_block_jo() against the 12x12 matrix of pair_forces_jo(): both spheres' diagonal
// blocks, for unequal spheres along an arbitrary direction, for the jo law and the squeeze-only
// record of the seed law
TEST(LubricationOperator, SelfBlocksAreTheDiagonalBlocksOfThePairResistance)
{
  std::mt19937 g(5);
  double n[3];
  unit(n, g);
  for (bool squeeze_only : {false, true}) {
    LubricatedPairs p;
    record(p, 0, 1, 0.5, 0.7, 0.004, n, ResistanceSet::JeffreyOnishi);
    if (squeeze_only) p.tangential[0].sliding = p.tangential[0].tilt = 0.0;
    const auto R = dense(p, 2);
    double blocks[2 * BLOCK<6>] = {};
    add_self_blocks<6>(p, 1.0, blocks, [](int) { return true; });
    for (int side = 0; side < 2; side++)
      for (int r = 0; r < 6; r++)
        for (int k = 0; k < 6; k++)
          EXPECT_NEAR(packed(blocks + BLOCK<6> * side, r, k), R[6 * side + r][6 * side + k],
                      1e-12 * largest(R))
              << "side " << side << " entry " << r << k << (squeeze_only ? " (squeeze)" : "");
  }
}

// The operator of a cluster of 14 unequal spheres: reciprocal (symmetric), dissipative
// (positive semi-definite), blind to a uniform translation, momentum conserving (the forces
// of any u sum to zero), and its diagonal blocks are add_self_blocks<6>()'
TEST(LubricationOperator, ClusterOperatorIsSymmetricPositiveAndConservesMomentum)
{
  for (ResistanceSet law : {ResistanceSet::JeffreyOnishi, ResistanceSet::Normal}) {
    const Cluster c = cluster(14, law, 11);
    ASSERT_GT(c.pairs.size(), 20u);
    const int size = 6 * c.n;
    const auto R = dense(c.pairs, c.n);
    const double scale = largest(R);
    double asym = 0.0;
    for (int a = 0; a < size; a++)
      for (int b = 0; b < size; b++) asym = std::max(asym, std::fabs(R[a][b] - R[b][a]));
    EXPECT_LT(asym, 1e-13 * scale);

    gsl_matrix *m = gsl_matrix_alloc(size, size);
    for (int a = 0; a < size; a++)
      for (int b = 0; b < size; b++) gsl_matrix_set(m, a, b, R[a][b]);
    gsl_vector *eval = gsl_vector_alloc(size);
    gsl_eigen_symm_workspace *w = gsl_eigen_symm_alloc(size);
    gsl_eigen_symm(m, eval, w);
    EXPECT_GT(gsl_vector_min(eval), -1e-12 * scale);
    EXPECT_GT(gsl_vector_max(eval), 0.1 * scale);
    gsl_eigen_symm_free(w);
    gsl_vector_free(eval);
    gsl_matrix_free(m);

    std::mt19937 g(3);
    std::normal_distribution<double> gauss;
    for (int axis = 0; axis < 3; axis++) {
      std::vector<double> u(size, 0.0), y(size, 0.0);
      for (int i = 0; i < c.n; i++) u[6 * i + axis] = 1.0;
      add_resistance_product<6>(c.pairs, u.data(), y.data(), [](int) { return true; });
      for (double v : y) EXPECT_NEAR(v, 0.0, 1e-13 * scale);
    }
    std::vector<double> u(size), y(size, 0.0);
    for (double &v : u) v = gauss(g);
    add_resistance_product<6>(c.pairs, u.data(), y.data(), [](int) { return true; });
    for (int axis = 0; axis < 3; axis++) {
      double total = 0.0, magnitude = 0.0;
      for (int i = 0; i < c.n; i++) {
        total += y[6 * i + axis];
        magnitude += std::fabs(y[6 * i + axis]);
      }
      EXPECT_LT(std::fabs(total), 1e-13 * magnitude) << "axis " << axis;
    }

    std::vector<double> blocks(BLOCK<6> * c.n, 0.0);
    add_self_blocks<6>(c.pairs, 1.0, blocks.data(), [](int) { return true; });
    for (int i = 0; i < c.n; i++)
      for (int r = 0; r < 6; r++)
        for (int k = 0; k < 6; k++)
          EXPECT_NEAR(packed(&blocks[BLOCK<6> * i], r, k), R[6 * i + r][6 * i + k],
                      1e-12 * scale);
  }
}

// The squeeze mode alone (3 unknowns per sphere, fix nve/sphere/clm implicit normal): its
// operator is the translation block of the full operator of the same pairs with the
// tangential modes off, and its diagonal blocks are that operator's
TEST(LubricationOperator, SqueezeModeIsTheTranslationBlockWithoutTangentialModes)
{
  Cluster c = cluster(12, ResistanceSet::JeffreyOnishi, 8);
  const auto normal = dense<3>(c.pairs, c.n);
  for (PairTangential &t : c.pairs.tangential) t.sliding = t.tilt = 0.0;
  const auto full = dense<6>(c.pairs, c.n);
  const double scale = largest(full);
  for (int i = 0; i < c.n; i++)
    for (int j = 0; j < c.n; j++)
      for (int r = 0; r < 3; r++)
        for (int k = 0; k < 3; k++)
          EXPECT_NEAR(normal[3 * i + r][3 * j + k], full[6 * i + r][6 * j + k], 1e-13 * scale);
  std::vector<double> blocks(BLOCK<3> * c.n, 0.0);
  add_self_blocks<3>(c.pairs, 1.0, blocks.data(), [](int) { return true; });
  for (int i = 0; i < c.n; i++)
    for (int r = 0; r < 3; r++)
      for (int k = 0; k <= r; k++)
        EXPECT_NEAR(blocks[BLOCK<3> * i + packed_index(r, k)], normal[3 * i + r][3 * i + k],
                    1e-13 * scale);
}

// the Normal law's pair forces are central: u with spins only gives no force
TEST(LubricationOperator, NormalLawIgnoresSpins)
{
  const Cluster c = cluster(10, ResistanceSet::Normal, 2);
  std::vector<double> u(6 * c.n, 0.0), y(6 * c.n, 0.0);
  for (int i = 0; i < c.n; i++) u[6 * i + 3 + i % 3] = 1.0 + i;
  add_resistance_product<6>(c.pairs, u.data(), y.data(), [](int) { return true; });
  for (double v : y) EXPECT_EQ(v, 0.0);
}

// the block inverse of the preconditioner: A^-1 b against GSL's Cholesky solve, A A^-1 = I,
// and a block that is not positive definite refused
TEST(LubricationOperator, InverseOfASixBySixBlock)
{
  std::mt19937 g(9);
  std::normal_distribution<double> gauss;
  double a[6][6], b[6], x[6];
  for (int r = 0; r < 6; r++) {
    b[r] = gauss(g);
    for (int k = 0; k < 6; k++) a[r][k] = gauss(g);
  }
  // a a^T + I: symmetric positive definite
  double spd[6][6];
  for (int r = 0; r < 6; r++)
    for (int k = 0; k < 6; k++) {
      spd[r][k] = r == k ? 1.0 : 0.0;
      for (int m = 0; m < 6; m++) spd[r][k] += a[r][m] * a[k][m];
    }
  double inverse[BLOCK<6>];
  for (int r = 0; r < 6; r++)
    for (int k = 0; k <= r; k++) inverse[packed_index(r, k)] = spd[r][k];
  ASSERT_TRUE(invert_block<6>(inverse));
  block_product<6>(inverse, b, x);
  gsl_matrix *gm = gsl_matrix_alloc(6, 6);
  gsl_vector *gb = gsl_vector_alloc(6), *gx = gsl_vector_alloc(6);
  for (int r = 0; r < 6; r++) {
    gsl_vector_set(gb, r, b[r]);
    for (int k = 0; k < 6; k++) gsl_matrix_set(gm, r, k, spd[r][k]);
  }
  gsl_linalg_cholesky_decomp1(gm);
  gsl_linalg_cholesky_solve(gm, gb, gx);
  for (int r = 0; r < 6; r++)
    EXPECT_NEAR(x[r], gsl_vector_get(gx, r), 1e-12 * std::fabs(gsl_vector_get(gx, r)) + 1e-14);
  gsl_matrix_free(gm);
  gsl_vector_free(gb);
  gsl_vector_free(gx);
  for (int col = 0; col < 6; col++) {
    double column[6], e[6];
    for (int r = 0; r < 6; r++) column[r] = spd[r][col];
    block_product<6>(inverse, column, e);
    for (int r = 0; r < 6; r++) EXPECT_NEAR(e[r], r == col ? 1.0 : 0.0, 1e-12) << r << col;
  }

  double indefinite[BLOCK<6>] = {};
  indefinite[packed_index(0, 0)] = 1.0;
  indefinite[packed_index(1, 1)] = -1.0;
  EXPECT_FALSE(invert_block<6>(indefinite));
}

namespace {

// (M + a R) x = b of a cluster, the way fix nve/sphere/clm sets it up, in one process
struct DenseStep {
  const Cluster &c;
  double a;
  std::vector<double> factors;
  int products = 0;

  DenseStep(const Cluster &cl, double scale) : c(cl), a(scale), factors(BLOCK<6> * cl.n, 0.0)
  {
    add_self_blocks<6>(c.pairs, a, factors.data(), [](int) { return true; });
    for (int i = 0; i < c.n; i++) {
      add_mass_block<6>(mass(i), inertia(i), &factors[BLOCK<6> * i]);
      invert_block<6>(&factors[BLOCK<6> * i]);
    }
  }
  double mass(int i) const { return 4.0 / 3.0 * PI * std::pow(c.radius[i], 3); }
  double inertia(int i) const { return 0.4 * mass(i) * c.radius[i] * c.radius[i]; }
  std::size_t size() const { return 6 * c.n; }
  double apply(double *p, double *q)
  {
    products++;
    for (std::size_t k = 0; k < size(); k++) q[k] = 0.0;
    add_resistance_product<6>(c.pairs, p, q, [](int) { return true; });
    for (int i = 0; i < c.n; i++)
      for (int k = 0; k < 6; k++)
        q[6 * i + k] = (k < 3 ? mass(i) : inertia(i)) * p[6 * i + k] + a * q[6 * i + k];
    return dot(p, q);
  }
  double precondition(const double *r, double *z)
  {
    for (int i = 0; i < c.n; i++) block_product<6>(&factors[BLOCK<6> * i], r + 6 * i, z + 6 * i);
    return dot(r, z);
  }
  double dot(const double *x, const double *y) const
  {
    double s = 0.0;
    for (std::size_t k = 0; k < size(); k++) s += x[k] * y[k];
    return s;
  }
};

SolveWork work_of(std::size_t n)
{
  return {std::vector<double>(n), std::vector<double>(n), std::vector<double>(n),
          std::vector<double>(n)};
}

}    // namespace

// a step far beyond the explicit limit (a X(h_min)/m ~ 50): CG agrees with a dense solve
TEST(LubricationOperator, ConjugateGradientSolvesTheStep)
{
  const Cluster c = cluster(16, ResistanceSet::JeffreyOnishi, 4);
  DenseStep step(c, 2e-3);
  const std::size_t n = step.size();
  std::mt19937 g(1);
  std::normal_distribution<double> gauss;
  std::vector<double> b(n), x(n, 0.0);
  for (double &v : b) v = gauss(g);

  // the dense reference: A from applying the operator to unit vectors, GSL's LU
  gsl_matrix *A = gsl_matrix_alloc(n, n);
  for (std::size_t col = 0; col < n; col++) {
    std::vector<double> e(n, 0.0), q(n);
    e[col] = 1.0;
    step.apply(e.data(), q.data());
    for (std::size_t row = 0; row < n; row++) gsl_matrix_set(A, row, col, q[row]);
  }
  gsl_vector *gb = gsl_vector_alloc(n), *gx = gsl_vector_alloc(n);
  for (std::size_t k = 0; k < n; k++) gsl_vector_set(gb, k, b[k]);
  gsl_permutation *perm = gsl_permutation_alloc(n);
  int sign = 0;
  gsl_linalg_LU_decomp(A, perm, &sign);
  gsl_linalg_LU_solve(A, perm, gb, gx);

  SolveWork w = work_of(n);
  step.products = 0;
  const SolveResult res = conjugate_gradient(step, b, x, false, 1e-12, 500, w);
  EXPECT_TRUE(res.converged);
  EXPECT_LT(res.residual, 1e-12);
  EXPECT_EQ(step.products, res.iterations);
  EXPECT_LT(res.iterations, static_cast<int>(n));
  double err = 0.0, ref = 0.0;
  for (std::size_t k = 0; k < n; k++) {
    err = std::max(err, std::fabs(x[k] - gsl_vector_get(gx, k)));
    ref = std::max(ref, std::fabs(gsl_vector_get(gx, k)));
  }
  EXPECT_LT(err, 1e-9 * ref);
  std::printf("CG: %d iterations for %zu unknowns, residual %.2g, error %.2g\n",
              res.iterations, n, res.residual, err / ref);

  // warm start at the solution: nothing to do
  const SolveResult again = conjugate_gradient(step, b, x, true, 1e-10, 500, w);
  EXPECT_TRUE(again.converged);
  EXPECT_EQ(again.iterations, 0);

  // b = 0: x = 0 without iterations
  std::vector<double> zero(n, 0.0), x0(n, 1.0);
  const SolveResult none = conjugate_gradient(step, zero, x0, true, 1e-10, 500, w);
  EXPECT_TRUE(none.converged);
  EXPECT_EQ(none.iterations, 0);
  for (double v : x0) EXPECT_EQ(v, 0.0);

  // a NaN in b: not converged, residual NaN
  std::vector<double> bad = b, xb(n, 0.0);
  bad[7] = NAN;
  const SolveResult nan = conjugate_gradient(step, bad, xb, false, 1e-10, 500, w);
  EXPECT_FALSE(nan.converged);
  EXPECT_TRUE(std::isnan(nan.residual));

  // the iteration cap: not converged, the residual reached
  std::vector<double> xc(n, 0.0);
  const SolveResult capped = conjugate_gradient(step, b, xc, false, 1e-14, 2, w);
  EXPECT_FALSE(capped.converged);
  EXPECT_EQ(capped.iterations, 2);
  EXPECT_GT(capped.residual, 1e-14);

  gsl_permutation_free(perm);
  gsl_vector_free(gb);
  gsl_vector_free(gx);
  gsl_matrix_free(A);
}
