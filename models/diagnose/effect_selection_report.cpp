// The diagnosis report (docs/diagnosis.md "The report"): assembled from the stages' parts, and written as
// JSON (to_json) and for the terminal (to_text).
#include "models/diagnose/effect_selection_report.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace edrive::diagnose {

namespace {

// ---------------------------------------------------------------------------------------------------------
// Assembly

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

using nlohmann::json;

json num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json quality_json(const FitQuality& q) {
  return {{"n", q.n},
          {"p", q.p},
          {"chi2", num(q.chi2)},
          {"chi2_red", num(q.chi2_red)},
          {"chi2_band", num(q.chi2_band)},
          {"inside_band", q.inside_band},
          {"mape_pct", num(q.mape_pct)},
          {"signed_mean_pct", num(q.signed_mean_pct)},
          {"max_abs_dP_pct", num(q.max_abs_dP_pct)}};
}

const char* feature_name(RegionFeature f) {
  switch (f) {
    case RegionFeature::LnSpeed: return "ln_speed_rpm";
    case RegionFeature::LnTorque: return "ln_torque_Nm";
    case RegionFeature::OilTemperature: return "oil_temp_C";
  }
  return "";
}

json region_json(const Region& r) {
  json splits = json::array();
  for (const auto& s : r.splits) splits.push_back({{"feature", feature_name(s.feature)}, {"threshold", s.threshold}, {"side", s.upper ? ">" : "<="}});
  return {{"found", r.found},
          {"description", r.description},
          {"splits", splits},
          {"box",
           {{"speed_rpm", {num(r.speed_lo_rpm), num(r.speed_hi_rpm)}},
            {"torque_Nm", {num(r.torque_lo_Nm), num(r.torque_hi_Nm)}},
            {"oil_temp_C", {num(r.temp_lo_C), num(r.temp_hi_C)}}}},
          {"data_extent",
           {{"speed_rpm", {num(r.data_speed_min_rpm), num(r.data_speed_max_rpm)}},
            {"torque_Nm", {num(r.data_torque_min_Nm), num(r.data_torque_max_Nm)}},
            {"oil_temp_C", {num(r.data_temp_min_C), num(r.data_temp_max_C)}}}},
          {"n_points", r.points.size()},
          {"points", r.points},
          {"score", num(r.score)},
          {"sum_z", num(r.sum_z)},
          {"mean_dP_pct", num(r.mean_dP_pct)},
          {"p_value", num(r.p_value)}};
}

std::string id_of(const Report& r, int j) { return j >= 0 && j < static_cast<int>(r.effects.size()) ? r.effects[static_cast<std::size_t>(j)].id : "-"; }

std::string pct_or_dash(double v) { return std::isfinite(v) ? fmt::format("{:.0f} %", 100.0 * v) : "-"; }

std::string mode_name(int m) { return m == 0 ? "motor" : "generator"; }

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

nlohmann::json to_json(const Report& r) {
  json j;
  json temps = json::array(), modes = json::array();
  for (double t : r.temperatures_C) temps.push_back(t);
  for (int m : r.modes) modes.push_back(mode_name(m));
  j["data"] = {{"n_points", r.n_points}, {"n_cells", r.n_cells}, {"folds", r.folds_used}, {"oil_temperatures_C", temps}, {"modes", modes},
               {"noise_floor_mape_pct", num(r.noise_floor_mape_pct)}};
  json pts = json::array();
  for (std::size_t i = 0; i < r.obs.size(); ++i) {
    const Observation& o = r.obs[i];
    pts.push_back({{"output_torque_Nm", o.output_torque_Nm}, {"output_speed_rpm", o.output_speed_rpm}, {"oil_temp_C", o.oil_temp_C},
                   {"mode", mode_name(o.mode)}, {"measured_W", o.measured_W}, {"sigma_W", o.sigma_W}, {"model_W", o.model_W},
                   {"dP_pct", num(r.dP_pct[i])}, {"z", num(r.z[i])}, {"dP_after_pct", num(r.dP_after_pct[i])}, {"z_after", num(r.z_after[i])}});
  }
  j["points"] = pts;
  j["before"] = quality_json(r.before);
  json corr = json::array();
  for (const auto& c : r.correlations)
    corr.push_back({{"feature", c.feature}, {"rho", c.defined ? num(c.rho) : json(nullptr)}, {"p_value", num(c.p_value)}, {"n", c.n}});
  const SpinLoadSplit& s = r.spin_load;
  j["where_it_fails"] = {{"rank_correlations", corr},
                         {"spin_load",
                          {{"valid", s.valid},
                           {"c1_W_per_rad_s", num(s.c1_W_s)},
                           {"c1_se", num(s.c1_se)},
                           {"c2_W_per_rad2_s2", num(s.c2_W_s2)},
                           {"c2_se", num(s.c2_se)},
                           {"k", num(s.k)},
                           {"k_se", num(s.k_se)},
                           {"spin_delta_chi2", num(s.spin_delta_chi2)},
                           {"load_delta_chi2", num(s.load_delta_chi2)},
                           {"dominant", s.dominant}}},
                         {"region", region_json(r.region_before)}};
  json scr = json::array();
  for (const auto& e : r.screening) {
    const EffectInfo& info = r.effects[static_cast<std::size_t>(e.effect)];
    scr.push_back({{"rank", e.rank}, {"effect", info.id}, {"component", info.component}, {"has_signature", e.has_signature},
                   {"beta", num(e.beta)}, {"se", num(e.se)}, {"explained_share", num(e.explained_share)}, {"cv_error", num(e.cv_error)},
                   {"cv_mape_pct", num(e.cv_mape_pct)}, {"delta_bic", num(e.delta_bic)}, {"in_range", e.in_range}, {"sign_ok", e.sign_ok},
                   {"plausible", e.plausible}, {"detectable_beta", num(e.detectable_beta)}});
  }
  j["screening"] = scr;
  json steps = json::array();
  for (const auto& st : r.steps) {
    json ids = json::array(), betas = json::array();
    for (int e : st.effects) ids.push_back(id_of(r, e));
    for (double b : st.betas) betas.push_back(num(b));
    steps.push_back({{"step", st.step}, {"added", st.added >= 0 ? json(id_of(r, st.added)) : json(nullptr)}, {"effects", ids},
                     {"betas", betas}, {"fit", quality_json(st.fit)}, {"cv_error", num(st.cv_error)}, {"cv_mape_pct", num(st.cv_mape_pct)},
                     {"cv_gain", num(st.cv_gain)}, {"delta_bic", num(st.delta_bic)}});
  }
  j["selection"] = {{"steps", steps}, {"stop_reason", r.stop_reason}, {"cv_fell_every_step", r.cv_fell_every_step}};
  json rej = json::array();
  for (const auto& t : r.rejected)
    rej.push_back({{"effect", id_of(r, t.effect)}, {"cv_error", num(t.cv_error)}, {"cv_gain", num(t.cv_gain)}, {"delta_bic", num(t.delta_bic)},
                   {"plausible", t.plausible}, {"verdict", t.verdict}});
  j["rejected"] = rej;
  json ranked = json::array();
  for (std::size_t k = 0; k < r.selected.size(); ++k) {
    const SelectedEffect& e = r.selected[k];
    json conf = json::array();
    for (int c : e.confounded_with) conf.push_back(id_of(r, c));
    ranked.push_back({{"rank", k + 1}, {"effect", id_of(r, e.effect)}, {"component", r.effects[static_cast<std::size_t>(e.effect)].component},
                      {"beta", num(e.beta)}, {"se", num(e.se)}, {"beta_linear", num(e.beta_linear)}, {"ci95", {num(e.ci_low), num(e.ci_high)}},
                      {"ci95_open", {e.ci_low_open, e.ci_high_open}}, {"at_bound", e.at_bound}, {"explained_share", num(e.explained_share)},
                      {"cv_mape_before_pct", num(e.cv_mape_before_pct)}, {"cv_mape_after_pct", num(e.cv_mape_after_pct)},
                      {"delta_bic", num(e.delta_bic)}, {"inclusion_probability", num(e.inclusion_probability)}, {"confounded_with", conf},
                      {"plausible", e.plausible}});
  }
  j["ranked_effects"] = ranked;
  j["refit"] = {{"done", r.refit_done}, {"used_model", r.refit_used_model}, {"message", r.refit_message}};
  j["after"] = quality_json(r.after);
  j["after"]["cv_mape_pct"] = num(r.cv_mape_after_pct);
  json groups = json::array();
  for (const auto& g : r.confounded) {
    json members = json::array();
    for (const auto& m : g.members)
      members.push_back({{"effect", id_of(r, m.effect)}, {"beta", num(m.beta)}, {"se", num(m.se)}, {"cv_error", num(m.cv_error)},
                         {"plausible", m.plausible}, {"selected", m.selected}});
    groups.push_back({{"members", members}, {"max_abs_cos", g.max_abs_cos}, {"min_abs_cos", g.min_abs_cos},
                      {"contains_selected", g.contains_selected}, {"inclusion_probability", num(g.inclusion_probability)}, {"message", g.message}, {"separating_measurements", g.separating_measurements}});
  }
  j["confounded"] = groups;
  j["collinearity"] = {{"index", num(r.collinearity_index)}, {"verdict", r.collinearity_verdict}};
  const Unexplained& u = r.unexplained;
  json laws = json::array();
  for (const auto& l : u.laws) {
    json params = json::object();
    for (const auto& [name, v] : l.parameters) params[name] = num(v);
    laws.push_back({{"kind", l.kind}, {"label", "empirical"}, {"formula", l.formula}, {"parameters", params}, {"chi2_before", num(l.chi2_before)},
                    {"chi2_after", num(l.chi2_after)}, {"cv_error_before", num(l.cv_error_before)}, {"cv_error_after", num(l.cv_error_after)},
                    {"learnable_share", num(l.learnable_share)}});
  }
  j["unexplained"] = {{"flag", u.flag}, {"reasons", u.reasons}, {"message", u.message}, {"structured", u.structured},
                      {"best_remaining", u.best_remaining >= 0 ? json(id_of(r, u.best_remaining)) : json(nullptr)},
                      {"best_remaining_gain", num(u.best_remaining_gain)}, {"region", region_json(u.region)}, {"empirical_laws", laws}};
  j["next_measurements"] = r.next_measurements;
  json det = json::array();
  for (const auto& e : r.screening) det.push_back({{"effect", id_of(r, e.effect)}, {"detectable_beta", num(e.detectable_beta)}});
  j["smallest_detectable"] = {{"rule", fmt::format("sum (effect_i / sigma_i)^2 >= {:g}", r.options.detectable_chi2)}, {"effects", det}};
  j["diagnosis_warnings"] = r.warnings;  // "warnings" is the model's warning log (the CLI adds it)
  j["options"] = {{"folds", r.options.folds}, {"seed", r.options.seed}, {"bootstrap", r.options.bootstrap}, {"max_effects", r.options.max_effects},
                  {"min_cv_gain", r.options.min_cv_gain}, {"max_delta_bic", r.options.max_delta_bic}, {"confound_cos", r.options.confound_cos},
                  {"region_depth", r.options.region_depth}, {"nonlinear_trials", r.options.nonlinear_trials}, {"refit", r.options.refit},
                  {"profile", r.options.profile}};
  return j;
}

std::string to_text(const Report& r) {
  std::ostringstream os;
  auto quality_line = [](const FitQuality& q) {
    return fmt::format("MAPE {:.2f} %, signed mean {:+.2f} %, max |dP| {:.1f} %, reduced chi^2 {:.2f} (band <= {:.2f}{})", q.mape_pct,
                       q.signed_mean_pct, q.max_abs_dP_pct, q.chi2_red, q.chi2_band, q.inside_band ? ", inside" : "");
  };
  std::vector<std::string> temps, modes;
  for (double t : r.temperatures_C) temps.push_back(fmt::format("{:g}", t));
  for (int m : r.modes) modes.push_back(mode_name(m));
  os << "Diagnosis: which physical effect is missing\n";
  os << fmt::format("Data: {} points in {} operating cells ({} folds by cell), oil {} degC, {}; noise-floor MAPE {:.2f} %\n", r.n_points,
                    r.n_cells, r.folds_used, fmt::join(temps, "/"), fmt::join(modes, "+"), r.noise_floor_mape_pct);
  os << "\nBefore: " << quality_line(r.before) << "\n";
  os << "Where it fails:\n  rank correlation of z with:";
  for (const auto& c : r.correlations)
    if (c.defined) os << fmt::format("  {} {:+.2f} (p {:.2g})", c.feature, c.rho, c.p_value);
  os << "\n";
  if (r.spin_load.valid) {
    const SpinLoadSplit& s = r.spin_load;
    os << fmt::format("  spin/load split of P_meas - P_model: c1 = {:.4g} +- {:.2g} W/(rad/s), c2 = {:.4g} +- {:.2g} W/(rad/s)^2, k = {:.4g} "
                      "+- {:.2g}; chi^2 rise without spin {:.1f}, without load {:.1f}: {}\n",
                      s.c1_W_s, s.c1_se, s.c2_W_s2, s.c2_se, s.k, s.k_se, s.spin_delta_chi2, s.load_delta_chi2,
                      s.dominant == "neither" ? "neither part is significant" : "the " + s.dominant + " part dominates");
  }
  if (r.region_before.found)
    os << fmt::format("  region: {} ({} points): mean dP {:+.1f} %, |sum z|/sqrt(n) = {:.1f} (permutation p {:.3f})\n", r.region_before.description,
                      r.region_before.points.size(), r.region_before.mean_dP_pct, r.region_before.score, r.region_before.p_value);

  os << "\nScreening, one effect at a time (ranked by cross-validated weighted error per point; nominal "
     << fmt::format("{:.3f}", r.steps.front().cv_error) << "):\n";
  os << fmt::format("  {:>4}  {:<24} {:>20}  {:>9}  {:>8}  {:>8}  {:>9}  {:>9}  {:>14}\n", "rank", "effect", "beta +- SE", "explained", "CV err",
                    "CV-MAPE", "dBIC", "plausible", "detectable |b|");
  for (const auto& e : r.screening) {
    const EffectInfo& info = r.effects[static_cast<std::size_t>(e.effect)];
    if (!e.has_signature) {
      os << fmt::format("  {:>4}  {:<24} no signature on these points\n", "-", info.id);
      continue;
    }
    os << fmt::format("  {:>4}  {:<24} {:>20}  {:>8.1f}%  {:>8.3f}  {:>7.2f}%  {:>9.1f}  {:>9}  {:>14.3g}\n", e.rank, info.id,
                      fmt::format("{:.4g} +- {:.2g}", e.beta, e.se), 100.0 * e.explained_share, e.cv_error, e.cv_mape_pct, e.delta_bic,
                      e.plausible ? "yes" : (e.sign_ok ? "range" : "sign"), e.detectable_beta);
  }

  os << "\nThe error falling (forward selection, validated out of sample):\n";
  for (const auto& st : r.steps)
    os << fmt::format("  step {}: {:<26} MAPE {:6.2f} %  CV-MAPE {:6.2f} %  reduced chi^2 {:7.2f}  CV error {:7.3f}{}\n", st.step,
                      st.added < 0 ? "nominal model" : "+ " + id_of(r, st.added), st.fit.mape_pct, st.cv_mape_pct, st.fit.chi2_red, st.cv_error,
                      st.step > 0 ? fmt::format("  (gain {:.0f} %, dBIC {:+.1f})", 100.0 * st.cv_gain, st.delta_bic) : "");
  os << "  stopped: " << r.stop_reason << "\n";

  os << "\nRanked effects:\n";
  if (r.selected.empty()) os << "  none accepted\n";
  for (std::size_t k = 0; k < r.selected.size(); ++k) {
    const SelectedEffect& e = r.selected[k];
    std::vector<std::string> conf;
    for (int c : e.confounded_with) conf.push_back(id_of(r, c));
    os << fmt::format("  {}. {} ({}): beta = {:.4g} +- {:.2g}, 95 % CI [{}{:.4g}, {:.4g}{}], explained {:.1f} %, CV-MAPE {:.2f} -> {:.2f} %, "
                      "dBIC {:+.1f}, inclusion {}, confounded with {}, plausible {}{}\n",
                      k + 1, id_of(r, e.effect), r.effects[static_cast<std::size_t>(e.effect)].component, e.beta, e.se, e.ci_low_open ? "(bound) " : "",
                      e.ci_low, e.ci_high, e.ci_high_open ? " (bound)" : "", 100.0 * e.explained_share, e.cv_mape_before_pct, e.cv_mape_after_pct,
                      e.delta_bic, pct_or_dash(e.inclusion_probability), conf.empty() ? "-" : fmt::format("{}", fmt::join(conf, ", ")),
                      e.plausible ? "yes" : "NO", e.at_bound ? " (at its bound)" : "");
  }
  if (!r.rejected.empty()) {
    os << "Next rejected candidates:\n";
    for (const auto& t : r.rejected)
      os << fmt::format("  {:<24} CV error {:.3f} (gain {:+.1f} %), dBIC {:+.1f}: {}\n", id_of(r, t.effect), t.cv_error, 100.0 * t.cv_gain,
                        t.delta_bic, t.verdict);
  }
  os << "\nAfter" << (r.refit_done ? " (bounded refit" + std::string(r.refit_used_model ? " with the model" : ", linear") + ")" : "") << ": "
     << quality_line(r.after) << fmt::format("; CV-MAPE {:.2f} %\n", r.cv_mape_after_pct);

  os << "\nConfounding:\n";
  if (r.confounded.empty()) os << "  no pair of candidates above |cos| " << r.options.confound_cos << "\n";
  for (const auto& g : r.confounded) {
    os << "  " << g.message;
    if (std::isfinite(g.inclusion_probability)) os << fmt::format(" (one of them selected in {:.0f} % of the resamples)", 100.0 * g.inclusion_probability);
    os << "\n";
    for (const auto& m : g.members)
      os << fmt::format("    {:<24} beta {:.4g} +- {:.2g}, CV error {:.3f}, plausible {}{}\n", id_of(r, m.effect), m.beta, m.se, m.cv_error,
                        m.plausible ? "yes" : "no", m.selected ? " (selected)" : "");
    for (const auto& s : g.separating_measurements) os << "    separates them: " << s << "\n";
  }
  os << fmt::format("  collinearity index of the selected set: {:.2f} ({})\n", r.collinearity_index, r.collinearity_verdict);

  const Unexplained& u = r.unexplained;
  os << "\nUnexplained: " << (u.flag ? "yes" : "no") << "\n";
  if (u.flag) {
    os << "  " << u.message << "\n";
    for (const auto& why : u.reasons) os << "  - " << why << "\n";
    for (const auto& l : u.laws)
      os << fmt::format("  {} (learnable: CV error {:.3f} -> {:.3f}, {:.0f} %)\n", l.formula, l.cv_error_before, l.cv_error_after,
                        100.0 * l.learnable_share);
  }
  if (!r.next_measurements.empty()) {
    os << "\nRecommended next measurement:\n";
    for (const auto& m : r.next_measurements) os << "  - " << m << "\n";
  }
  os << fmt::format("\nSmallest detectable effect (sum (effect_i / sigma_i)^2 >= {:g}):", r.options.detectable_chi2);
  for (const auto& e : r.screening)
    if (e.has_signature) os << fmt::format(" {} |beta| >= {:.3g};", id_of(r, e.effect), e.detectable_beta);
  os << "\n";
  if (!r.warnings.empty()) {
    os << "\nWarnings:\n";
    for (const auto& w : r.warnings) os << "  - " << w << "\n";
  }
  return os.str();
}

}  // namespace edrive::diagnose
