// SPDX-License-Identifier: GPL-2.0-only
// Least-squares fit of model constants to measured flow curves (GSL multifit_nlinear).
#ifndef LUBECLM_FLOW_CURVE_FIT_H
#define LUBECLM_FLOW_CURVE_FIT_H

#include <string>
#include <vector>

#include "model_parameters.h"

namespace lubeclm {

// One measured steady state at imposed rate, in log space.
struct Observation {
  double phi = 0.0;
  double gdot = 0.0;
  double ln_sigma = 0.0;     // ln sigma_xy
  double sd_ln_sigma = 1.0;  // relative standard error of sigma_xy (1 when not given)
  bool has_pressure = false;
  double ln_P = 0.0;
  double sd_ln_P = 1.0;
  // The material of this datum where it differs from the parameter file's (0: the file's):
  // data from simulations at several F_CL or stiffnesses, given in the units of the file.
  double eta_f = 0.0;
  double k_n = 0.0;
};

// p with the datum's own eta_f and k_n where it has them.
ModelParameters material_of(const ModelParameters& p, const Observation& o);

// Reads a CSV with columns phi, gdot or gdot_over_gdot0, eta_r or sigma_xy, and optionally
// P, stderr (standard error of the eta_r or sigma_xy column), P_stderr, and the datum's own
// eta_f and k_n; other columns are ignored. gdot_0 and eta_f come from p where the row does
// not give them. Throws std::runtime_error.
std::vector<Observation> read_observations(const std::string& path, const ModelParameters& p);

struct FittedParameter {
  std::string key;
  double initial = 0.0;
  double value = 0.0;
  double std_error = 0.0;  // from the covariance, scaled by the reduced chi^2
};

// The model state that answers one datum: at its rate, the state closest to it.
struct FittedDatum {
  bool reached = false;  // false: the model has no flowing state at that phi and rate
  double sigma_xy = 0.0;
  double P = 0.0;
  double residual_sigma = 0.0;  // (ln model - ln data) / sd, i.e. in units of the datum's error
  double residual_P = 0.0;      // the same for P (0 when the datum has no P)
};

std::vector<FittedDatum> model_at_data(const ModelParameters& p,
                                       const std::vector<Observation>& data);

struct FitResult {
  std::vector<FittedParameter> parameters;
  std::vector<std::vector<double>> correlation;  // of the fitted parameters, in their order
  ModelParameters fitted;
  double chi2 = 0.0;
  int dof = 0;
  double reduced_chi2 = 0.0;
  std::size_t iterations = 0;
  std::string status;  // GSL's word for how the driver stopped
};

// Residuals are (ln model - ln data) / sd of sigma_xy (and of P where given). At a rate with
// several model states (an S-curve), the state closest to the datum is used. Throws
// std::invalid_argument for unknown or non-fittable keys and too few data.
FitResult fit_flow_curves(const ModelParameters& initial, const std::vector<std::string>& free_keys,
                          const std::vector<Observation>& data);

}  // namespace lubeclm

#endif
