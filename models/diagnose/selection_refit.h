// Stage 4 of the diagnosis (diagnosis.md step 4): the bounded refit of the selected set with profile-likelihood
// intervals (or beta +- 1.96 SE), on the nonlinear model if given, and the quality after it. Without the refit
// (or if it fails) the stepwise betas stand, with Birge-inflated standard errors of the final linearisation
// and intervals clipped to the plausible range.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "models/diagnose/refit_model.h"
#include "models/diagnose/selection_context.h"
#include "models/diagnose/selection_steps.h"

namespace edrive::diagnose {

struct RefitOutcome {
  // Per selected effect, in the order of the selected set.
  std::vector<double> beta, se, ci_low, ci_high;
  std::vector<bool> ci_low_open, ci_high_open, at_bound;
  Eigen::VectorXd pred_W;  // the model after the selection [W]
  bool done = false, used_model = false;
  std::string message;
  FitQuality after;
  double cv_mape_after_pct = 0.0;
  std::vector<double> dP_after_pct, z_after;
  std::vector<std::string> warnings;
};

RefitOutcome refit_selected(const SelectionContext& ctx, const RefitModel& model, const SelectionOutcome& selection);

}  // namespace edrive::diagnose
