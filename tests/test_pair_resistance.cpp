// SPDX-License-Identifier: GPL-2.0-only
// The pair resistance of lubrication_law.h as a whole, without LAMMPS: the
// 12x12 matrix that maps the velocities (v_i, w_i, v_j, w_j) of two spheres to
// minus their forces and torques, built by applying unit velocities to
// pair_forces(). Checked against the published Jeffrey-Onishi log terms
// (jeffrey_onishi_reference.h) and against the laws any resistance must obey:
// reciprocity (a symmetric matrix), no energy gain (positive semi-definite),
// momentum and angular momentum conservation, no force on a rigidly moving
// pair. The paper's typeset law (resistance seed) is shown to break them.

#include "jeffrey_onishi_reference.h"
#include "lubrication_law.h"

#include <gsl/gsl_eigen.h>
#include <gsl/gsl_matrix.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

using namespace LubeCLM;
using namespace JeffreyOnishiReference;

namespace {

const double PI = 3.14159265358979323846;
const double ETA = 1.0, DRAG = 6 * PI * ETA, SPIN = 8 * PI * ETA;

struct Pair {
  double ai, aj, h;
  double n[3];    // unit vector from j to i
};

Pair make_pair(double ai, double aj, double h)
{
  // an off-axis direction, so that no component is trivially zero
  const double d[3] = {0.48, -0.6, 0.64};
  const double norm = std::sqrt(dot3(d, d));
  return {ai, aj, h, {d[0] / norm, d[1] / norm, d[2] / norm}};
}

// velocities as one 12-vector: v_i, w_i, v_j, w_j
using Vec12 = std::array<double, 12>;

// generalized forces as one 12-vector: F_i, T_i, F_j, T_j
Vec12 generalized_force(ResistanceSet law, const Pair &p, const Vec12 &u)
{
  const ResistanceCoeffs c = resistance_coeffs(p.ai, p.aj, law, PumpForm::KimKarrila);
  const Resistance r = resistance(c, std::max(p.h, 1e-300));
  const double vij[3] = {u[0] - u[6], u[1] - u[7], u[2] - u[8]};
  const LubricationForces f = pair_forces(law, c, r, p.n, vij, &u[3], &u[9], DRAG, SPIN);
  Vec12 out;
  for (int k = 0; k < 3; k++) {
    out[k] = f.fi[k];
    out[3 + k] = f.ti[k];
    out[6 + k] = f.fj[k];
    out[9 + k] = f.tj[k];
  }
  return out;
}

// R with -(F, T) = R (v, w)
std::array<Vec12, 12> resistance_matrix(ResistanceSet law, const Pair &p)
{
  std::array<Vec12, 12> R{};
  for (int col = 0; col < 12; col++) {
    Vec12 u{};
    u[col] = 1.0;
    const Vec12 f = generalized_force(law, p, u);
    for (int row = 0; row < 12; row++) R[row][col] = -f[row];
  }
  return R;
}

double max_abs(const std::array<Vec12, 12> &R)
{
  double m = 0.0;
  for (const auto &row : R)
    for (double v : row) m = std::max(m, std::fabs(v));
  return m;
}

double asymmetry(const std::array<Vec12, 12> &R)
{
  double m = 0.0;
  for (int a = 0; a < 12; a++)
    for (int b = 0; b < 12; b++) m = std::max(m, std::fabs(R[a][b] - R[b][a]));
  return m / max_abs(R);
}

// smallest eigenvalue of the symmetric part, relative to the largest |entry|
double smallest_eigenvalue(const std::array<Vec12, 12> &R)
{
  gsl_matrix *m = gsl_matrix_alloc(12, 12);
  for (int a = 0; a < 12; a++)
    for (int b = 0; b < 12; b++) gsl_matrix_set(m, a, b, 0.5 * (R[a][b] + R[b][a]));
  gsl_vector *eval = gsl_vector_alloc(12);
  gsl_eigen_symm_workspace *w = gsl_eigen_symm_alloc(12);
  gsl_eigen_symm(m, eval, w);
  const double lowest = gsl_vector_min(eval);
  gsl_eigen_symm_free(w);
  gsl_vector_free(eval);
  gsl_matrix_free(m);
  return lowest / max_abs(R);
}

// gap from the symmetric xi = 2h/(a_i + a_j)
double gap_of(double ai, double aj, double xi)
{
  return 0.5 * xi * (ai + aj);
}

struct Ratio {
  double beta;
};

class PublishedRotation : public ::testing::TestWithParam<Ratio> {};

}    // namespace

