// Stage 3 of the diagnosis (diagnosis.md steps 3 and 7): forward stepwise selection on the data, linear or,
// with the nonlinear model and refit on, re-linearised at every accepted step (Gauss-Newton stepwise) with the
// best candidates re-judged on nonlinear refits. Reports the error falling per step and the next rejected
// candidates; keeps the selection's states for the later stages.
#pragma once

#include <string>
#include <vector>

#include "models/diagnose/forward_selection.h"
#include "models/diagnose/refit_model.h"
#include "models/diagnose/selection_context.h"

namespace edrive::diagnose {

struct SelectionOutcome {
  Selection selection;
  std::vector<SelectionStep> steps;      // steps[0] nominal, one per accepted effect
  std::vector<CandidateTrial> rejected;  // the first o.listed_rejected candidates on top of the final set
  bool cv_fell_every_step = true;
  std::vector<std::string> warnings;

  const Linearisation& final_state() const { return selection.final_state(); }
  const std::vector<int>& selected() const { return selection.selected(); }
};

SelectionOutcome select_effects(const SelectionContext& ctx, const RefitModel& model);

}  // namespace edrive::diagnose
