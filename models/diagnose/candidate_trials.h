// The candidates of one forward-selection step (diagnosis.md step 3): every usable effect not yet selected,
// fitted on top of the selected set, judged by the gates (relative fall of the cross-validated error, delta-BIC,
// plausibility of every beta of the new set) and ordered by cross-validated error.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "models/diagnose/effect_selection.h"
#include "models/diagnose/linearisation.h"

namespace edrive::diagnose {

// Re-judges a trial of the set Q on the nonlinear model (bounded refit of the set); false if the model fails there.
using NonlinearTrial = std::function<bool(const std::vector<int>& Q, CandidateTrial& t)>;

// Why beta is implausible for e ("" if it is plausible): the sign is checked first, then the range.
std::string implausibility(const EffectInfo& e, double beta);

// Fills t's gain, delta-BIC, plausibility and verdict from its betas, chi^2 and cross-validated error against
// the current state cur; Q is the set the betas belong to.
void judge_trial(CandidateTrial& t, const std::vector<int>& Q, const Linearisation& cur, const std::vector<EffectInfo>& effects,
                 const Options& o, double lnN);

bool passes_gates(const CandidateTrial& t, const Options& o);

// All candidates on top of lin, best cross-validated first. With `nonlinear`, the best o.nonlinear_trials of
// them are re-judged on the model itself and the list re-sorted.
std::vector<CandidateTrial> trials_on_top(const Linearisation& lin, const std::vector<EffectInfo>& effects, const std::vector<bool>& usable,
                                          const Options& o, double lnN, const NonlinearTrial& nonlinear = {});

}  // namespace edrive::diagnose
