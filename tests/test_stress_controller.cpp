// SPDX-License-Identifier: GPL-2.0-only
// The stress controller of fix deform/stress/clm without LAMMPS, on a
// Newtonian "material" sigma = eta gdot, against the analytic response of the
// linearised loop.

#include "stress_controller.h"

#include <gtest/gtest.h>

#include <cmath>

using LubeCLM::StressControlSettings;
using LubeCLM::StressController;

namespace {

StressControlSettings defaults(double target)
{
  return {target, 20.0, 0.0125, 0.0, 1e300};
}

}    // namespace

// x = ln(gdot/gdot*), s = sigma_avg/sigma_t - 1 obey x' = -k s, s' = (x - s)/g_a
// to first order (per unit strain); with k = 1/(4 g_a) (the defaults) and
// s(0) = 0 this is critically damped: x = x0 (1 + gamma/(2 g_a)) exp(-gamma/(2 g_a)).
TEST(StressController, NewtonianResponseIsTheCriticallyDampedLoop)
{
  const double eta = 37.0, target = 2.0, rate_star = target / eta;
  const double x0 = 1e-3;
  StressController c(defaults(target), rate_star * std::exp(x0));
  const double dt = 1e-4, ga = c.settings.average;
  double gamma = 0.0, worst = 0.0;
  while (gamma < 0.2) {
    gamma += std::fabs(c.rate) * dt;
    c.step(eta * c.rate, dt);
    const double x = std::log(c.rate / rate_star);
    const double expected = x0 * (1.0 + gamma / (2 * ga)) * std::exp(-gamma / (2 * ga));
    worst = std::max(worst, std::fabs(x - expected));
  }
  // nonlinear terms O(x0^2) and the strain step O(gdot dt / g_a) ~ 4e-4 relative
  EXPECT_LT(worst, 0.01 * x0);
}

TEST(StressController, ReachesTheTargetFromFarWithoutOffset)
{
  const double eta = 250.0, target = 5.0;
  for (double start : {1e-3, 1.0}) {
    StressController c(defaults(target), start);
    double gamma = 0.0;
    while (gamma < 2.0) {
      gamma += std::fabs(c.rate) * 1e-4;
      c.step(eta * c.rate, 1e-4);
    }
    EXPECT_NEAR(eta * c.rate / target, 1.0, 1e-9) << "start " << start;
  }
}

TEST(StressController, StressAverageIsExponentialInStrain)
{
  StressControlSettings s = defaults(1.0);
  s.gain = 1e-12;    // rate practically fixed
  StressController c(s, 0.5);
  const double dt = 1e-3, sigma = 3.0;
  const int n = 20;
  for (int i = 0; i < n; i++) c.step(sigma, dt);
  const double gamma = n * 0.5 * dt;
  EXPECT_NEAR(c.sigma_avg, sigma + (1.0 - sigma) * std::exp(-gamma / s.average), 1e-9);
}

TEST(StressController, NegativeTargetMirrorsPositive)
{
  StressController plus(defaults(2.0), 0.01), minus(defaults(-2.0), -0.01);
  for (int i = 0; i < 5000; i++) {
    plus.step(40.0 * plus.rate, 1e-3);
    minus.step(40.0 * minus.rate, 1e-3);
  }
  EXPECT_LT(minus.rate, 0.0);
  EXPECT_DOUBLE_EQ(minus.rate, -plus.rate);
  EXPECT_DOUBLE_EQ(minus.sigma_avg, -plus.sigma_avg);
}

TEST(StressController, RateStaysWithinItsBounds)
{
  StressControlSettings s = defaults(1.0);
  s.rate_min = 0.05;
  s.rate_max = 0.2;
  StressController c(s, 0.1);
  for (int i = 0; i < 20000; i++) c.step(0.0, 1e-2);    // no stress: rate grows
  EXPECT_DOUBLE_EQ(c.rate, 0.2);
  for (int i = 0; i < 20000; i++) c.step(100.0, 1e-2);    // far too much: rate drops
  EXPECT_DOUBLE_EQ(c.rate, 0.05);
}
