// SPDX-License-Identifier: GPL-2.0-only
// lubeclm-model: flow curves, regime maps and fits of the Ness & Sun constitutive model.
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "csv_table.h"
#include "flow_curve.h"
#include "flow_curve_fit.h"
#include "flow_regime.h"
#include "parameter_file.h"

namespace {

using namespace lubeclm;

const char* const usage_text = R"(usage: lubeclm-model COMMAND [options]
       lubeclm-model --version

commands:
  flow     flow curves of one or more volume fractions
             --phi LIST               comma-separated volume fractions (required)
             --control pressure|rate|stress
                                      pressure (default): trace the whole curve on the
                                        solver grid, unstable branches included
                                      rate: every state at each imposed gdot/gdot_0
                                      stress: every state at each imposed sigma_xy/P_star
             --range MIN:MAX:N        log-spaced imposed values for rate and stress control
  regime   regime map over a (phi, gdot/gdot_0) grid, one row per steady state
             --phi-range MIN:MAX:N    linear in phi (default 0.45:0.66:43)
             --rate-range MIN:MAX:N   log in gdot/gdot_0 (default 1e-4:1e2:61)
  fit      fit model constants to flow-curve data
             --data FILE              CSV: phi, gdot or gdot_over_gdot0, eta_r or sigma_xy,
                                      optional P, stderr, P_stderr
             --free LIST              keys to fit (default alpha_hard_c,alpha_hard_f,phi_m,
                                      phi_0,P_star)
             --params-out FILE        write the fitted parameter file
             --residuals FILE         write model against data, one row per datum
  params   print the parameter file of the current settings

common options:
  --params FILE        parameter file (key = value, '#' comments)
  --set KEY=VALUE      override one key (repeatable; applied after --params)
  --output FILE        write the CSV there instead of standard output
)";

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct ValueRange {
  double min, max;
  int count;
  std::vector<double> values(bool logarithmic) const {
    std::vector<double> v(count);
    for (int i = 0; i < count; ++i) {
      const double t = count == 1 ? 0.0 : static_cast<double>(i) / (count - 1);
      v[i] = logarithmic ? min * std::pow(max / min, t) : min + (max - min) * t;
    }
    return v;
  }
};

double parse_number(const std::string& text, const std::string& what) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v))
    throw UsageError(what + ": '" + text + "' is not a number");
  return v;
}

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> items;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, ','))
    if (!item.empty()) items.push_back(item);
  return items;
}

ValueRange parse_range(const std::string& text, const std::string& option, bool logarithmic) {
  const auto colon1 = text.find(':');
  const auto colon2 = text.find(':', colon1 == std::string::npos ? colon1 : colon1 + 1);
  if (colon1 == std::string::npos || colon2 == std::string::npos)
    throw UsageError(option + " expects MIN:MAX:N, got '" + text + "'");
  ValueRange r{parse_number(text.substr(0, colon1), option),
             parse_number(text.substr(colon1 + 1, colon2 - colon1 - 1), option),
             static_cast<int>(parse_number(text.substr(colon2 + 1), option))};
  if (r.count < 1) throw UsageError(option + ": N must be at least 1");
  if (logarithmic && !(r.min > 0.0 && r.max > 0.0))
    throw UsageError(option + ": MIN and MAX must be positive");
  return r;
}

void check_volume_fraction(double phi) {
  if (!(phi > 0.0 && phi < 1.0))
    throw UsageError("volume fraction " + CsvWriter::cell(phi) + " is out of range (0, 1)");
}

// Options after the command word: every option takes one value.
class Options {
 public:
  Options(int argc, char** argv, const std::vector<std::string>& allowed) {
    for (int i = 2; i < argc; ++i) {
      const std::string name = argv[i];
      if (name == "--help" || name == "-h") throw UsageError("");
      bool known = name == "--params" || name == "--set" || name == "--output";
      for (const auto& a : allowed) known = known || name == a;
      if (!known) throw UsageError("unknown option '" + name + "'");
      if (i + 1 >= argc) throw UsageError("option '" + name + "' needs a value");
      values_.push_back({name, argv[++i]});
    }
  }
  std::string last(const std::string& name, const std::string& fallback = "") const {
    std::string v = fallback;
    for (const auto& [n, value] : values_)
      if (n == name) v = value;
    return v;
  }
  bool has(const std::string& name) const { return !last(name).empty(); }
  ModelParameters parameters() const {
    ModelParameters p;
    if (has("--params")) apply_parameter_file(last("--params"), p);
    for (const auto& [n, value] : values_)
      if (n == "--set") apply_override(value, p);
    validate(p);
    return p;
  }
  // Standard output, or the --output file.
  std::ostream& output() {
    if (!has("--output")) return std::cout;
    file_ = std::make_unique<std::ofstream>(last("--output"));
    if (!*file_) throw std::runtime_error("cannot write '" + last("--output") + "'");
    return *file_;
  }

