// SPDX-License-Identifier: GPL-2.0-only
#include "flow_curve_fit.h"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <gsl/gsl_vector.h>

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <utility>

#include "csv_table.h"
#include "flow_curve.h"
#include "root_finder.h"

namespace lubeclm {

namespace {

// Residual given to a datum the model cannot reach (no flowing state, or parameters out of
// range): large against any ln-space misfit, so the trust region steps back.
constexpr double unreachable_residual = 100.0;

int column_either(const CsvTable& t, const std::string& a, const std::string& b,
                  const std::string& path) {
  const int ca = t.column(a);
  if (ca >= 0) return ca;
  const int cb = t.column(b);
  if (cb >= 0) return cb;
  throw std::runtime_error("data file '" + path + "' needs a column '" + a + "' or '" + b + "'");
}

struct VectorDeleter {
  void operator()(gsl_vector* v) const { gsl_vector_free(v); }
};
struct MatrixDeleter {
  void operator()(gsl_matrix* m) const { gsl_matrix_free(m); }
};
struct WorkspaceDeleter {
  void operator()(gsl_multifit_nlinear_workspace* w) const { gsl_multifit_nlinear_free(w); }
};

// Maps the free parameters to the solver's unknowns: ln(value) for strictly positive keys,
// the value itself for the volume fractions.
class FreeParameters {
 public:
  FreeParameters(const ModelParameters& base, const std::vector<std::string>& keys)
      : base_(base) {
    for (const auto& name : keys) {
      const ParameterKey* k = find_parameter_key(name);
      if (!k || !k->fittable)
        throw std::invalid_argument("'" + name + "' is not a fittable parameter");
      for (const ParameterKey* other : keys_)
        if (other == k) throw std::invalid_argument("'" + name + "' is listed twice in --free");
      if (k->fit_in_log && !(base.*(k->member) > 0.0))
        throw std::invalid_argument("'" + name + "' must start positive to be fitted");
      keys_.push_back(k);
    }
  }
  std::size_t size() const { return keys_.size(); }
  const ParameterKey& key(std::size_t i) const { return *keys_[i]; }
  double unknown_of(std::size_t i, double value) const {
    return keys_[i]->fit_in_log ? std::log(value) : value;
  }
  double value_of(std::size_t i, double unknown) const {
    return keys_[i]->fit_in_log ? std::exp(unknown) : unknown;
  }
  // d value / d unknown, for propagating the covariance.
  double jacobian_of(std::size_t i, double unknown) const {
    return keys_[i]->fit_in_log ? std::exp(unknown) : 1.0;
  }
  ModelParameters parameters(const gsl_vector* x) const {
    ModelParameters p = base_;
    for (std::size_t i = 0; i < keys_.size(); ++i)
      p.*(keys_[i]->member) = value_of(i, gsl_vector_get(x, i));
    return p;
  }

