#include "models/diagnose/refit_cost.h"

#include <cmath>
#include <limits>

#include <ceres/problem.h>

#include "lib/error.h"

namespace edrive::diagnose {

RefitCost::RefitCost(const RefitProblem& p) : p_(p) {
  set_num_residuals(static_cast<int>(p.measured_W.size()));
  for (std::size_t j = 0; j < p.start.size(); ++j) mutable_parameter_block_sizes()->push_back(1);
}

bool RefitCost::evaluate_at(const std::vector<double>& beta) const {
  if (cached_ && beta == beta_) return true;
  cached_ = false;
  ++evaluations_;
  try {
    if (!p_.model(beta, model_W_, &jacobian_W_)) return false;
  } catch (const Error&) {
    return false;
  }
  const Eigen::Index n = p_.measured_W.size();
  const auto k = static_cast<Eigen::Index>(beta.size());
  if (model_W_.size() != n || jacobian_W_.rows() != n || jacobian_W_.cols() != k) return false;
  beta_ = beta;
  cached_ = true;
  return true;
}

bool RefitCost::Evaluate(double const* const* x, double* residuals, double** jacobians) const {
  const std::size_t k = p_.start.size();
  std::vector<double> beta(k);
  for (std::size_t j = 0; j < k; ++j) beta[j] = x[j][0];
  if (!evaluate_at(beta)) return false;
  const Eigen::Index n = p_.measured_W.size();
  for (Eigen::Index i = 0; i < n; ++i) {
    residuals[i] = (model_W_(i) - p_.measured_W(i)) / p_.sigma_W(i);
    if (!std::isfinite(residuals[i])) return false;
  }
  if (jacobians == nullptr) return true;
  for (std::size_t j = 0; j < k; ++j)
    if (jacobians[j] != nullptr)
      for (Eigen::Index i = 0; i < n; ++i) jacobians[j][i] = jacobian_W_(i, static_cast<Eigen::Index>(j)) / p_.sigma_W(i);
  return true;
}

bool RefitCost::model_at(const std::vector<double>& beta, Eigen::VectorXd& model_W, Eigen::MatrixXd& jacobian_W) const {
  if (!evaluate_at(beta)) return false;
  model_W = model_W_;
  jacobian_W = jacobian_W_;
  return true;
}

namespace {

ceres::Solver::Options solver_options(int max_iterations, const MinimiseTolerances& tol) {
  ceres::Solver::Options so;
  so.minimizer_type = ceres::TRUST_REGION;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = max_iterations;
  so.function_tolerance = tol.function;
  so.gradient_tolerance = tol.gradient;
  so.parameter_tolerance = tol.parameter;
  so.num_threads = 1;
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  return so;
}

// chi^2 at x with every beta held (nothing to minimise); NaN where the model fails.
double chi2_at(RefitCost& cost, const RefitProblem& p, const std::vector<double>& x) {
  std::vector<double> r(static_cast<std::size_t>(p.measured_W.size()));
  std::vector<const double*> px;
  for (const double& v : x) px.push_back(&v);
  if (!cost.Evaluate(px.data(), r.data(), nullptr)) return std::numeric_limits<double>::quiet_NaN();
  double c = 0.0;
  for (double v : r) c += v * v;
  return c;
}

}  // namespace

double minimise(RefitCost& cost, const RefitProblem& p, std::vector<double>& x, int held, int max_iterations,
                const MinimiseTolerances& tol, ceres::Solver::Summary* summary_out) {
  const std::size_t k = x.size();
  if (k == 1 && held == 0) return chi2_at(cost, p, x);
  ceres::Problem::Options po;
  po.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  std::vector<double*> blocks;
  for (std::size_t j = 0; j < k; ++j) blocks.push_back(&x[j]);
  problem.AddResidualBlock(&cost, nullptr, blocks);
  for (std::size_t j = 0; j < k; ++j) {
    if (static_cast<int>(j) == held || !(p.lower[j] < p.upper[j])) {
      problem.SetParameterBlockConstant(&x[j]);
      continue;
    }
    if (std::isfinite(p.lower[j])) problem.SetParameterLowerBound(&x[j], 0, p.lower[j]);
    if (std::isfinite(p.upper[j])) problem.SetParameterUpperBound(&x[j], 0, p.upper[j]);
  }
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options(max_iterations, tol), &problem, &summary);
  if (summary_out != nullptr) *summary_out = summary;
  if (!summary.IsSolutionUsable()) return std::numeric_limits<double>::quiet_NaN();
  return 2.0 * summary.final_cost;
}

}  // namespace edrive::diagnose
