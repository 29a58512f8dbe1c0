// The selection's steps on the nonlinear model (diagnosis.md step 3, "Linear and nonlinear models"): an
// accepted set is refit with bounds and the model re-linearised at the refit betas, so the next candidates are
// screened with their signatures and the residual there; and a candidate can be re-judged on a bounded refit
// of its set. Both refits are quick (no profile intervals).
#pragma once

#include <vector>

#include "models/diagnose/effect_selection.h"
#include "models/diagnose/linearisation.h"
#include "models/diagnose/refit_model.h"
#include "models/diagnose/selection_context.h"

namespace edrive::diagnose {

// The state of `set` refit from `start`, with the Jacobian of all effects at the refit betas as its local
// signatures; false if the refit or the model fails.
bool relinearise_at_refit(const SelectionContext& ctx, const RefitModel& model, const std::vector<int>& set, const std::vector<double>& start,
                          Linearisation& out);

// t re-judged on the bounded refit of Q from t.betas: its betas and chi^2 there, and the cross-validated error
// of the model linearised at the refit betas; false if the refit fails or that error is not finite.
bool trial_on_refit(const SelectionContext& ctx, const RefitModel& model, const std::vector<int>& Q, CandidateTrial& t);

}  // namespace edrive::diagnose