 private:
  ModelParameters base_;
  std::vector<const ParameterKey*> keys_;
};

struct FitProblem {
  const FreeParameters& free;
  const std::vector<Observation>& data;
};

// (ln model - ln data) / sd of sigma_xy and of P (0 for a datum without P)
std::pair<double, double> datum_residuals(const Observation& o, const State& s) {
  return {(std::log(s.sigma_xy) - o.ln_sigma) / o.sd_ln_sigma,
          o.has_pressure ? (std::log(s.P) - o.ln_P) / o.sd_ln_P : 0.0};
}

// The data grouped by material: one model (and its pressure grid) per group.
std::vector<std::vector<std::size_t>> material_groups(const std::vector<Observation>& data) {
  std::vector<std::vector<std::size_t>> groups;
  std::vector<std::pair<double, double>> keys;
  for (std::size_t i = 0; i < data.size(); ++i) {
    const std::pair<double, double> key{data[i].eta_f, data[i].k_n};
    std::size_t g = 0;
    while (g < keys.size() && keys[g] != key) ++g;
    if (g == keys.size()) {
      keys.push_back(key);
      groups.emplace_back();
    }
    groups[g].push_back(i);
  }
  return groups;
}

int residuals(const gsl_vector* x, void* problem_ptr, gsl_vector* f) {
  const auto& problem = *static_cast<const FitProblem*>(problem_ptr);
  gsl_vector_set_all(f, unreachable_residual);
  std::vector<FittedDatum> fitted;
  try {
    fitted = model_at_data(problem.free.parameters(x), problem.data);
  } catch (const std::invalid_argument&) {
    return GSL_SUCCESS;
  }
  std::size_t row = 0;
  for (std::size_t i = 0; i < fitted.size(); ++i) {
    const FittedDatum& m = fitted[i];
    if (m.reached) gsl_vector_set(f, row, m.residual_sigma);
    ++row;
    if (!problem.data[i].has_pressure) continue;
    if (m.reached) gsl_vector_set(f, row, m.residual_P);
    ++row;
  }
  return GSL_SUCCESS;
}

}  // namespace

ModelParameters material_of(const ModelParameters& p, const Observation& o) {
  ModelParameters q = p;
  if (o.eta_f > 0.0) q.eta_f = o.eta_f;
  if (o.k_n > 0.0) q.k_n = o.k_n;
  return q;
}

std::vector<FittedDatum> model_at_data(const ModelParameters& p,
                                       const std::vector<Observation>& data) {
  std::vector<FittedDatum> out(data.size());
  for (const auto& group : material_groups(data)) {
    const ConstitutiveModel model(material_of(p, data[group.front()]));
    const FlowCurve curve(model);
    for (std::size_t i : group) {
      const Observation& o = data[i];
      double best = std::numeric_limits<double>::infinity();
      for (double pressure : curve.pressures_at_rate(o.phi, o.gdot)) {
        const State s = model.state(o.phi, o.gdot, pressure);
        const auto [r_sigma, r_P] = datum_residuals(o, s);
        const double distance = r_sigma * r_sigma + r_P * r_P;
        if (distance >= best) continue;
        best = distance;
        out[i] = {true, s.sigma_xy, s.P, r_sigma, r_P};
      }
    }
  }
  return out;
}

std::vector<Observation> read_observations(const std::string& path, const ModelParameters& p) {
  const CsvTable t = read_numeric_csv(path);
  const int c_phi = t.column("phi");
  if (c_phi < 0) throw std::runtime_error("data file '" + path + "' needs a column 'phi'");
  const int c_rate = column_either(t, "gdot", "gdot_over_gdot0", path);
  const bool rate_is_scaled = t.header[c_rate] == "gdot_over_gdot0";
  const int c_stress = column_either(t, "sigma_xy", "eta_r", path);
  const bool stress_is_viscosity = t.header[c_stress] == "eta_r";
  const int c_pressure = t.column("P");
  const int c_stderr = t.column("stderr");
  const int c_pressure_stderr = t.column("P_stderr");
  const int c_eta_f = t.column("eta_f");
  const int c_k_n = t.column("k_n");

  std::vector<Observation> data;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const auto& row = t.rows[i];
    const std::string where = path + ": data row " + std::to_string(i + 1) + ": ";
    Observation o;
    o.phi = row[c_phi];
    if (c_eta_f >= 0) o.eta_f = row[c_eta_f];
    if (c_k_n >= 0) o.k_n = row[c_k_n];
    if (!(o.eta_f >= 0.0) || !(o.k_n >= 0.0))
      throw std::runtime_error(where + "eta_f and k_n must be positive (0: the parameter file's)");
    const ModelParameters material = material_of(p, o);
    o.gdot = rate_is_scaled ? row[c_rate] * material.gdot_0() : row[c_rate];
    const double value = row[c_stress];
    const double sigma = stress_is_viscosity ? value * material.eta_f * o.gdot : value;
    if (!(o.phi > 0.0 && o.phi < 1.0)) throw std::runtime_error(where + "phi must be in (0, 1)");
    if (!(o.gdot > 0.0) || !(sigma > 0.0))
      throw std::runtime_error(where + "rate and stress must be positive");
    o.ln_sigma = std::log(sigma);
    if (c_stderr >= 0) {
      const double se = row[c_stderr];
      if (!(se > 0.0)) throw std::runtime_error(where + "stderr must be positive");
      o.sd_ln_sigma = se / value;
    }
    if (c_pressure >= 0) {
      const double pressure = row[c_pressure];
      if (!(pressure > 0.0)) throw std::runtime_error(where + "P must be positive");
      o.has_pressure = true;
      o.ln_P = std::log(pressure);
      if (c_pressure_stderr >= 0) {
        const double se = row[c_pressure_stderr];
        if (!(se > 0.0)) throw std::runtime_error(where + "P_stderr must be positive");
        o.sd_ln_P = se / pressure;
      }
    }
    data.push_back(o);
  }
  return data;
}

