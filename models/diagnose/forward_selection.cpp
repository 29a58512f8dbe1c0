#include "models/diagnose/forward_selection.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "models/diagnose/fit_quality.h"

namespace edrive::diagnose {

namespace {

// Why the selection stops before trying candidates on top of cur ("" to go on); count is the number of points.
std::string stop_before_trials(const Linearisation& cur, double count, const Options& o) {
  const int p = static_cast<int>(cur.sel.size());
  const int dof = static_cast<int>(std::lround(count)) - p;
  if (dof <= 1) return "no degrees of freedom left";
  if (cur.chi2 / dof <= chi2_band(dof)) return fmt::format("reduced chi^2 {:.2f} inside its band (<= {:.2f})", cur.chi2 / dof, chi2_band(dof));
  if (p >= o.max_effects) return fmt::format("{} effect{} selected (the maximum)", p, p == 1 ? "" : "s");
  return "";
}

}  // namespace

Selection forward_select(Linearisation nominal, const Relinearise& relinearise, const std::vector<EffectInfo>& effects,
                         const std::vector<bool>& usable, const Options& o, bool want_trials, const NonlinearTrial& nonlinear) {
  Selection s;
  const double count = nominal.g->count, lnN = std::log(count);
  s.states.push_back(std::move(nominal));
  s.gain_path.push_back(0.0);
  s.bic_path.push_back(0.0);
  for (;;) {
    const Linearisation& cur = s.states.back();
    if (std::string stop = stop_before_trials(cur, count, o); !stop.empty()) {
      s.stop_reason = std::move(stop);
      if (want_trials) s.final_trials = trials_on_top(cur, effects, usable, o, lnN);
      return s;
    }
    std::vector<CandidateTrial> trials = trials_on_top(cur, effects, usable, o, lnN, nonlinear);
    auto pick = std::find_if(trials.begin(), trials.end(), [&](const CandidateTrial& t) { return passes_gates(t, o); });
    if (pick == trials.end()) {
      s.stop_reason = fmt::format("no candidate passes the gates (CV gain >= {:.0f} %, delta-BIC <= {:.0f}, plausible beta)",
                                  100.0 * o.min_cv_gain, o.max_delta_bic);
      if (want_trials) s.final_trials = std::move(trials);
      return s;
    }
    std::vector<int> Q = cur.sel;
    Q.push_back(pick->effect);
    Linearisation next;
    if (!relinearise(Q, pick->betas, next)) {
      s.stop_reason = fmt::format("the model could not be refit with '{}'", effects[static_cast<std::size_t>(pick->effect)].id);
      if (want_trials) s.final_trials = std::move(trials);
      return s;
    }
    s.gain_path.push_back(pick->cv_gain);
    s.bic_path.push_back(pick->delta_bic);
    s.states.push_back(std::move(next));
  }
}

}  // namespace edrive::diagnose
