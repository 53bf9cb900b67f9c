// SPDX-License-Identifier: GPL-2.0-only
// The values lubeclm-model writes: every cell of flow, regime, fit and params equals what the
// library computes for the same parameters (to the 10 digits the CSV prints), and each row obeys
// the relations that define its columns (eta_r = sigma_xy/(eta_f gdot), sigma_xy = mu P,
// the imposed rate or stress), so a column mix-up or a wrong unit in the tool fails.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <initializer_list>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "flow_curve.h"
#include "flow_curve_fit.h"
#include "flow_regime.h"
#include "model_parameters.h"
#include "parameter_file.h"

namespace {

using namespace lubeclm;

// A CSV as text cells, with the header's names.
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::size_t col(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return i;
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
  double num(std::size_t row, const std::string& name) const {
    return std::stod(rows[row][col(name)]);
  }
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  return cells;
}

// Runs the tool with `arguments` plus --output FILE and reads FILE back.
Csv run_csv(const std::string& arguments, const std::string& name) {
  const std::string path = ::testing::TempDir() + "lubeclm_cli_values_" + name + ".csv";
  const std::string command = std::string("'") + LUBECLM_MODEL_TOOL + "' " + arguments +
                              " --output '" + path + "' 2>/dev/null";
  const int status = std::system(command.c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << command;
  Csv csv;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (csv.header.empty())
      csv.header = split(line);
    else
      csv.rows.push_back(split(line));
  }
  std::remove(path.c_str());
  return csv;
}

const std::string params_file = LUBECLM_MODEL_EXAMPLE_PARAMS;

ModelParameters example_parameters() {
  ModelParameters p;
  apply_parameter_file(params_file, p);
  validate(p);
  return p;
}

// The CSV prints 10 significant digits.
void expect_cell(double printed, double library, const std::string& what) {
  EXPECT_NEAR(printed, library, 1e-9 * std::abs(library) + 1e-300) << what;
}

void expect_state_row(const Csv& csv, std::size_t row, const CurvePoint& point,
                      const ModelParameters& p) {
  const State& s = point.state;
  const std::string at = "row " + std::to_string(row);
  expect_cell(csv.num(row, "phi"), s.phi, at + " phi");
  expect_cell(csv.num(row, "gdot"), s.gdot, at + " gdot");
  expect_cell(csv.num(row, "gdot_over_gdot0"), s.gdot_over_gdot0, at + " gdot/gdot_0");
  expect_cell(csv.num(row, "St"), s.St, at + " St");
  expect_cell(csv.num(row, "P"), s.P, at + " P");
  expect_cell(csv.num(row, "sigma_xy"), s.sigma_xy, at + " sigma_xy");
  expect_cell(csv.num(row, "eta_r"), s.eta_r, at + " eta_r");
  expect_cell(csv.num(row, "f"), s.friction.f, at + " f");
  expect_cell(csv.num(row, "phi_c"), s.friction.phi_c, at + " phi_c");
  expect_cell(csv.num(row, "mu"), s.mu, at + " mu");
  EXPECT_EQ(std::stoi(csv.rows[row][csv.col("branch")]), point.branch) << at;
  EXPECT_EQ(std::stoi(csv.rows[row][csv.col("stable")]), point.stable ? 1 : 0) << at;
  // the definitions of the columns, from the printed values alone
  const double gdot = csv.num(row, "gdot"), P = csv.num(row, "P");
  const double sigma = csv.num(row, "sigma_xy");
  EXPECT_NEAR(csv.num(row, "gdot_over_gdot0"), gdot / p.gdot_0(), 1e-8 * gdot / p.gdot_0());
  EXPECT_NEAR(csv.num(row, "St"), p.rho * p.d * p.d * gdot / p.eta_f, 1e-8 * csv.num(row, "St"));
  EXPECT_NEAR(csv.num(row, "eta_r"), sigma / (p.eta_f * gdot), 1e-8 * csv.num(row, "eta_r"));
  EXPECT_NEAR(sigma, csv.num(row, "mu") * P, 1e-8 * sigma);
}

const std::vector<double> rates = {0.01, 0.1, 1.0};  // --range 0.01:1:3

// The library at the example parameters: what the tool should have computed.
struct Library {
  ModelParameters p = example_parameters();
  ConstitutiveModel model{p};
  FlowCurve curve{model};
};

// The library's states at each (phi, imposed rate), in the order the tool writes them.
template <class Visit>
void for_each_rate(const Library& lib, std::initializer_list<double> phis, Visit visit) {
  for (double phi : phis) {
    const SweptCurve swept = lib.curve.sweep(phi);
    for (double rate : rates) visit(rate, lib.curve.at_rate(phi, rate * lib.p.gdot_0(), swept));
  }
}

TEST(CliValues, FlowAtImposedRateEqualsTheLibrary) {
  const Csv csv = run_csv("flow --params '" + params_file +
                              "' --phi 0.55,0.575 --control rate --range 0.01:1:3",
                          "rate");
  const Library lib;
  std::size_t row = 0;
  for_each_rate(lib, {0.55, 0.575}, [&](double rate, const std::vector<CurvePoint>& points) {
    for (const CurvePoint& point : points) {
      ASSERT_LT(row, csv.rows.size());
      expect_state_row(csv, row, point, lib.p);
      EXPECT_NEAR(csv.num(row, "gdot_over_gdot0"), rate, 1e-9 * rate);  // the imposed rate
      ++row;
    }
  });
  EXPECT_EQ(row, csv.rows.size());
  EXPECT_GE(row, 6u);
}

TEST(CliValues, FlowAtImposedStressEqualsTheLibrary) {
  const Csv csv = run_csv("flow --params '" + params_file +
                              "' --phi 0.575 --control stress --range 0.1:10:3 --set k_n=1e4",
                          "stress");
  ModelParameters p = example_parameters();
  apply_override("k_n=1e4", p);
  const ConstitutiveModel model(p);
  const FlowCurve curve(model);
  const SweptCurve swept = curve.sweep(0.575);
  std::size_t row = 0;
  for (double stress : {0.1, 1.0, 10.0}) {
    for (const CurvePoint& point : curve.at_stress(0.575, stress * p.P_star, swept)) {
      ASSERT_LT(row, csv.rows.size());
      expect_state_row(csv, row, point, p);
      EXPECT_NEAR(csv.num(row, "sigma_xy") / p.P_star, stress, 1e-6 * stress);  // imposed
      ++row;
    }
  }
  EXPECT_EQ(row, csv.rows.size());
  EXPECT_GE(row, 3u);
}

TEST(CliValues, FlowSweepEqualsTheLibraryCurve) {
  const Csv csv = run_csv("flow --params '" + params_file + "' --phi 0.56", "sweep");
  const Library lib;
  const SweptCurve swept = lib.curve.sweep(0.56);
  ASSERT_EQ(csv.rows.size(), swept.points.size());
  for (std::size_t row = 0; row < csv.rows.size(); ++row)
    expect_state_row(csv, row, swept.points[row], lib.p);
}

TEST(CliValues, RegimeColumnsAreTheLibraryClassification) {
  const Csv csv = run_csv("regime --params '" + params_file +
                              "' --phi-range 0.5:0.66:3 --rate-range 0.01:1:3",
                          "regime");
  const Library lib;
  std::size_t row = 0;
  std::map<std::string, int> seen;
  for_each_rate(lib, {0.5, 0.58, 0.66}, [&](double, const std::vector<CurvePoint>& points) {
    if (points.empty()) {
      ASSERT_LT(row, csv.rows.size());
      EXPECT_EQ(csv.rows[row][csv.col("regime")], "none");
      EXPECT_EQ(csv.rows[row][csv.col("n_solutions")], "0");
      ++row;
    }
    for (const CurvePoint& point : points) {
      ASSERT_LT(row, csv.rows.size());
      expect_state_row(csv, row, point, lib.p);
      const FlowRegime r = classify(point.state, lib.p);
      const std::string regime = csv.rows[row][csv.col("regime")];
      EXPECT_EQ(regime, to_string(r.mechanism)) << "row " << row;
      EXPECT_EQ(csv.rows[row][csv.col("friction")], r.frictional ? "frictional" : "frictionless");
      EXPECT_EQ(csv.rows[row][csv.col("jamming")], to_string(r.jamming));
      EXPECT_EQ(std::stoi(csv.rows[row][csv.col("n_solutions")]), static_cast<int>(points.size()));
      ++seen[regime];
      ++row;
    }
  });
  EXPECT_EQ(row, csv.rows.size());
  EXPECT_GE(seen.size(), 2u) << "the grid should cross at least two regimes";
}

TEST(CliValues, FitEqualsTheLibraryFit) {
  // data from the model itself at phi_m = 0.58, fitted from phi_m = 0.575
  const std::string data = ::testing::TempDir() + "lubeclm_cli_values_data.csv";
  const std::string command = std::string("'") + LUBECLM_MODEL_TOOL + "' flow --params '" +
                              params_file + "' --phi 0.5,0.55 --control rate --range " +
                              "0.001:1:8 --output '" + data + "'";
  ASSERT_EQ(std::system(command.c_str()), 0);
  const Csv csv = run_csv("fit --params '" + params_file + "' --set phi_m=0.575 --data '" + data +
                              "' --free phi_m,P_star",
                          "fit");
  ModelParameters p = example_parameters();
  apply_override("phi_m=0.575", p);
  const FitResult fit = fit_flow_curves(p, {"phi_m", "P_star"}, read_observations(data, p));
  std::remove(data.c_str());
  ASSERT_EQ(csv.rows.size(), fit.parameters.size());
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    EXPECT_EQ(csv.rows[i][csv.col("parameter")], fit.parameters[i].key);
    expect_cell(csv.num(i, "initial"), fit.parameters[i].initial, "initial");
    expect_cell(csv.num(i, "fitted"), fit.parameters[i].value, "fitted");
    EXPECT_NEAR(csv.num(i, "std_error"), fit.parameters[i].std_error,
                1e-6 * std::abs(fit.parameters[i].std_error) + 1e-12);
  }
  // the data came from phi_m = 0.58 and P_star = 1: the fit finds them back
  EXPECT_NEAR(csv.num(0, "fitted"), 0.58, 1e-6);
  EXPECT_NEAR(csv.num(1, "fitted"), 1.0, 1e-5);
}

