// The diagnosis report assembled from the stages' parts (docs/diagnosis.md "The report"); report_json.cpp and
// report_text.cpp write it.
#include "models/diagnose/effect_selection_report.h"

#include <algorithm>

#include <fmt/format.h>

namespace edrive::diagnose {

namespace {

// Selected effect c of the final set: the refit's beta and interval beside the stepwise values of its step.
SelectedEffect ranked_effect(const SelectionContext& ctx, const DiagnosisParts& p, std::size_t c) {
  const std::vector<int>& S = p.selection.selected();
  const std::vector<SelectionStep>& steps = p.selection.steps;
  const std::vector<Linearisation>& states = p.selection.selection.states;
  const double chi2_0 = ctx.grams->bb;
  SelectedEffect se;
  se.effect = S[c];
  se.beta_linear = steps.back().betas[c];  // the stepwise value (linear fit, or the quick refit in the Gauss-Newton path)
  se.beta = p.refit.beta[c];
  se.se = p.refit.se[c];
  se.ci_low = p.refit.ci_low[c];
  se.ci_high = p.refit.ci_high[c];
  se.ci_low_open = p.refit.ci_low_open[c];
  se.ci_high_open = p.refit.ci_high_open[c];
  se.at_bound = p.refit.at_bound[c];
  se.explained_share = chi2_0 > 0.0 ? (states[c].chi2 - states[c + 1].chi2) / chi2_0 : 0.0;
  se.cv_mape_before_pct = steps[c].cv_mape_pct;
  se.cv_mape_after_pct = steps[c + 1].cv_mape_pct;
  se.delta_bic = steps[c + 1].delta_bic;
  se.inclusion_probability = p.inclusion.per_effect[static_cast<std::size_t>(S[c])];
  se.plausible = plausible(ctx.effect(S[c]), se.beta);
  for (const auto& cg : p.confounding.groups) {
    const bool mine = std::any_of(cg.members.begin(), cg.members.end(), [&](const ConfoundMember& m) { return m.effect == S[c]; });
    if (mine)
      for (const auto& m : cg.members)
        if (m.effect != S[c]) se.confounded_with.push_back(m.effect);
  }
  return se;
}

// What separates the selected effects from their stand-ins, then what a collinear set or an unexplained region asks for.
std::vector<std::string> next_measurements(const ConfoundingOutcome& confounding, const Unexplained& u) {
  std::vector<std::string> next;
  auto add = [&](const std::string& m) {
    if (std::find(next.begin(), next.end(), m) == next.end()) next.push_back(m);
  };
  for (const auto& cg : confounding.groups)
    if (cg.contains_selected)
      for (const auto& m : cg.separating_measurements) add(m);
  if (confounding.collinearity_index > 10.0 && next.empty())
    add("a measurement that varies the selected effects independently (their signatures are nearly collinear on this grid)");
  if (u.flag) add(fmt::format("more points in and around {} where the residual concentrates, with repeats to check the noise model", u.region.description));
  return next;
}

void append(std::vector<std::string>& to, const std::vector<std::string>& from) { to.insert(to.end(), from.begin(), from.end()); }

void take_where_it_fails(Report& rep, DataSummary&& d, WhereItFails&& w) {
  rep.n_points = d.n_points;
  rep.n_cells = d.n_cells;
  rep.folds_used = d.folds_used;
  rep.temperatures_C = std::move(d.temperatures_C);
  rep.modes = std::move(d.modes);
  rep.noise_floor_mape_pct = d.noise_floor_mape_pct;
  rep.dP_pct = std::move(w.dP_pct);
  rep.z = std::move(w.z);
  rep.before = w.before;
  rep.correlations = std::move(w.correlations);
  rep.spin_load = std::move(w.spin_load);
  rep.region_before = std::move(w.region);
}

void take_selection_and_refit(Report& rep, SelectionOutcome& s, RefitOutcome& r, BootstrapInclusion& b) {
  rep.steps = s.steps;
  rep.stop_reason = s.selection.stop_reason;
  rep.rejected = std::move(s.rejected);
  rep.cv_fell_every_step = s.cv_fell_every_step;
  rep.refit_done = r.done;
  rep.refit_used_model = r.used_model;
  rep.refit_message = r.message;
  rep.inclusion_probability = b.per_effect;
  rep.after = r.after;
  rep.cv_mape_after_pct = r.cv_mape_after_pct;
  rep.dP_after_pct = std::move(r.dP_after_pct);
  rep.z_after = std::move(r.z_after);
}

}  // namespace

Report assemble_report(const SelectionContext& ctx, DiagnosisParts p) {
  Report rep;
  rep.obs = ctx.in.obs;
  rep.effects = ctx.effects;
  rep.options = ctx.options;
  take_where_it_fails(rep, std::move(p.data), std::move(p.where));
  rep.screening = std::move(p.screening);
  take_selection_and_refit(rep, p.selection, p.refit, p.inclusion);
  rep.collinearity_index = p.confounding.collinearity_index;
  rep.collinearity_verdict = p.confounding.collinearity_verdict;
  rep.warnings = ctx.warnings;
  append(rep.warnings, p.selection.warnings);
  append(rep.warnings, p.refit.warnings);
  append(rep.warnings, p.confounding.warnings);
  for (std::size_t c = 0; c < p.selection.selected().size(); ++c) {
    rep.selected.push_back(ranked_effect(ctx, p, c));
    if (rep.selected.back().at_bound)
      rep.warnings.push_back(fmt::format("'{}' sits on a bound of its plausible range after the refit (beta = {:.4g})", ctx.effect(rep.selected.back().effect).id,
                                         rep.selected.back().beta));
  }
  rep.next_measurements = next_measurements(p.confounding, p.unexplained);
  rep.confounded = std::move(p.confounding.groups);
  rep.unexplained = std::move(p.unexplained);
  return rep;
}

}  // namespace edrive::diagnose
