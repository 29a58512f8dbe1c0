// Bounded nonlinear refit of the selected effects (diagnosis.md step 4): Ceres Levenberg-Marquardt on the
// weighted residuals (P_model(beta) - P_meas) / sigma with bounds [beta_min, beta_max], the model's own
// sensitivities as Jacobian. Reports beta, its standard error from the Gauss-Newton covariance (J^T W J)^-1
// inflated by the Birge ratio max(1, sqrt(chi^2 / (N - k))) (so an incomplete model does not claim the
// precision of a complete one), and the profile-likelihood 95 % interval: the betas where
// chi^2_profile(beta_j) = chi^2_min + 3.8415 s^2 (the chi^2_1 0.95 quantile, times the same inflation s^2),
// the other betas re-optimised within their bounds at every point. For a linear model this is exactly
// beta +- 1.96 SE; an interval that reaches a bound is reported open there.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace edrive::diagnose {

struct RefitProblem {
  std::vector<double> lower, upper, start;  // per fitted parameter
  Eigen::VectorXd measured_W, sigma_W;
  // The model loss at `betas` (n values) and, if jacobian_W is not null, d model / d beta (n x k); the refit
  // always asks for both (refit_cost.h). Returns false if the model cannot be evaluated there (Ceres then
  // shortens its step).
  std::function<bool(const std::vector<double>& betas, Eigen::VectorXd& model_W, Eigen::MatrixXd* jacobian_W)> model;
};

struct RefitOptions {
  bool profile = true;
  int max_iterations = 100;
  double delta_chi2 = 3.841459;  // chi^2_1 quantile 0.95
  // Each interval end is located to this many standard errors. The reports print the ends to 4 significant
  // digits, no finer than about 3e-4 SE on the shipped map (-0.06139 with SE 0.036), and the end's own
  // statistical uncertainty is about 0.1 x 1.96 SE (the SE is estimated from ~30 degrees of freedom).
  double profile_tolerance_se = 1e-4;
};

struct RefitResult {
  bool ok = false;
  std::string message;
  std::vector<double> beta, se, ci_low, ci_high;
  std::vector<bool> at_bound, ci_low_open, ci_high_open;
  double chi2 = 0.0;
  double inflation = 1.0;  // the Birge ratio applied to SE and to the profile threshold
  Eigen::VectorXd model_W;     // at the optimum
  Eigen::MatrixXd jacobian_W;  // d model / d beta at the optimum (n x k)
  int iterations = 0;
  int evaluations = 0;
};

RefitResult bounded_refit(const RefitProblem& problem, const RefitOptions& options = {});

}  // namespace edrive::diagnose