TEST(CliValues, ParamsOutputReadsBackToTheSameParameters) {
  const std::string path = ::testing::TempDir() + "lubeclm_cli_values_params.txt";
  const std::string command = std::string("'") + LUBECLM_MODEL_TOOL + "' params --params '" +
                              params_file + "' --set alpha_QS=0.5 --set phi_0=0.65 --output '" +
                              path + "'";
  ASSERT_EQ(std::system(command.c_str()), 0);
  ModelParameters printed;
  apply_parameter_file(path, printed);
  std::remove(path.c_str());
  ModelParameters expected = example_parameters();
  apply_override("alpha_QS=0.5", expected);
  apply_override("phi_0=0.65", expected);
  EXPECT_EQ(format_parameter_file(printed), format_parameter_file(expected));
  EXPECT_EQ(printed.alpha_QS, 0.5);
  EXPECT_EQ(printed.phi_0, 0.65);
  EXPECT_EQ(printed.phi_m, expected.phi_m);
}

// classify() on hand-made pressure terms: each branch of its rule.
State state_with(double phi, const PressureTerms& t, double f) {
  State s;
  s.phi = phi;
  s.terms = t;
  s.friction.f = f;
  return s;
}

PressureTerms terms(double hard_contact, double hard_fluid, double soft_contact,
                    double soft_fluid, double quasistatic, bool above) {
  PressureTerms t;
  t.hard_contact = hard_contact;
  t.hard_fluid = hard_fluid;
  t.soft_contact = soft_contact;
  t.soft_fluid = soft_fluid;
  t.quasistatic = quasistatic;
  t.above_jamming = above;
  return t;
}

