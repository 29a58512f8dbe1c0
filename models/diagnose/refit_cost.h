// The cost of a bounded refit (bounded_refit.h): the weighted residuals (P_model(beta) - P_meas) / sigma as one
// Ceres cost function with k parameter blocks of size 1 (so a profile can hold one beta constant), and the
// Levenberg-Marquardt minimisation over the betas not held.
//
// Every evaluation asks the model for its Jacobian as well and keeps the last one. Both models of the diagnosis
// deliver it with the values (the implicit-function theorem reuses each steady state's factorised Jacobian; the
// linear model has it for free), and Ceres evaluates a candidate's cost first and, once it accepts the step, its
// Jacobian at the same betas: that second request is then a copy instead of another model evaluation.
#pragma once

#include <vector>

#include <Eigen/Dense>
#include <ceres/cost_function.h>
#include <ceres/solver.h>

#include "models/diagnose/bounded_refit.h"

namespace edrive::diagnose {

class RefitCost final : public ceres::CostFunction {
 public:
  explicit RefitCost(const RefitProblem& p);

  bool Evaluate(double const* const* x, double* residuals, double** jacobians) const override;

  // The model and d model / d beta (unweighted) at `beta`, from the last evaluation if it was there.
  bool model_at(const std::vector<double>& beta, Eigen::VectorXd& model_W, Eigen::MatrixXd& jacobian_W) const;

  int evaluations() const { return evaluations_; }

 private:
  bool evaluate_at(const std::vector<double>& beta) const;  // fills the cache; false where the model fails

  const RefitProblem& p_;
  mutable int evaluations_ = 0;
  mutable bool cached_ = false;
  mutable std::vector<double> beta_;
  mutable Eigen::VectorXd model_W_;
  mutable Eigen::MatrixXd jacobian_W_;
};

// Stopping rules of one minimisation (Ceres's relative function, gradient and parameter tolerances).
struct MinimiseTolerances {
  double function = 1e-14, gradient = 1e-14, parameter = 1e-13;
};

// Minimises chi^2 over the betas other than `held` (-1: all) within their bounds, starting from x; returns chi^2
// (NaN on failure) and leaves the optimum in x. summary_out (optional) receives Ceres's summary.
double minimise(RefitCost& cost, const RefitProblem& p, std::vector<double>& x, int held, int max_iterations,
                const MinimiseTolerances& tol = {}, ceres::Solver::Summary* summary_out = nullptr);

}  // namespace edrive::diagnose
