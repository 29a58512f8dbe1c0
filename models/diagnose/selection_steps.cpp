#include "models/diagnose/selection_steps.h"

#include "models/diagnose/fit_quality.h"
#include "models/diagnose/gauss_newton_stepwise.h"

namespace edrive::diagnose {

namespace {

Selection run_selection(const SelectionContext& ctx, const RefitModel& model) {
  const Options& o = ctx.options;
  const bool gauss_newton = model.nonlinear() && o.refit;
  const Relinearise linear_step = [&](const std::vector<int>& set, const std::vector<double>&, Linearisation& out) {
    return ctx.linear_state(set, out);
  };
  const Relinearise nonlinear_step = [&](const std::vector<int>& set, const std::vector<double>& start, Linearisation& out) {
    return relinearise_at_refit(ctx, model, set, start, out);
  };
  const NonlinearTrial nonlinear_trial = [&](const std::vector<int>& Q, CandidateTrial& t) { return trial_on_refit(ctx, model, Q, t); };
  return forward_select(ctx.nominal, gauss_newton ? nonlinear_step : linear_step, ctx.effects, ctx.usable, o, true,
                        gauss_newton && o.nonlinear_trials > 0 ? nonlinear_trial : NonlinearTrial{});
}

SelectionStep step_of(const SelectionContext& ctx, const Selection& sel, std::size_t s) {
  const Linearisation& lin = sel.states[s];
  SelectionStep st;
  st.step = static_cast<int>(s);
  st.effects = lin.sel;
  st.added = s == 0 ? -1 : lin.sel.back();
  st.betas = lin.beta;
  st.fit = fit_quality(ctx.y, lin.pred_W, ctx.sigma, static_cast<int>(s));
  st.cv_error = lin.cv;
  st.cv_mape_pct = cv_mape_pct(lin, lin.sel, ctx.y, ctx.fold_of_point());
  st.cv_gain = sel.gain_path[s];
  st.delta_bic = sel.bic_path[s];
  return st;
}

}  // namespace

SelectionOutcome select_effects(const SelectionContext& ctx, const RefitModel& model) {
  SelectionOutcome out;
  out.selection = run_selection(ctx, model);
  const Selection& sel = out.selection;
  for (std::size_t s = 0; s < sel.states.size(); ++s) {
    SelectionStep st = step_of(ctx, sel, s);
    if (s > 0 && !(st.cv_error < out.steps.back().cv_error)) out.cv_fell_every_step = false;
    out.steps.push_back(std::move(st));
  }
  if (!out.cv_fell_every_step)
    out.warnings.push_back("the cross-validated error re-evaluated at the refit betas did not fall at every accepted step (nonlinearity)");
  for (std::size_t t = 0; t < sel.final_trials.size() && static_cast<int>(t) < ctx.options.listed_rejected; ++t)
    out.rejected.push_back(sel.final_trials[t]);
  return out;
}

}  // namespace edrive::diagnose