TEST(Classify, BelowJammingTheSmallerOfHardAndSoftRules) {
  const ModelParameters p;  // phi_0 = 0.64
  // hard 3 < soft 10, its fluid part larger: viscous
  FlowRegime r = classify(state_with(0.5, terms(1, 2, 5, 5, 0, false), 0.1), p);
  EXPECT_EQ(r.mechanism, Mechanism::viscous);
  EXPECT_EQ(r.jamming, Jamming::flowing);
  EXPECT_FALSE(r.frictional);
  // hard 3 < soft 10, its contact (inertial) part larger: inertial
  r = classify(state_with(0.5, terms(2, 1, 5, 5, 0, false), 0.9), p);
  EXPECT_EQ(r.mechanism, Mechanism::inertial);
  EXPECT_TRUE(r.frictional);
  // hard 30 > soft 10: soft, whichever hard part is larger
  r = classify(state_with(0.5, terms(10, 20, 5, 5, 0, false), 0.1), p);
  EXPECT_EQ(r.mechanism, Mechanism::soft);
  // equal hard and soft: the hard rule (<=) and, at equal parts, viscous (>=)
  r = classify(state_with(0.5, terms(2, 2, 2, 2, 0, false), 0.1), p);
  EXPECT_EQ(r.mechanism, Mechanism::viscous);
  // a quasistatic term below jamming is ignored
  r = classify(state_with(0.5, terms(1, 2, 5, 5, 100, false), 0.1), p);
  EXPECT_EQ(r.mechanism, Mechanism::viscous);
}

