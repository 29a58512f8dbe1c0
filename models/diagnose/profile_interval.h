// One end of the profile-likelihood interval of a refit beta (diagnosis.md step 4): the t on one side of the
// optimum where
//   g(t) = sqrt(chi^2_profile(t) - chi^2_min) - sqrt(threshold) = 0,
// the other betas re-minimised within their bounds at every t. g is linear in t for a quadratic profile (slope
// 1 / se_raw), so the search starts at the Wald end hat +- sqrt(threshold) se_raw and takes secant steps
// (extrapolating until the root is bracketed, then Illinois regula falsi). Each minimisation starts from the
// other betas' linear prediction (the covariance column) from the last solved point.
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "models/diagnose/bounded_refit.h"
#include "models/diagnose/refit_cost.h"

namespace edrive::diagnose {

struct ProfileSetup {
  std::vector<double> optimum;  // the refit betas
  double chi2_min = 0.0;
  double target = 0.0;          // sqrt(threshold)
  Eigen::MatrixXd covariance;   // (J^T W J)^-1 at the optimum; empty if singular (then no prediction)
  std::vector<double> se_raw;   // sqrt of its diagonal (not inflated)
  double tolerance_se = 1e-4;   // the end is located to this many inflated standard errors
  double inflation = 1.0;
  int max_iterations = 100;     // per minimisation
};

struct ProfileEnd {
  double t = 0.0;
  bool open = false;  // at the bound, or where the model stopped answering
};

ProfileEnd profile_end(RefitCost& cost, const RefitProblem& p, const ProfileSetup& s, std::size_t j, int side);

}  // namespace edrive::diagnose