 private:
  std::vector<std::pair<std::string, std::string>> values_;
  std::unique_ptr<std::ofstream> file_;
};

std::vector<std::string> state_cells(const State& s) {
  return {CsvWriter::cell(s.phi),       CsvWriter::cell(s.gdot),
          CsvWriter::cell(s.gdot_over_gdot0), CsvWriter::cell(s.St),
          CsvWriter::cell(s.P),         CsvWriter::cell(s.sigma_xy),
          CsvWriter::cell(s.eta_r),     CsvWriter::cell(s.friction.f),
          CsvWriter::cell(s.friction.phi_c), CsvWriter::cell(s.mu)};
}

const std::vector<std::string> state_header = {"phi", "gdot", "gdot_over_gdot0", "St",  "P",
                                               "sigma_xy", "eta_r", "f", "phi_c", "mu"};

int run_flow(int argc, char** argv) {
  Options options(argc, argv, {"--phi", "--control", "--range"});
  const ModelParameters p = options.parameters();
  if (!options.has("--phi")) throw UsageError("flow needs --phi");
  std::vector<double> phis;
  for (const auto& item : split_list(options.last("--phi"))) {
    phis.push_back(parse_number(item, "--phi"));
    check_volume_fraction(phis.back());
  }
  const std::string control = options.last("--control", "pressure");
  if (control != "pressure" && control != "rate" && control != "stress")
    throw UsageError("--control must be pressure, rate or stress, got '" + control + "'");
  if (control == "pressure" && options.has("--range"))
    throw UsageError("--range applies to rate and stress control; the pressure sweep uses "
                     "sweep_P_min, sweep_P_max and sweep_points_per_decade");
  const ValueRange range = parse_range(
      options.last("--range", control == "rate" ? "1e-3:1e2:51" : "1e-2:1e4:61"), "--range",
      true);

  const ConstitutiveModel model(p);
  const FlowCurve curve(model);
  auto header = state_header;
  header.insert(header.end(), {"branch", "stable"});
  CsvWriter csv(options.output(), header);
  auto write = [&](const CurvePoint& point) {
    auto cells = state_cells(point.state);
    cells.push_back(CsvWriter::cell(point.branch));
    cells.push_back(CsvWriter::cell(point.stable ? 1 : 0));
    csv.row(cells);
  };
  for (double phi : phis) {
    const SweptCurve swept = curve.sweep(phi);
    if (control == "pressure") {
      for (const auto& point : swept.points) write(point);
      continue;
    }
    for (double imposed : range.values(true)) {
      const auto points = control == "rate"
                              ? curve.at_rate(phi, imposed * p.gdot_0(), swept)
                              : curve.at_stress(phi, imposed * p.P_star, swept);
      for (const auto& point : points) write(point);
    }
  }
  return 0;
}

int run_regime(int argc, char** argv) {
  Options options(argc, argv, {"--phi-range", "--rate-range"});
  const ModelParameters p = options.parameters();
  const ValueRange phi_range =
      parse_range(options.last("--phi-range", "0.45:0.66:43"), "--phi-range", false);
  const ValueRange rate_range =
      parse_range(options.last("--rate-range", "1e-4:1e2:61"), "--rate-range", true);
  for (double phi : phi_range.values(false)) check_volume_fraction(phi);

  const ConstitutiveModel model(p);
  const FlowCurve curve(model);
  auto header = state_header;
  header.insert(header.end(), {"regime", "friction", "jamming", "n_solutions", "branch", "stable"});
  CsvWriter csv(options.output(), header);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double phi : phi_range.values(false)) {
    const SweptCurve swept = curve.sweep(phi);
    for (double rate : rate_range.values(true)) {
      const double gdot = rate * p.gdot_0();
      const auto points = curve.at_rate(phi, gdot, swept);
      const std::string count = CsvWriter::cell(static_cast<int>(points.size()));
      if (points.empty()) {
        State none = model.state(phi, gdot, nan);
        auto cells = state_cells(none);
        cells.insert(cells.end(), {"none", "none", "none", count, "-1", "0"});
        csv.row(cells);
      }
      for (const auto& point : points) {
        const FlowRegime r = classify(point.state, p);
        auto cells = state_cells(point.state);
        cells.insert(cells.end(), {to_string(r.mechanism),
                                   r.frictional ? "frictional" : "frictionless",
                                   to_string(r.jamming), count, CsvWriter::cell(point.branch),
                                   CsvWriter::cell(point.stable ? 1 : 0)});
        csv.row(cells);
      }
    }
  }
  return 0;
}

