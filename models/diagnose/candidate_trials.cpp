#include "models/diagnose/candidate_trials.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

namespace edrive::diagnose {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The linearised fit of lin.sel + j on lin's Gram matrices.
CandidateTrial linear_trial(const Linearisation& lin, int j, const std::vector<EffectInfo>& effects, const Options& o, double lnN) {
  std::vector<int> Q = lin.sel;
  Q.push_back(j);
  CandidateTrial t;
  t.effect = j;
  const SubsetFit fit = fit_subset(*lin.g, Q);
  if (!fit.ok) {
    t.chi2 = t.cv_error = kInf;
    t.cv_gain = -kInf;
    t.delta_bic = kInf;
    t.verdict = "signature linearly dependent on the selected set";
    return t;
  }
  t.betas = absolute_betas(lin, Q, fit.beta);
  t.chi2 = fit.chi2;
  t.cv_error = cv_error(*lin.g, Q);
  judge_trial(t, Q, lin, effects, o, lnN);
  return t;
}

bool by_cv_error(const CandidateTrial& a, const CandidateTrial& b) { return a.cv_error < b.cv_error; }

// A strongly nonlinear law (an exponent far from 0) is mis-sized by its signature at beta = 0, often beyond its
// plausible range: the best candidates of the linearisation are re-judged on the model itself.
void rejudge_best_on_model(std::vector<CandidateTrial>& trials, const Linearisation& lin, const std::vector<EffectInfo>& effects,
                           const Options& o, double lnN, const NonlinearTrial& nonlinear) {
  for (std::size_t t = 0; t < trials.size() && static_cast<int>(t) < o.nonlinear_trials; ++t) {
    if (!std::isfinite(trials[t].cv_error)) continue;
    std::vector<int> Q = lin.sel;
    Q.push_back(trials[t].effect);
    CandidateTrial nt = trials[t];
    if (!nonlinear(Q, nt)) continue;
    judge_trial(nt, Q, lin, effects, o, lnN);
    nt.verdict += " (on the nonlinear refit)";
    trials[t] = nt;
  }
  std::stable_sort(trials.begin(), trials.end(), by_cv_error);
}

}  // namespace

std::string implausibility(const EffectInfo& e, double beta) {
  if (!sign_as_expected(e, beta)) return fmt::format("{}: beta = {:.3g} has the opposite of the expected sign", e.id, beta);
  if (!in_plausible_range(e, beta)) return fmt::format("{}: beta = {:.3g} outside [{:.3g}, {:.3g}]", e.id, beta, e.beta_min, e.beta_max);
  return "";
}

void judge_trial(CandidateTrial& t, const std::vector<int>& Q, const Linearisation& cur, const std::vector<EffectInfo>& effects,
                 const Options& o, double lnN) {
  t.cv_gain = cur.cv > 0.0 ? (cur.cv - t.cv_error) / cur.cv : 0.0;
  t.delta_bic = t.chi2 - cur.chi2 + lnN;
  std::vector<std::string> why;
  if (!(t.cv_gain >= o.min_cv_gain)) why.push_back(fmt::format("CV gain {:.1f} % < {:.0f} %", 100.0 * t.cv_gain, 100.0 * o.min_cv_gain));
  if (!(t.delta_bic <= o.max_delta_bic)) why.push_back(fmt::format("delta-BIC {:+.1f} > {:.0f}", t.delta_bic, o.max_delta_bic));
  t.plausible = true;
  for (std::size_t c = 0; c < Q.size(); ++c) {
    const std::string w = implausibility(effects[static_cast<std::size_t>(Q[c])], t.betas[c]);
    if (!w.empty()) {
      t.plausible = false;
      why.push_back("implausible: " + w);
    }
  }
  t.verdict = why.empty() ? "passes the gates" : fmt::format("{}", fmt::join(why, "; "));
}

bool passes_gates(const CandidateTrial& t, const Options& o) { return t.cv_gain >= o.min_cv_gain && t.delta_bic <= o.max_delta_bic && t.plausible; }

std::vector<CandidateTrial> trials_on_top(const Linearisation& lin, const std::vector<EffectInfo>& effects, const std::vector<bool>& usable,
                                          const Options& o, double lnN, const NonlinearTrial& nonlinear) {
  std::vector<CandidateTrial> trials;
  for (std::size_t j = 0; j < effects.size(); ++j) {
    if (!usable[j] || std::find(lin.sel.begin(), lin.sel.end(), static_cast<int>(j)) != lin.sel.end()) continue;
    trials.push_back(linear_trial(lin, static_cast<int>(j), effects, o, lnN));
  }
  std::stable_sort(trials.begin(), trials.end(), by_cv_error);
  if (nonlinear) rejudge_best_on_model(trials, lin, effects, o, lnN, nonlinear);
  return trials;
}

}  // namespace edrive::diagnose
