// SPDX-License-Identifier: GPL-2.0-only
// Kernel tests: lubrication resistances and the CLM contact law, without LAMMPS.
// Expected resistances come from jeffrey_onishi_reference.h (the published
// forms, written independently of the kernel) and textbook limits.

#include "contact_law.h"
#include "finite_check.h"
#include "lubrication_law.h"
#include "jeffrey_onishi_reference.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

using namespace LubeCLM;
using namespace JeffreyOnishiReference;

namespace {

struct Case {
  double ai, aj, h;
};

class JeffreyOnishiForms : public ::testing::TestWithParam<Case> {};

}    // namespace

TEST_P(JeffreyOnishiForms, SqueezeShearPumpMatchPublishedForms)
{
  const Case c = GetParam();
  const double l = c.aj / c.ai;
  const double xi = 2.0 * c.h / (c.ai + c.aj);
  // the pump is a resistance of the typeset law (resistance seed, pump kk);
  // squeeze and shear are the same numbers in both Jeffrey-Onishi laws
  const Resistance r = resistance(c.ai, c.aj, c.h, ResistanceSet::Seed, PumpForm::KimKarrila);
  const Resistance jo = resistance(c.ai, c.aj, c.h, ResistanceSet::JeffreyOnishi, PumpForm::KimKarrila);
  EXPECT_EQ(jo.squeeze_i, r.squeeze_i);
  EXPECT_EQ(jo.shear_i, r.shear_i);
  EXPECT_NEAR(r.squeeze_i, c.ai * X11A(l, xi), 1e-12 * c.ai * X11A(l, xi));
  EXPECT_NEAR(r.shear_i, c.ai * Y11A(l, xi), 1e-12 * c.ai * Y11A(l, xi));
  EXPECT_NEAR(r.pump_i, Y11C(l, xi), 1e-12 * Y11C(l, xi));
  // sphere j sees lambda' = 1/lambda and its own radius: same squeeze and shear
  EXPECT_NEAR(r.squeeze_j, c.aj * X11A(1.0 / l, xi), 1e-12 * r.squeeze_j);
  EXPECT_NEAR(r.shear_j, c.aj * Y11A(1.0 / l, xi), 1e-12 * r.shear_j);
  EXPECT_NEAR(r.pump_j, Y11C(1.0 / l, xi), 1e-12 * r.pump_j);
}

INSTANTIATE_TEST_SUITE_P(BetaOneAndOnePointFour, JeffreyOnishiForms,
                         ::testing::Values(Case{0.5, 0.5, 1e-3}, Case{0.5, 0.5, 2e-2},
                                           Case{0.5, 0.7, 1e-3}, Case{0.5, 0.7, 2e-2},
                                           Case{0.7, 0.5, 5e-3}, Case{1.0, 1.4, 0.03}));

TEST(JeffreyOnishi, EqualSpheresTextbookValues)
{
  // Kim & Karrila (1991) Table 9.3 / eq. 9.27 for equal spheres
  for (double xi : {1e-4, 1e-3, 1e-2, 5e-2}) {
    const double L = std::log(1.0 / xi);
    const double a = 0.5, h = xi * a;
    const Resistance r = resistance(a, a, h, ResistanceSet::Seed, PumpForm::KimKarrila);
    EXPECT_NEAR(r.squeeze_i / a, 0.25 / xi + 9.0 / 40.0 * L + 3.0 / 112.0 * xi * L, 1e-12 / xi);
    EXPECT_NEAR(r.shear_i / a, L / 6.0, 1e-12 * L);
    EXPECT_NEAR(r.pump_i, 0.2 * L + 47.0 / 250.0 * xi * L, 1e-12 * L);
  }
}

TEST(JeffreyOnishi, ReynoldsLimit)
{
  // F = 6 pi eta (a_i a_j/(a_i+a_j))^2 v / h as h -> 0, for any size ratio
  for (double beta : {1.0, 1.4, 3.0}) {
    const double ai = 0.5, aj = beta * ai, h = 1e-7;
    const double reynolds = std::pow(ai * aj / (ai + aj), 2) / h;
    const Resistance r = resistance(ai, aj, h, ResistanceSet::JeffreyOnishi, PumpForm::KimKarrila);
    EXPECT_NEAR(r.squeeze_i / reynolds, 1.0, 1e-4) << "beta " << beta;
    // the paper's typeset leading term beta^2/(1+beta)^2 d_i^2/(2h) is twice this
    const double seed_typeset = beta * beta / std::pow(1.0 + beta, 2) * (2 * ai) * (2 * ai) / (2 * h);
    EXPECT_NEAR(seed_typeset / reynolds, 2.0, 1e-12);
  }
}

