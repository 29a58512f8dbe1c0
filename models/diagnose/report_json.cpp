// to_json of the diagnosis report (docs/diagnosis.md "The report"), one function per section; non-finite
// numbers become null.
#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "models/diagnose/effect_selection.h"
#include "models/diagnose/report_names.h"

namespace edrive::diagnose {

namespace {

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

json data_json(const Report& r) {
  json temps = json::array(), modes = json::array();
  for (double t : r.temperatures_C) temps.push_back(t);
  for (int m : r.modes) modes.push_back(mode_name(m));
  return {{"n_points", r.n_points}, {"n_cells", r.n_cells}, {"folds", r.folds_used}, {"oil_temperatures_C", temps}, {"modes", modes},
          {"noise_floor_mape_pct", num(r.noise_floor_mape_pct)}};
}

json points_json(const Report& r) {
  json pts = json::array();
  for (std::size_t i = 0; i < r.obs.size(); ++i) {
    const Observation& o = r.obs[i];
    pts.push_back({{"output_torque_Nm", o.output_torque_Nm}, {"output_speed_rpm", o.output_speed_rpm}, {"oil_temp_C", o.oil_temp_C},
                   {"mode", mode_name(o.mode)}, {"measured_W", o.measured_W}, {"sigma_W", o.sigma_W}, {"model_W", o.model_W},
                   {"dP_pct", num(r.dP_pct[i])}, {"z", num(r.z[i])}, {"dP_after_pct", num(r.dP_after_pct[i])}, {"z_after", num(r.z_after[i])}});
  }
  return pts;
}

json where_it_fails_json(const Report& r) {
  json corr = json::array();
  for (const auto& c : r.correlations)
    corr.push_back({{"feature", c.feature}, {"rho", c.defined ? num(c.rho) : json(nullptr)}, {"p_value", num(c.p_value)}, {"n", c.n}});
  const SpinLoadSplit& s = r.spin_load;
  return {{"rank_correlations", corr},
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
}

json screening_json(const Report& r) {
  json scr = json::array();
  for (const auto& e : r.screening) {
    const EffectInfo& info = r.effects[static_cast<std::size_t>(e.effect)];
    scr.push_back({{"rank", e.rank}, {"effect", info.id}, {"component", info.component}, {"has_signature", e.has_signature},
                   {"beta", num(e.beta)}, {"se", num(e.se)}, {"explained_share", num(e.explained_share)}, {"cv_error", num(e.cv_error)},
                   {"cv_mape_pct", num(e.cv_mape_pct)}, {"delta_bic", num(e.delta_bic)}, {"in_range", e.in_range}, {"sign_ok", e.sign_ok},
                   {"plausible", e.plausible}, {"detectable_beta", num(e.detectable_beta)}});
  }
  return scr;
}

json selection_json(const Report& r) {
  json steps = json::array();
  for (const auto& st : r.steps) {
    json ids = json::array(), betas = json::array();
    for (int e : st.effects) ids.push_back(id_of(r, e));
    for (double b : st.betas) betas.push_back(num(b));
    steps.push_back({{"step", st.step}, {"added", st.added >= 0 ? json(id_of(r, st.added)) : json(nullptr)}, {"effects", ids},
                     {"betas", betas}, {"fit", quality_json(st.fit)}, {"cv_error", num(st.cv_error)}, {"cv_mape_pct", num(st.cv_mape_pct)},
                     {"cv_gain", num(st.cv_gain)}, {"delta_bic", num(st.delta_bic)}});
  }
  return {{"steps", steps}, {"stop_reason", r.stop_reason}, {"cv_fell_every_step", r.cv_fell_every_step}};
}

json rejected_json(const Report& r) {
  json rej = json::array();
  for (const auto& t : r.rejected)
    rej.push_back({{"effect", id_of(r, t.effect)}, {"cv_error", num(t.cv_error)}, {"cv_gain", num(t.cv_gain)}, {"delta_bic", num(t.delta_bic)},
                   {"plausible", t.plausible}, {"verdict", t.verdict}});
  return rej;
}

json ranked_effects_json(const Report& r) {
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
  return ranked;
}

json confounded_json(const Report& r) {
  json groups = json::array();
  for (const auto& g : r.confounded) {
    json members = json::array();
    for (const auto& m : g.members)
      members.push_back({{"effect", id_of(r, m.effect)}, {"beta", num(m.beta)}, {"se", num(m.se)}, {"cv_error", num(m.cv_error)},
                         {"plausible", m.plausible}, {"selected", m.selected}});
    groups.push_back({{"members", members}, {"max_abs_cos", g.max_abs_cos}, {"min_abs_cos", g.min_abs_cos},
                      {"contains_selected", g.contains_selected}, {"inclusion_probability", num(g.inclusion_probability)}, {"message", g.message}, {"separating_measurements", g.separating_measurements}});
  }
  return groups;
}

json unexplained_json(const Report& r) {
  const Unexplained& u = r.unexplained;
  json laws = json::array();
  for (const auto& l : u.laws) {
    json params = json::object();
    for (const auto& [name, v] : l.parameters) params[name] = num(v);
    laws.push_back({{"kind", l.kind}, {"label", "empirical"}, {"formula", l.formula}, {"parameters", params}, {"chi2_before", num(l.chi2_before)},
                    {"chi2_after", num(l.chi2_after)}, {"cv_error_before", num(l.cv_error_before)}, {"cv_error_after", num(l.cv_error_after)},
                    {"learnable_share", num(l.learnable_share)}});
  }
  return {{"flag", u.flag}, {"reasons", u.reasons}, {"message", u.message}, {"structured", u.structured},
          {"best_remaining", u.best_remaining >= 0 ? json(id_of(r, u.best_remaining)) : json(nullptr)},
          {"best_remaining_gain", num(u.best_remaining_gain)}, {"region", region_json(u.region)}, {"empirical_laws", laws}};
}

json smallest_detectable_json(const Report& r) {
  json det = json::array();
  for (const auto& e : r.screening) det.push_back({{"effect", id_of(r, e.effect)}, {"detectable_beta", num(e.detectable_beta)}});
  return {{"rule", fmt::format("sum (effect_i / sigma_i)^2 >= {:g}", r.options.detectable_chi2)}, {"effects", det}};
}

json options_json(const Options& o) {
  return {{"folds", o.folds}, {"seed", o.seed}, {"bootstrap", o.bootstrap}, {"max_effects", o.max_effects},
          {"min_cv_gain", o.min_cv_gain}, {"max_delta_bic", o.max_delta_bic}, {"confound_cos", o.confound_cos},
          {"region_depth", o.region_depth}, {"nonlinear_trials", o.nonlinear_trials}, {"refit", o.refit},
          {"profile", o.profile}};
}

}  // namespace

nlohmann::json to_json(const Report& r) {
  json j;
  j["data"] = data_json(r);
  j["points"] = points_json(r);
  j["before"] = quality_json(r.before);
  j["where_it_fails"] = where_it_fails_json(r);
  j["screening"] = screening_json(r);
  j["selection"] = selection_json(r);
  j["rejected"] = rejected_json(r);
  j["ranked_effects"] = ranked_effects_json(r);
  j["refit"] = {{"done", r.refit_done}, {"used_model", r.refit_used_model}, {"message", r.refit_message}};
  j["after"] = quality_json(r.after);
  j["after"]["cv_mape_pct"] = num(r.cv_mape_after_pct);
  j["confounded"] = confounded_json(r);
  j["collinearity"] = {{"index", num(r.collinearity_index)}, {"verdict", r.collinearity_verdict}};
  j["unexplained"] = unexplained_json(r);
  j["next_measurements"] = r.next_measurements;
  j["smallest_detectable"] = smallest_detectable_json(r);
  j["diagnosis_warnings"] = r.warnings;  // "warnings" is the model's warning log (the CLI adds it)
  j["options"] = options_json(r.options);
  return j;
}

}  // namespace edrive::diagnose
