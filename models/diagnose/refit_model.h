// The model every bounded refit of the diagnosis runs on (diagnosis.md step 4): the nonlinear model of
// Input::model if it is given, else the linear model P_model + S beta of the signatures. It turns a set of
// effects and start betas into a RefitProblem with the effects' plausible ranges as bounds.
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "models/diagnose/bounded_refit.h"
#include "models/diagnose/selection_context.h"

namespace edrive::diagnose {

class RefitModel {
 public:
  explicit RefitModel(const SelectionContext& ctx) : ctx_(ctx) {}  // ctx must outlive the model and its problems

  bool nonlinear() const { return static_cast<bool>(ctx_.in.model.evaluate); }

  // The nonlinear model at `betas` of `effects`; false (never a throw) where it fails or answers in the wrong
  // shape or with a non-finite Jacobian.
  bool evaluate(const std::vector<int>& effects, const std::vector<double>& betas, std::vector<double>& model_W, Eigen::MatrixXd* J_W) const;

  RefitProblem problem(const std::vector<int>& set, const std::vector<double>& start) const;

 private:
  const SelectionContext& ctx_;
};

}  // namespace edrive::diagnose