TEST(JeffreyOnishi, SymmetricUnderExchangeBitwise)
{
  for (double h : {1e-4, 3.7e-3, 0.02}) {
    const Resistance ij = resistance(0.5, 0.7, h, ResistanceSet::Seed, PumpForm::KimKarrila);
    const Resistance ji = resistance(0.7, 0.5, h, ResistanceSet::Seed, PumpForm::KimKarrila);
    EXPECT_EQ(ij.squeeze_i, ji.squeeze_i);
    EXPECT_EQ(ij.squeeze_i, ij.squeeze_j);
    EXPECT_EQ(ij.shear_i, ji.shear_j);
    EXPECT_EQ(ij.pump_i, ji.pump_j);
    EXPECT_EQ(ij.pump_j, ji.pump_i);
    // the pair resistance's modes are properties of the pair: the same for both orders
    const Resistance pij = resistance(0.5, 0.7, h, ResistanceSet::JeffreyOnishi, PumpForm::KimKarrila);
    const Resistance pji = resistance(0.7, 0.5, h, ResistanceSet::JeffreyOnishi, PumpForm::KimKarrila);
    EXPECT_EQ(pij.sliding, pji.sliding);
    EXPECT_EQ(pij.tilt, pji.tilt);
  }
}

TEST(SeedPump, PaperLeadingCoefficient)
{
  // beta(4+beta)/(10(1+beta)^2) ln(1/xi), the seed's eq. (resistances c)
  for (double beta : {1.0, 1.4}) {
    const double ai = 0.5, aj = beta * ai, xi = 1e-6, h = xi * (ai + aj) / 2;
    const Resistance r = resistance(ai, aj, h, ResistanceSet::Seed, PumpForm::Seed);
    const double lead = beta * (4 + beta) / (10 * std::pow(1 + beta, 2)) * std::log(1 / xi);
    EXPECT_NEAR(r.pump_i / lead, 1.0, 1e-4);
  }
}

TEST(StockPoly, EqualSpheresCoincideWithJeffreyOnishi)
{
  // for equal spheres h/a_i = xi and the two sets are the same functions
  for (double h : {5e-4, 1e-2}) {
    const Resistance jo = resistance(0.5, 0.5, h, ResistanceSet::Seed, PumpForm::KimKarrila);
    const Resistance po = resistance(0.5, 0.5, h, ResistanceSet::StockPoly, PumpForm::KimKarrila);
    EXPECT_NEAR(po.squeeze_i, jo.squeeze_i, 1e-12 * jo.squeeze_i);
    EXPECT_NEAR(po.shear_i, jo.shear_i, 1e-12 * jo.shear_i);
    EXPECT_NEAR(po.pump_i, jo.pump_i, 1e-12 * jo.pump_i);
  }
}

TEST(StockPoly, UnequalSpheresBreakThirdLaw)
{
  // lubricate/poly normalises each side of a pair by that sphere's own radius, so the two
  // forces of an unequal pair differ
  const double ai = 0.5, aj = 1.0, h = 0.01;
  const Resistance po = resistance(ai, aj, h, ResistanceSet::StockPoly, PumpForm::KimKarrila);
  EXPECT_GT(std::fabs(po.squeeze_i - po.squeeze_j), 0.05 * po.squeeze_i);
  // stock's O(log) squeeze term has no beta: (1+7b+b^2)/(5(1+b)^3) ln(a_i/h)
  const double b = aj / ai, hs = h / ai;
  const double expect = ai * (b * b / std::pow(1 + b, 2) / hs +
                              (1 + 7 * b + b * b) / (5 * std::pow(1 + b, 3)) * std::log(1 / hs) +
                              (1 + 18 * b - 29 * b * b + 18 * b * b * b + std::pow(b, 4)) /
                                  (21 * std::pow(1 + b, 4)) * hs * std::log(1 / hs));
  EXPECT_NEAR(po.squeeze_i, expect, 1e-12 * expect);
}

// ------------------------------------------------------------------ contacts

namespace {

const double del_x[3] = {1.0, 0.0, 0.0};    // contact normal along x, r = 1

ContactForce touch(const ContactCoeffs &c, FrictionRule rule, double overlap, double shear[3],
                   const double vt[3], double dt, HistoryMode mode)
{
  const Separation sep = separation(del_x);    // r = 1
  return contact_force(c, rule, sep, sep.r + overlap, vt, dt, shear, mode);
}

}    // namespace

TEST(Contact, HookeanNormalForce)
{
  const ContactCoeffs c = {1000.0, 0.0, 0.0, 0.0};
  double shear[3] = {0, 0, 0};
  const double vt[3] = {0, 0, 0};
  const ContactForce f = touch(c, FrictionRule::CLM, 1e-3, shear, vt, 1e-4, HistoryMode::Advance);
  EXPECT_NEAR(f.fn, 1.0, 1e-12);
  EXPECT_NEAR(f.fn_over_r, 1.0, 1e-12);    // F_i = +x: pushes i away from j
}

TEST(Contact, FrictionlessJustBelowCriticalLoad)
{
  const ContactCoeffs c = {1000.0, 500.0, 1.0, 1.0};
  double shear[3] = {1e-5, 2e-5, 0.0};    // an old spring: collapses when frictionless
  const double vt[3] = {0.0, 1.0, 0.0};
  const ContactForce f = touch(c, FrictionRule::CLM, 0.999e-3, shear, vt, 1e-4, HistoryMode::Advance);
  EXPECT_FALSE(f.frictional);
  EXPECT_EQ(f.ft[0], 0.0);
  EXPECT_EQ(f.ft[1], 0.0);
  EXPECT_EQ(shear[1], 0.0);
}