TEST(Classify, AboveJammingTheLargerOfQuasistaticAndSoftRules) {
  const ModelParameters p;  // phi_0 = 0.64
  FlowRegime r = classify(state_with(0.60, terms(0, 0, 1, 1, 5, true), 0.9), p);
  EXPECT_EQ(r.mechanism, Mechanism::quasistatic);
  EXPECT_EQ(r.jamming, Jamming::shear_jammed);  // phi < phi_0: jammed only through friction
  r = classify(state_with(0.60, terms(100, 100, 4, 4, 5, true), 0.9), p);
  EXPECT_EQ(r.mechanism, Mechanism::soft);  // soft 8 > QS 5; hard terms play no part
  r = classify(state_with(0.64, terms(0, 0, 1, 1, 5, true), 0.1), p);
  EXPECT_EQ(r.jamming, Jamming::jammed);  // phi >= phi_0
  EXPECT_FALSE(r.frictional);
}

TEST(Classify, FrictionalFromHalfTheContacts) {
  const ModelParameters p;
  const PressureTerms t = terms(1, 2, 5, 5, 0, false);
  EXPECT_FALSE(classify(state_with(0.5, t, 0.4999), p).frictional);
  EXPECT_TRUE(classify(state_with(0.5, t, 0.5), p).frictional);
}

TEST(Classify, ModelStatesFallInTheExpectedRegimes) {
  // stiff, viscous: at low rate and phi 0.5 the viscous hard term rules
  ModelParameters p;
  p.eta_f = 100.0;
  p.k_n = 1e12;
  validate(p);
  const ConstitutiveModel model(p);
  const FlowCurve curve(model);
  const auto slow = curve.at_rate(0.5, 1e-3 * p.gdot_0(), curve.sweep(0.5));
  ASSERT_FALSE(slow.empty());
  EXPECT_EQ(classify(slow.front().state, p).mechanism, Mechanism::viscous);
  EXPECT_EQ(classify(slow.front().state, p).jamming, Jamming::flowing);
  EXPECT_FALSE(classify(slow.front().state, p).frictional);
  // softer particles (k_n 1e5) above phi_0 = 0.64: jammed, held by the quasistatic pressure
  ModelParameters soft;
  validate(soft);
  const ConstitutiveModel soft_model(soft);
  const FlowCurve soft_curve(soft_model);
  const auto dense = soft_curve.at_rate(0.66, 1e-3 * soft.gdot_0(), soft_curve.sweep(0.66));
  ASSERT_FALSE(dense.empty());
  for (const CurvePoint& point : dense) {
    EXPECT_EQ(classify(point.state, soft).jamming, Jamming::jammed);
    EXPECT_TRUE(point.state.terms.above_jamming);
  }
}

}  // namespace
