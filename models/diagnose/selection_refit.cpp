#include "models/diagnose/selection_refit.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "models/diagnose/fit_quality.h"

namespace edrive::diagnose {

namespace {

constexpr double kZ95 = 1.959964;  // two-sided 95 % normal quantile

// The stepwise betas of the final state, with SE and 95 % intervals of its linear fit.
RefitOutcome stepwise_estimates(const SelectionContext& ctx, const Linearisation& fin) {
  const std::vector<int>& S = fin.sel;
  const std::size_t k = S.size();
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  RefitOutcome r;
  r.beta = fin.beta;
  r.se.assign(k, kNaN);
  r.ci_low.assign(k, kNaN);
  r.ci_high.assign(k, kNaN);
  r.ci_low_open.assign(k, false);
  r.ci_high_open.assign(k, false);
  r.at_bound.assign(k, false);
  r.pred_W = fin.pred_W;
  const SubsetFit fit = fit_subset(*fin.g, S);
  const double infl = k > 0 ? std::max(1.0, std::sqrt(fin.chi2 / static_cast<double>(ctx.n - static_cast<Eigen::Index>(k)))) : 1.0;
  for (std::size_t c = 0; c < k && fit.ok; ++c) {
    const EffectInfo& e = ctx.effect(S[c]);
    r.se[c] = std::sqrt(fit.covariance(static_cast<Eigen::Index>(c), static_cast<Eigen::Index>(c))) * infl;
    r.ci_low[c] = std::max(e.beta_min, r.beta[c] - kZ95 * r.se[c]);
    r.ci_high[c] = std::min(e.beta_max, r.beta[c] + kZ95 * r.se[c]);
    r.ci_low_open[c] = r.ci_low[c] <= e.beta_min;
    r.ci_high_open[c] = r.ci_high[c] >= e.beta_max;
  }
  return r;
}

void take_bounded_refit(RefitOutcome& r, const RefitModel& model, const Linearisation& fin, bool profile) {
  RefitOptions rop;
  rop.profile = profile;
  const RefitResult rr = bounded_refit(model.problem(fin.sel, r.beta), rop);
  r.message = rr.message;
  if (!rr.ok) {
    r.warnings.push_back("the bounded refit failed (" + rr.message + "): the stepwise betas are reported");
    return;
  }
  r.done = true;
  r.beta = rr.beta;
  r.se = rr.se;
  r.ci_low = rr.ci_low;
  r.ci_high = rr.ci_high;
  r.ci_low_open = rr.ci_low_open;
  r.ci_high_open = rr.ci_high_open;
  r.at_bound = rr.at_bound;
  r.pred_W = rr.model_W;
}

}  // namespace

RefitOutcome refit_selected(const SelectionContext& ctx, const RefitModel& model, const SelectionOutcome& selection) {
  const Linearisation& fin = selection.final_state();
  const std::size_t k = fin.sel.size();
  RefitOutcome r = stepwise_estimates(ctx, fin);
  r.used_model = model.nonlinear() && ctx.options.refit;
  if (k > 0 && ctx.options.refit) take_bounded_refit(r, model, fin, ctx.options.profile);
  r.after = fit_quality(ctx.y, r.pred_W, ctx.sigma, static_cast<int>(k));
  r.cv_mape_after_pct = selection.steps.back().cv_mape_pct;
  r.dP_after_pct = deviation_pct(ctx.y, r.pred_W);
  for (Eigen::Index i = 0; i < ctx.n; ++i) r.z_after.push_back((ctx.y(i) - r.pred_W(i)) / ctx.sigma(i));
  return r;
}

}  // namespace edrive::diagnose