int run_fit(int argc, char** argv) {
  Options options(argc, argv, {"--data", "--free", "--params-out", "--residuals"});
  const ModelParameters p = options.parameters();
  if (!options.has("--data")) throw UsageError("fit needs --data");
  const auto data = read_observations(options.last("--data"), p);
  const auto free_keys =
      split_list(options.last("--free", "alpha_hard_c,alpha_hard_f,phi_m,phi_0,P_star"));
  const FitResult result = fit_flow_curves(p, free_keys, data);

  // one row per parameter: its value, error and its correlation with every fitted parameter
  std::vector<std::string> header{"parameter", "initial", "fitted", "std_error"};
  for (const auto& fp : result.parameters) header.push_back("corr_" + fp.key);
  CsvWriter csv(options.output(), header);
  for (std::size_t i = 0; i < result.parameters.size(); ++i) {
    const auto& fp = result.parameters[i];
    std::vector<std::string> row{fp.key, CsvWriter::cell(fp.initial), CsvWriter::cell(fp.value),
                                 CsvWriter::cell(fp.std_error)};
    for (double c : result.correlation[i]) row.push_back(CsvWriter::cell(c));
    csv.row(row);
  }
  if (options.has("--residuals")) {
    std::ofstream file(options.last("--residuals"));
    if (!file) throw std::runtime_error("cannot write '" + options.last("--residuals") + "'");
    CsvWriter table(file, {"phi", "gdot", "eta_f", "k_n", "sigma_xy", "sigma_xy_model",
                           "residual_sigma", "P", "P_model", "residual_P"});
    const auto fitted = model_at_data(result.fitted, data);
    for (std::size_t i = 0; i < data.size(); ++i) {
      const Observation& o = data[i];
      const FittedDatum& m = fitted[i];
      const ModelParameters material = material_of(result.fitted, o);
      const auto cell = [&](double v) { return m.reached ? CsvWriter::cell(v) : std::string("nan"); };
      table.row({CsvWriter::cell(o.phi), CsvWriter::cell(o.gdot), CsvWriter::cell(material.eta_f),
                 CsvWriter::cell(material.k_n),
                 CsvWriter::cell(std::exp(o.ln_sigma)), cell(m.sigma_xy), cell(m.residual_sigma),
                 o.has_pressure ? CsvWriter::cell(std::exp(o.ln_P)) : std::string("nan"),
                 o.has_pressure ? cell(m.P) : std::string("nan"),
                 o.has_pressure ? cell(m.residual_P) : std::string("nan")});
    }
  }
  std::cerr << "lubeclm-model fit: " << data.size() << " data, chi2 = " << result.chi2
            << ", dof = " << result.dof << ", reduced chi2 = " << result.reduced_chi2
            << ", iterations = " << result.iterations << ", status: " << result.status << "\n";
  if (options.has("--params-out")) {
    std::ofstream out(options.last("--params-out"));
    if (!out) throw std::runtime_error("cannot write '" + options.last("--params-out") + "'");
    out << format_parameter_file(result.fitted);
  }
  return 0;
}

int run_params(int argc, char** argv) {
  Options options(argc, argv, {});
  options.output() << format_parameter_file(options.parameters());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string command = argc > 1 ? argv[1] : "";
  try {
    if (command == "flow") return run_flow(argc, argv);
    if (command == "regime") return run_regime(argc, argv);
    if (command == "fit") return run_fit(argc, argv);
    if (command == "params") return run_params(argc, argv);
    if (command == "--version" || command == "version") {
      std::cout << "lubeclm-model " << LUBECLM_VERSION << " (lubricate/clm)\n";
      return 0;
    }
    if (command == "--help" || command == "-h" || command == "help") {
      std::cout << usage_text;
      return 0;
    }
    throw UsageError(command.empty() ? "missing command" : "unknown command '" + command + "'");
  } catch (const UsageError& e) {
    if (!*e.what()) {  // --help after a command
      std::cout << usage_text;
      return 0;
    }
    std::cerr << "lubeclm-model: error: " << e.what() << "\n\n" << usage_text;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "lubeclm-model: error: " << e.what() << "\n";
    return 1;
  }
}