TEST(Contact, FrictionalJustAboveCriticalLoad)
{
  const ContactCoeffs c = {1000.0, 500.0, 1.0, 1.0};
  double shear[3] = {0.0, 0.0, 0.0};
  const double vt[3] = {0.0, 1.0, 0.0};
  const double dt = 1e-4;
  const ContactForce f = touch(c, FrictionRule::CLM, 1.001e-3, shear, vt, dt, HistoryMode::Advance);
  EXPECT_TRUE(f.frictional);
  // spring u = vt dt, well below the Coulomb limit mu |F_n| = 1.001
  EXPECT_DOUBLE_EQ(shear[1], 1.0 * dt);
  EXPECT_DOUBLE_EQ(f.ft[1], -500.0 * dt);
}

TEST(Contact, CoulombCapRescalesSpring)
{
  const ContactCoeffs c = {1000.0, 500.0, 0.5, 0.0};
  double shear[3] = {0.0, 0.01, 0.0};    // kt u = 5 > mu F_n = 1
  const double vt[3] = {0.0, 0.0, 0.0};
  const ContactForce f = touch(c, FrictionRule::CLM, 2e-3, shear, vt, 1e-4, HistoryMode::Advance);
  EXPECT_NEAR(std::fabs(f.ft[1]), 0.5 * 2.0, 1e-14);
  EXPECT_NEAR(500.0 * shear[1], 1.0, 1e-14);    // the spring now sits at the limit
}

TEST(Contact, LfdemRuleSubtractsCriticalLoad)
{
  const ContactCoeffs c = {1000.0, 500.0, 1.0, 1.5};
  double shear[3] = {0.0, 0.01, 0.0};
  const double vt[3] = {0.0, 0.0, 0.0};
  const ContactForce f = touch(c, FrictionRule::LFDEM, 2e-3, shear, vt, 1e-4, HistoryMode::Advance);
  EXPECT_NEAR(std::fabs(f.ft[1]), 1.0 * (2.0 - 1.5), 1e-14);
  double shear2[3] = {0.0, 0.01, 0.0};
  const ContactForce g = touch(c, FrictionRule::CLM, 2e-3, shear2, vt, 1e-4, HistoryMode::Advance);
  EXPECT_NEAR(std::fabs(g.ft[1]), 2.0, 1e-14);
}

TEST(Contact, SpringProjectedIntoTangentPlane)
{
  const ContactCoeffs c = {1000.0, 500.0, 1.0, 0.0};
  double shear[3] = {3e-5, 1e-5, -2e-5};    // has a normal (x) part after the normal rotated
  const double vt[3] = {0.0, 0.0, 0.0};
  const ContactForce f = touch(c, FrictionRule::CLM, 1e-3, shear, vt, 1e-4, HistoryMode::Advance);
  EXPECT_EQ(shear[0], 0.0);
  EXPECT_DOUBLE_EQ(shear[1], 1e-5);
  EXPECT_DOUBLE_EQ(shear[2], -2e-5);
  EXPECT_EQ(f.ft[0], 0.0);
}

TEST(Contact, HoldAndReadOnlyModes)
{
  const ContactCoeffs c = {1000.0, 500.0, 0.5, 0.0};
  const double vt[3] = {0.0, 1.0, 0.0};
  double held[3] = {0.0, 0.01, 0.0};
  touch(c, FrictionRule::CLM, 2e-3, held, vt, 1e-4, HistoryMode::Hold);
  EXPECT_NEAR(500.0 * held[1], 1.0, 1e-14);    // rescaled, not advanced
  double kept[3] = {0.0, 0.01, 0.0};
  const ContactForce f = touch(c, FrictionRule::CLM, 2e-3, kept, vt, 1e-4, HistoryMode::ReadOnly);
  EXPECT_EQ(kept[1], 0.01);
  EXPECT_NEAR(std::fabs(f.ft[1]), 1.0, 1e-14);
}

// all_finite: one NaN, +inf or -inf anywhere in either array, at every position of lengths
// that are and are not a multiple of its 8 lanes, is found; huge finite values are not
TEST(FiniteCheck, FindsEveryNonFiniteValue)
{
  const double bad[3] = {std::numeric_limits<double>::quiet_NaN(),
                         std::numeric_limits<double>::infinity(),
                         -std::numeric_limits<double>::infinity()};
  for (long n : {1L, 7L, 8L, 9L, 23L, 24L}) {
    std::vector<double> a(n, 1.7e308), b(n, -1.7e308);
    EXPECT_TRUE(all_finite(a.data(), b.data(), n)) << n;
    for (long m = 0; m < n; m++)
      for (double x : bad) {
        a[m] = x;
        EXPECT_FALSE(all_finite(a.data(), b.data(), n)) << n << " " << m << " " << x;
        a[m] = 1.7e308;
        b[m] = x;
        EXPECT_FALSE(all_finite(a.data(), b.data(), n)) << n << " " << m << " " << x;
        b[m] = -1.7e308;
      }
  }
  EXPECT_TRUE(all_finite(nullptr, nullptr, 0));
}