FitResult fit_flow_curves(const ModelParameters& initial, const std::vector<std::string>& free_keys,
                          const std::vector<Observation>& data) {
  disable_gsl_abort();
  validate(initial);
  const FreeParameters free(initial, free_keys);
  const std::size_t p = free.size();
  std::size_t n = 0;
  for (const auto& o : data) n += o.has_pressure ? 2 : 1;
  if (p == 0) throw std::invalid_argument("no free parameters");
  if (n <= p)
    throw std::invalid_argument("need more residuals (" + std::to_string(n) +
                                ") than free parameters (" + std::to_string(p) + ")");

  FitProblem problem{free, data};
  gsl_multifit_nlinear_fdf fdf{};
  fdf.f = &residuals;
  fdf.df = nullptr;  // forward-difference Jacobian
  fdf.fvv = nullptr;
  fdf.n = n;
  fdf.p = p;
  fdf.params = &problem;
  gsl_multifit_nlinear_parameters settings = gsl_multifit_nlinear_default_parameters();
  settings.h_df = 1e-6;  // well above the 1e-13 root tolerance inside the residuals

  std::unique_ptr<gsl_multifit_nlinear_workspace, WorkspaceDeleter> w(
      gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &settings, n, p));
  std::unique_ptr<gsl_vector, VectorDeleter> x0(gsl_vector_alloc(p));
  for (std::size_t i = 0; i < p; ++i)
    gsl_vector_set(x0.get(), i, free.unknown_of(i, initial.*(free.key(i).member)));
  gsl_multifit_nlinear_init(x0.get(), &fdf, w.get());

  constexpr std::size_t max_iterations = 200;
  int info = 0;
  const int status = gsl_multifit_nlinear_driver(max_iterations, 1e-10, 1e-10, 0.0, nullptr,
                                                 nullptr, &info, w.get());

  FitResult result;
  const gsl_vector* x = gsl_multifit_nlinear_position(w.get());
  std::unique_ptr<gsl_matrix, MatrixDeleter> covariance(gsl_matrix_alloc(p, p));
  gsl_multifit_nlinear_covar(gsl_multifit_nlinear_jac(w.get()), 0.0, covariance.get());
  const double norm = gsl_blas_dnrm2(gsl_multifit_nlinear_residual(w.get()));
  result.chi2 = norm * norm;
  result.dof = static_cast<int>(n - p);
  result.reduced_chi2 = result.chi2 / result.dof;
  result.iterations = gsl_multifit_nlinear_niter(w.get());
  result.status = gsl_strerror(status);
  result.fitted = free.parameters(x);
  result.correlation.assign(p, std::vector<double>(p, 0.0));
  for (std::size_t i = 0; i < p; ++i)
    for (std::size_t j = 0; j < p; ++j) {
      const double cii = gsl_matrix_get(covariance.get(), i, i);
      const double cjj = gsl_matrix_get(covariance.get(), j, j);
      // a parameter the data do not constrain has a zero row: its correlations are 0
      if (cii > 0.0 && cjj > 0.0)
        result.correlation[i][j] = gsl_matrix_get(covariance.get(), i, j) / std::sqrt(cii * cjj);
    }
  for (std::size_t i = 0; i < p; ++i) {
    const double unknown = gsl_vector_get(x, i);
    const double sd_unknown =
        std::sqrt(gsl_matrix_get(covariance.get(), i, i) * result.reduced_chi2);
    result.parameters.push_back({free.key(i).name, initial.*(free.key(i).member),
                                 free.value_of(i, unknown),
                                 free.jacobian_of(i, unknown) * sd_unknown});
  }
  return result;
}

}  // namespace lubeclm
