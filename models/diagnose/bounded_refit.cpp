#include "models/diagnose/bounded_refit.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "models/diagnose/profile_interval.h"
#include "models/diagnose/refit_cost.h"
#include "models/diagnose/weighted_fit.h"

namespace edrive::diagnose {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Standard errors (inflated by the Birge ratio) and the at-bound flags from the weighted Jacobian at the optimum.
void standard_errors(const RefitProblem& p, RefitResult& res, ProfileSetup& s) {
  const std::size_t k = res.beta.size();
  const Eigen::Index n = p.measured_W.size();
  Eigen::MatrixXd J = res.jacobian_W;
  for (Eigen::Index i = 0; i < n; ++i) J.row(i) /= p.sigma_W(i);
  Eigen::VectorXd unused;
  if (!solve_spd(J.transpose() * J, Eigen::VectorXd::Zero(static_cast<Eigen::Index>(k)), unused, &s.covariance))
    s.covariance.resize(0, 0);
  res.inflation = std::max(1.0, std::sqrt(res.chi2 / static_cast<double>(n - static_cast<Eigen::Index>(k))));
  s.se_raw.assign(k, std::numeric_limits<double>::infinity());
  res.se.assign(k, std::numeric_limits<double>::infinity());
  for (std::size_t j = 0; j < k; ++j) {
    const auto jj = static_cast<Eigen::Index>(j);
    if (s.covariance.size() != 0) s.se_raw[j] = std::sqrt(std::max(0.0, s.covariance(jj, jj)));
    res.se[j] = s.se_raw[j] * res.inflation;
    const double span = std::max(1.0, p.upper[j] - p.lower[j]);
    res.at_bound.push_back(std::abs(res.beta[j] - p.lower[j]) <= 1e-9 * span || std::abs(res.beta[j] - p.upper[j]) <= 1e-9 * span);
  }
}

// The 95 % interval of beta_j: from the profile, or hat +- sqrt(threshold) se_raw (clipped to the bounds).
void interval(RefitCost& cost, const RefitProblem& p, const RefitOptions& options, const ProfileSetup& s, std::size_t j, RefitResult& res) {
  if (!options.profile) {
    const double hat = res.beta[j];
    res.ci_low[j] = std::max(p.lower[j], hat - s.target * s.se_raw[j]);
    res.ci_high[j] = std::min(p.upper[j], hat + s.target * s.se_raw[j]);
    res.ci_low_open[j] = res.ci_low[j] <= p.lower[j];
    res.ci_high_open[j] = res.ci_high[j] >= p.upper[j];
    return;
  }
  const ProfileEnd low = profile_end(cost, p, s, j, -1);
  const ProfileEnd high = profile_end(cost, p, s, j, +1);
  res.ci_low[j] = low.t;
  res.ci_low_open[j] = low.open;
  res.ci_high[j] = high.t;
  res.ci_high_open[j] = high.open;
}

}  // namespace

RefitResult bounded_refit(const RefitProblem& p, const RefitOptions& options) {
  RefitResult res;
  const std::size_t k = p.start.size();
  const Eigen::Index n = p.measured_W.size();
  if (k == 0 || n <= static_cast<Eigen::Index>(k)) {
    res.message = "nothing to refit";
    return res;
  }
  RefitCost cost(p);
  std::vector<double> x(k);
  for (std::size_t j = 0; j < k; ++j) x[j] = std::clamp(p.start[j], p.lower[j], p.upper[j]);
  ceres::Solver::Summary summary;
  res.chi2 = minimise(cost, p, x, -1, options.max_iterations, {}, &summary);
  res.message = summary.BriefReport();
  res.iterations = static_cast<int>(summary.iterations.size());
  res.evaluations = cost.evaluations();
  if (!std::isfinite(res.chi2)) {
    res.message = "refit failed: " + res.message;
    return res;
  }
  res.beta = x;
  if (!cost.model_at(x, res.model_W, res.jacobian_W)) {
    res.message = "model evaluation failed at the optimum";
    return res;
  }
  res.ok = true;

  ProfileSetup s;
  standard_errors(p, res, s);
  s.optimum = x;
  s.chi2_min = res.chi2;
  s.target = std::sqrt(options.delta_chi2) * res.inflation;
  s.inflation = res.inflation;
  s.tolerance_se = options.profile_tolerance_se;
  s.max_iterations = options.max_iterations;
  res.ci_low.assign(k, kNaN);
  res.ci_high.assign(k, kNaN);
  res.ci_low_open.assign(k, false);
  res.ci_high_open.assign(k, false);
  for (std::size_t j = 0; j < k; ++j) interval(cost, p, options, s, j, res);
  res.evaluations = cost.evaluations();
  return res;
}

}  // namespace edrive::diagnose
