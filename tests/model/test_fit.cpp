// SPDX-License-Identifier: GPL-2.0-only
// `fit` recovers known constants from synthetic flow curves made by the model plus noise.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <random>
#include <stdexcept>

#include "flow_curve.h"
#include "flow_curve_fit.h"

namespace lubeclm {
namespace {

// Onset near St ~ 0.2 (eta_f = 1) so that both the viscous and the inertial prefactor shape
// the data; stiff particles keep the soft terms out of the way.
ModelParameters true_parameters() {
  ModelParameters p;
  p.eta_f = 1.0;
  p.k_n = 1e8;
  p.sweep_points_per_decade = 20;
  return p;
}

constexpr double noise = 0.02;  // relative standard error of sigma_xy

std::vector<Observation> synthetic_data(const ModelParameters& p, unsigned seed) {
  const ConstitutiveModel model(p);
  const FlowCurve curve(model);
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss(0.0, noise);
  std::vector<Observation> data;
  for (double phi : {0.50, 0.53, 0.55}) {
    for (double rate = 1e-3; rate < 40.0; rate *= 2.5) {
      const double gdot = rate * p.gdot_0();
      const auto roots = curve.pressures_at_rate(phi, gdot);
      if (roots.size() != 1) continue;  // like DEM at imposed rate: no S-curve data
      Observation o;
      o.phi = phi;
      o.gdot = gdot;
      o.ln_sigma = std::log(model.state(phi, gdot, roots.front()).sigma_xy) + gauss(rng);
      o.sd_ln_sigma = noise;
      data.push_back(o);
    }
  }
  return data;
}

TEST(Fit, RecoversKnownConstantsWithinThreeStandardErrors) {
  const ModelParameters truth = true_parameters();
  const auto data = synthetic_data(truth, 20160501u);
  ASSERT_GE(data.size(), 30u);

  ModelParameters start = truth;
  start.alpha_hard_c *= 1.4;
  start.alpha_hard_f *= 0.75;
  start.phi_m = 0.57;
  start.phi_0 = 0.65;
  start.P_star *= 2.0;
  const FitResult fit = fit_flow_curves(
      start, {"alpha_hard_c", "alpha_hard_f", "phi_m", "phi_0", "P_star"}, data);

  ASSERT_EQ(fit.parameters.size(), 5u);
  for (const auto& fp : fit.parameters) {
    const double expected = truth.*(find_parameter_key(fp.key)->member);
    std::cout << "  " << fp.key << ": true " << expected << ", fitted " << fp.value << " +- "
              << fp.std_error << "\n";
    EXPECT_GT(fp.std_error, 0.0) << fp.key;
    EXPECT_LT(fp.std_error, 0.2 * std::fabs(expected)) << fp.key << " is not determined";
    EXPECT_LT(std::fabs(fp.value - expected), 3.0 * fp.std_error) << fp.key;
  }
  // Noise of the stated size: chi^2 per degree of freedom near 1.
  EXPECT_GT(fit.reduced_chi2, 0.4);
  EXPECT_LT(fit.reduced_chi2, 1.8);
}

TEST(Fit, CorrelationsAreAUnitDiagonalSymmetricMatrix) {
  const ModelParameters truth = true_parameters();
  const auto data = synthetic_data(truth, 7u);
  ModelParameters start = truth;
  start.phi_m = 0.57;
  const FitResult fit = fit_flow_curves(start, {"alpha_hard_f", "phi_m", "P_star"}, data);
  ASSERT_EQ(fit.correlation.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    ASSERT_EQ(fit.correlation[i].size(), 3u);
    EXPECT_NEAR(fit.correlation[i][i], 1.0, 1e-12);
    for (std::size_t j = 0; j < 3; ++j) {
      EXPECT_NEAR(fit.correlation[i][j], fit.correlation[j][i], 1e-12);
      EXPECT_LE(std::fabs(fit.correlation[i][j]), 1.0 + 1e-12);
    }
  }
}

// Data from simulations at several materials (the DEM's regime (a) varies F_CL, so in the
// model's units every rate has its own eta_f and k_n): each datum is answered by the model of
// its own material, so the constants come back; answering all with one material does not.
TEST(Fit, EachDatumIsAnsweredWithItsOwnMaterial) {
  const ModelParameters truth = true_parameters();
  std::vector<Observation> data;
  std::mt19937 rng(99u);
  std::normal_distribution<double> gauss(0.0, noise);
  for (double eta_f : {0.3, 1.0, 3.0}) {
    ModelParameters q = truth;
    q.eta_f = eta_f;
    q.k_n = truth.k_n / eta_f;
    const ConstitutiveModel model(q);
    const FlowCurve curve(model);
    for (double phi : {0.50, 0.55})
      for (double rate = 1e-3; rate < 40.0; rate *= 3.0) {
        const double gdot = rate * q.gdot_0();
        const auto roots = curve.pressures_at_rate(phi, gdot);
        if (roots.size() != 1) continue;
        Observation o;
        o.phi = phi;
        o.gdot = gdot;
        o.eta_f = q.eta_f;
        o.k_n = q.k_n;
        o.ln_sigma = std::log(model.state(phi, gdot, roots.front()).sigma_xy) + gauss(rng);
        o.sd_ln_sigma = noise;
        data.push_back(o);
      }
  }
  ASSERT_GE(data.size(), 30u);
  const auto at_truth = model_at_data(truth, data);
  for (std::size_t i = 0; i < data.size(); ++i) {
    ASSERT_TRUE(at_truth[i].reached);
    EXPECT_LT(std::fabs(at_truth[i].residual_sigma), 5.0) << i;
  }
  ModelParameters start = truth;
  start.alpha_hard_f *= 0.7;
  start.phi_m = 0.57;
  const FitResult fit = fit_flow_curves(start, {"alpha_hard_f", "phi_m", "P_star"}, data);
  for (const auto& fp : fit.parameters) {
    const double expected = truth.*(find_parameter_key(fp.key)->member);
    EXPECT_LT(std::fabs(fp.value - expected), 3.0 * fp.std_error) << fp.key;
  }
  EXPECT_LT(fit.reduced_chi2, 1.8);
  // the same data taken as one material (the parameter file's): a clearly worse fit
  auto one_material = data;
  for (auto& o : one_material) o.eta_f = o.k_n = 0.0;
  const FitResult wrong = fit_flow_curves(start, {"alpha_hard_f", "phi_m", "P_star"}, one_material);
  EXPECT_GT(wrong.reduced_chi2, 5.0 * fit.reduced_chi2);
}

TEST(Fit, RejectsUnknownAndFixedKeys) {
  const auto data = synthetic_data(true_parameters(), 1u);
  EXPECT_THROW(fit_flow_curves(true_parameters(), {"no_such_key"}, data), std::invalid_argument);
  EXPECT_THROW(fit_flow_curves(true_parameters(), {"d"}, data), std::invalid_argument);
  EXPECT_THROW(fit_flow_curves(true_parameters(), {"phi_m", "phi_m"}, data),
               std::invalid_argument);
}

// read_observations() of a CSV with this text, with eta_f = 2 in the parameter file
std::vector<Observation> observations_of(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  {
    std::ofstream out(path);
    out << text;
  }
  ModelParameters p;
  p.eta_f = 2.0;
  const auto data = read_observations(path, p);
  std::remove(path.c_str());
  return data;
}

TEST(Fit, ReadsScaledRateAndRelativeViscosityColumns) {
  const auto data = observations_of(
      "lubeclm_fit_columns.csv", "# DEM flow curve\nphi,gdot_over_gdot0,eta_r,stderr,Z\n0.55,0.1,200,10,4.1\n");
  ModelParameters p;
  p.eta_f = 2.0;
  ASSERT_EQ(data.size(), 1u);
  const double gdot = 0.1 * p.F_CL / (1.5 * M_PI * p.eta_f * p.d * p.d);
  EXPECT_NEAR(data[0].gdot, gdot, 1e-15);
  EXPECT_NEAR(data[0].ln_sigma, std::log(200.0 * 2.0 * gdot), 1e-12);
  EXPECT_NEAR(data[0].sd_ln_sigma, 0.05, 1e-15);
  EXPECT_FALSE(data[0].has_pressure);
}

TEST(Fit, ReadsTheMaterialOfEachRow) {
  const auto data = observations_of(
      "lubeclm_fit_material.csv",
      "phi,gdot_over_gdot0,eta_r,eta_f,k_n\n0.55,0.1,200,0.5,300\n0.55,0.1,200,0,0\n");
  ModelParameters p;
  p.eta_f = 2.0;
  ASSERT_EQ(data.size(), 2u);
  EXPECT_EQ(data[0].eta_f, 0.5);
  EXPECT_EQ(data[0].k_n, 300.0);
  // the scaled rate and eta_r of a row are read with that row's eta_f
  const double gdot = 0.1 * p.F_CL / (1.5 * M_PI * 0.5 * p.d * p.d);
  EXPECT_NEAR(data[0].gdot, gdot, 1e-15);
  EXPECT_NEAR(data[0].ln_sigma, std::log(200.0 * 0.5 * gdot), 1e-12);
  EXPECT_NEAR(data[1].gdot, 0.1 * p.gdot_0(), 1e-15);
}

TEST(Fit, NamesTheMissingColumn) {
  const std::string path = ::testing::TempDir() + "lubeclm_fit_missing.csv";
  {
    std::ofstream out(path);
    out << "phi,eta_r\n0.55,200\n";
  }
  try {
    read_observations(path, ModelParameters{});
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("'gdot' or 'gdot_over_gdot0'"), std::string::npos)
        << e.what();
  }
  std::remove(path.c_str());
}

}  // namespace
}  // namespace lubeclm