// The rotational resistances of the default law are the published log terms.
// At xi = 1e-6 the law's only other term (Y11A's O(xi ln) correction on the
// sliding mode) is a relative 1e-6: held to 1e-5.
TEST_P(PublishedRotation, Y11B_Y11C_Y12C_LogTerms)
{
  const double ai = 0.5, aj = GetParam().beta * ai, l = aj / ai, xi = 1e-6;
  const Pair p = make_pair(ai, aj, gap_of(ai, aj, xi));
  // a spin of i perpendicular to n
  const double w[3] = {p.n[1], -p.n[0], 0.0};
  const double wnorm = std::sqrt(dot3(w, w));
  Vec12 u{};
  for (int k = 0; k < 3; k++) u[3 + k] = w[k] / wnorm;
  const Vec12 f = generalized_force(ResistanceSet::JeffreyOnishi, p, u);
  double n_x_w[3];
  cross3(p.n, &u[3], n_x_w);
  for (int k = 0; k < 3; k++) {
    const double fi = 4 * PI * ETA * ai * ai * Y11B_log(l, xi) * n_x_w[k];
    const double ti = -8 * PI * ETA * ai * ai * ai * Y11C_log(l, xi) * u[3 + k];
    const double tj = -PI * ETA * std::pow(ai + aj, 3) * Y12C_log(l, xi) * u[3 + k];
    const double fscale = 4 * PI * ETA * ai * ai * std::fabs(Y11B_log(l, xi));
    const double tscale = 8 * PI * ETA * ai * ai * ai * Y11C_log(l, xi);
    EXPECT_NEAR(f[k], fi, 1e-5 * fscale) << "F_i component " << k;
    EXPECT_NEAR(f[6 + k], -fi, 1e-5 * fscale) << "F_j component " << k;
    EXPECT_NEAR(f[3 + k], ti, 1e-5 * tscale) << "T_i component " << k;
    EXPECT_NEAR(f[9 + k], tj, 1e-5 * tscale) << "T_j component " << k;
  }
}

