// Forward stepwise selection validated out of sample (diagnosis.md step 3): from the nominal state, the best
// candidate (lowest cross-validated error) that passes every gate is accepted and the model re-linearised
// with it, until nothing passes, reduced chi^2 is inside its band, or o.max_effects are selected. Used once on
// the data and again for every bootstrap resample.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "models/diagnose/candidate_trials.h"
#include "models/diagnose/linearisation.h"

namespace edrive::diagnose {

struct Selection {
  std::vector<Linearisation> states;         // states[0] nominal, one per accepted effect
  std::vector<double> gain_path, bic_path;   // per state (0 for the nominal one)
  std::vector<CandidateTrial> final_trials;  // candidates on top of the final set
  std::string stop_reason;
  const std::vector<int>& selected() const { return states.back().sel; }
  const Linearisation& final_state() const { return states.back(); }
};

// The state of the set `sel` with the accepted candidate's betas as `start`; false if it cannot be built.
using Relinearise = std::function<bool(const std::vector<int>& sel, const std::vector<double>& start, Linearisation& out)>;

// want_trials: keep the candidates on top of the final set (the report's "rejected" list and the unexplained
// check); the bootstrap does without.
Selection forward_select(Linearisation nominal, const Relinearise& relinearise, const std::vector<EffectInfo>& effects,
                         const std::vector<bool>& usable, const Options& o, bool want_trials, const NonlinearTrial& nonlinear = {});

}  // namespace edrive::diagnose