// Pure translation: the shear force is a_i Y11A in full, O(xi ln) term included.
TEST_P(PublishedRotation, TranslationIsY11A)
{
  const double ai = 0.5, aj = GetParam().beta * ai, l = aj / ai;
  for (double xi : {1e-3, 2e-2, 0.1}) {
    const Pair p = make_pair(ai, aj, gap_of(ai, aj, xi));
    const double t[3] = {p.n[1], -p.n[0], 0.0};    // tangential, not unit
    Vec12 u{};
    for (int k = 0; k < 3; k++) u[k] = 0.3 * t[k] + 0.1 * p.n[k];
    const Vec12 f = generalized_force(ResistanceSet::JeffreyOnishi, p, u);
    for (int k = 0; k < 3; k++) {
      const double expect = -DRAG * ai * (Y11A(l, xi) * 0.3 * t[k] + X11A(l, xi) * 0.1 * p.n[k]);
      EXPECT_NEAR(f[k], expect, 1e-12 * DRAG * ai * X11A(l, xi) * 0.1) << "xi " << xi;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(BetaOneAndOnePointFour, PublishedRotation,
                         ::testing::Values(Ratio{1.0}, Ratio{1.4}, Ratio{1.0 / 1.4}));

// LF_DEM's contact dashpot (ContactDashpot with relaxation_time t_r): the squeeze's leading
// 1/xi coefficient, a_i 2 lambda^2/(1 + lambda)^3 (Jeffrey & Onishi's g1), times 4 kn t_r /
// (6 pi eta a) for its length unit a; for two spheres of that radius the normal resistance
// 6 pi eta times it is kn t_r (the overlap relaxes in t_r), independent of eta.
TEST(PairResistance, LfdemDashpotRelaxesInItsTime)
{
  const double pi = 3.14159265358979323846, kn = 2.0e4, t_r = 0.02;
  for (double eta : {1.0, 0.37}) {
    const LubeCLM::ResistanceCoeffs equal =
        LubeCLM::resistance_coeffs(0.5, 0.5, LubeCLM::ResistanceSet::JeffreyOnishi, LubeCLM::PumpForm::KimKarrila);
    const double factor = LubeCLM::dashpot_factor(kn, t_r, eta, 0.5);
    EXPECT_NEAR(6.0 * pi * eta * LubeCLM::dashpot_squeeze(equal, factor), kn * t_r, 1e-9 * kn * t_r);
    // unequal spheres (0.5, 0.7) in the unit a = 0.5: a_i g1(lambda) 4 kn t_r / (6 pi eta a)
    const LubeCLM::ResistanceCoeffs unequal =
        LubeCLM::resistance_coeffs(0.5, 0.7, LubeCLM::ResistanceSet::JeffreyOnishi, LubeCLM::PumpForm::KimKarrila);
    const double l = 0.7 / 0.5, g1 = 2.0 * l * l / std::pow(1.0 + l, 3);
    EXPECT_NEAR(LubeCLM::dashpot_squeeze(unequal, factor), 0.5 * g1 * 4.0 * kn * t_r / (6.0 * pi * eta * 0.5),
                1e-12);
  }
}

TEST(PairResistance, SymmetricAndPositiveSemiDefinite)
{
  for (double beta : {1.0, 1.4, 1.0 / 1.4, 3.0})
    for (double hd : {1e-3, 1e-2, 0.05}) {
      const double ai = 0.5, aj = beta * ai;
      const Pair p = make_pair(ai, aj, hd * pair_diameter(ai, aj));
      const auto R = resistance_matrix(ResistanceSet::JeffreyOnishi, p);
      EXPECT_LT(asymmetry(R), 1e-13) << "beta " << beta << " h/d_ij " << hd;
      EXPECT_GT(smallest_eigenvalue(R), -1e-13) << "beta " << beta << " h/d_ij " << hd;
    }
}

TEST(PairResistance, TypesetLawIsNeitherReciprocalNorDissipative)
{
  // what the default replaced: a force-free spin, a spin-free force
  const Pair p = make_pair(0.5, 0.7, 0.01 * pair_diameter(0.5, 0.7));
  const auto R = resistance_matrix(ResistanceSet::Seed, p);
  EXPECT_GT(asymmetry(R), 1e-2);
  EXPECT_LT(smallest_eigenvalue(R), -1e-3);
}

TEST(PairResistance, MomentumConservedExactly)
{
  const Pair p = make_pair(0.5, 0.7, 0.004);
  const Vec12 u = {0.3, -0.2, 0.1, 0.1, -0.4, 0.3, -0.1, 0.05, 0.0, -0.2, 0.1, 0.5};
  const Vec12 f = generalized_force(ResistanceSet::JeffreyOnishi, p, u);
  for (int k = 0; k < 3; k++) EXPECT_EQ(f[k], -f[6 + k]);
}

// T_i + T_j + r_ij x F_i = 0 up to O(h/a): the torques act at the surfaces, not
// at the point that divides r in the ratio of the radii.
TEST(PairResistance, AngularMomentumConservedToOrderH)
{
  const Vec12 u = {0.3, -0.2, 0.1, 0.1, -0.4, 0.3, -0.1, 0.05, 0.0, -0.2, 0.1, 0.5};
  for (double beta : {1.0, 1.4}) {
    const double ai = 0.5, aj = beta * ai;
    double previous = 0.0;
    for (double hd : {1e-2, 1e-3, 1e-4}) {
      const Pair p = make_pair(ai, aj, hd * pair_diameter(ai, aj));
      const Vec12 f = generalized_force(ResistanceSet::JeffreyOnishi, p, u);
      const double r = ai + aj + p.h;
      const double rn[3] = {r * p.n[0], r * p.n[1], r * p.n[2]};
      double r_x_f[3];
      cross3(rn, &f[0], r_x_f);
      double residual = 0.0, scale = 0.0;
      for (int k = 0; k < 3; k++) {
        residual = std::max(residual, std::fabs(f[3 + k] + f[9 + k] + r_x_f[k]));
        scale = std::max({scale, std::fabs(f[3 + k]), std::fabs(f[9 + k]), std::fabs(r_x_f[k])});
      }
      const double relative = residual / scale;
      EXPECT_LT(relative, 2.0 * p.h / r) << "beta " << beta << " h/d_ij " << hd;
      if (previous > 0.0) EXPECT_LT(relative, 0.2 * previous) << "not O(h) at h/d_ij " << hd;
      previous = relative;
    }
  }
}

// Rigid motion (translation U plus rotation Omega about any point): the two
// surfaces facing each other move together up to O(h), so the force is O(h/a)
// of the sliding resistance times |Omega| a. The typeset law feels the
// translational part of the rotation in full.
TEST(PairResistance, RigidBodyMotionFeelsNoForce)
{
  const double U[3] = {0.2, -0.7, 0.4}, W[3] = {0.3, 0.5, -0.8}, origin[3] = {1.3, -0.4, 2.0};
  for (double beta : {1.0, 1.4, 1.0 / 1.4}) {
    const double ai = 0.5, aj = beta * ai;
    const Pair p = make_pair(ai, aj, 1e-3 * pair_diameter(ai, aj));
    const double r = ai + aj + p.h;
    const double xj[3] = {0.1, 0.2, 0.3};
    const double xi[3] = {xj[0] + r * p.n[0], xj[1] + r * p.n[1], xj[2] + r * p.n[2]};
    Vec12 u{};
    for (const auto &[x, off] : {std::pair<const double *, int>{xi, 0}, {xj, 6}}) {
      const double arm[3] = {x[0] - origin[0], x[1] - origin[1], x[2] - origin[2]};
      double w_x_arm[3];
      cross3(W, arm, w_x_arm);
      for (int k = 0; k < 3; k++) {
        u[off + k] = U[k] + w_x_arm[k];
        u[off + 3 + k] = W[k];
      }
    }
    const ResistanceCoeffs c = resistance_coeffs(ai, aj, ResistanceSet::JeffreyOnishi, PumpForm::KimKarrila);
    const double scale = DRAG * resistance(c, p.h).sliding * std::sqrt(dot3(W, W)) * ai;
    const Vec12 f = generalized_force(ResistanceSet::JeffreyOnishi, p, u);
    const Vec12 seed = generalized_force(ResistanceSet::Seed, p, u);
    double fmax = 0.0, seedmax = 0.0;
    for (int k = 0; k < 3; k++) {
      fmax = std::max(fmax, std::fabs(f[k]));
      seedmax = std::max(seedmax, std::fabs(seed[k]));
    }
    EXPECT_LT(fmax / scale, 2.0 * p.h / ai) << "beta " << beta;
    EXPECT_GT(seedmax / scale, 0.5) << "beta " << beta;
  }
}

// Dissipation -(F.v + T.w) = C_s |s|^2 + C_e |e|^2 + squeeze (v.n)^2 >= 0 for any motion.
TEST(PairResistance, DissipationIsTheTwoModesAndTheSqueeze)
{
  const double ai = 0.5, aj = 0.7;
  const Pair p = make_pair(ai, aj, 0.003);
  const Vec12 u = {0.3, -0.2, 0.1, 0.1, -0.4, 0.3, -0.1, 0.05, 0.0, -0.2, 0.1, 0.5};
  const Vec12 f = generalized_force(ResistanceSet::JeffreyOnishi, p, u);
  double power = 0.0;
  for (int k = 0; k < 12; k++) power -= f[k] * u[k];
  // the modes by hand
  const double *n = p.n;
  const double vij[3] = {u[0] - u[6], u[1] - u[7], u[2] - u[8]};
  const double vn = dot3(vij, n);
  const double astar = ai * aj / (ai + aj), t = 0.5 * (1 / aj - 1 / ai);
  double ws[3], wd[3], s[3], e[3], ws_x_n[3], wd_x_n[3];
  for (int k = 0; k < 3; k++) {
    ws[k] = ai * u[3 + k] + aj * u[9 + k];
    wd[k] = (ai * u[3 + k] - aj * u[9 + k]) / (2 * astar);
  }
  cross3(ws, n, ws_x_n);
  cross3(wd, n, wd_x_n);
  for (int k = 0; k < 3; k++) {
    const double vt = vij[k] - vn * n[k];
    s[k] = vt - ws_x_n[k];
    e[k] = t * vt - wd_x_n[k];
  }
  const double l = aj / ai, xi = 2 * p.h / (ai + aj), L = std::log(1 / xi);
  const double g3 = Y11A(l, xi) - 4.0 * l * (2 + l + 2 * l * l) / (15 * std::pow(1 + l, 3)) * L;
  const double cs = 2 * PI * ETA * astar * L + DRAG * ai * g3;
  const double ce = 24.0 / 5.0 * PI * ETA * std::pow(astar, 3) * L;
  const double squeeze = DRAG * ai * X11A(l, xi);
  const double expect = cs * dot3(s, s) + ce * dot3(e, e) + squeeze * vn * vn;
  EXPECT_NEAR(power, expect, 1e-12 * expect);
  EXPECT_GT(power, 0.0);
}

// Stock lubricate/poly's law: the shear force acts on the relative surface
// velocity, so counter-rotating equal spheres (surfaces moving together) feel
// no force, co-rotating ones do.
TEST(PairResistance, StockLawUsesSurfaceVelocities)
{
  const Pair p = make_pair(0.5, 0.5, 0.005);
  const double w[3] = {p.n[1], -p.n[0], 0.0};
  Vec12 counter{}, co{};
  for (int k = 0; k < 3; k++) {
    counter[3 + k] = w[k];
    counter[9 + k] = -w[k];
    co[3 + k] = co[9 + k] = w[k];
  }
  const Vec12 fc = generalized_force(ResistanceSet::StockPoly, p, counter);
  const Vec12 fo = generalized_force(ResistanceSet::StockPoly, p, co);
  for (int k = 0; k < 3; k++) EXPECT_EQ(fc[k], 0.0);
  EXPECT_GT(std::sqrt(fo[0] * fo[0] + fo[1] * fo[1] + fo[2] * fo[2]), 1e-2);
}
