// to_text of the diagnosis report (docs/diagnosis.md "The report"), one function per section of the terminal
// report, in the order of the method: data, where it fails, screening, the error falling, ranked effects,
// after, confounding, unexplained, next measurements, smallest detectable, warnings.
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "models/diagnose/effect_selection.h"
#include "models/diagnose/report_names.h"

namespace edrive::diagnose {

namespace {

std::string pct_or_dash(double v) { return std::isfinite(v) ? fmt::format("{:.0f} %", 100.0 * v) : "-"; }

std::string quality_line(const FitQuality& q) {
  return fmt::format("MAPE {:.2f} %, signed mean {:+.2f} %, max |dP| {:.1f} %, reduced chi^2 {:.2f} (band <= {:.2f}{})", q.mape_pct,
                     q.signed_mean_pct, q.max_abs_dP_pct, q.chi2_red, q.chi2_band, q.inside_band ? ", inside" : "");
}

void write_data(std::ostream& os, const Report& r) {
  std::vector<std::string> temps, modes;
  for (double t : r.temperatures_C) temps.push_back(fmt::format("{:g}", t));
  for (int m : r.modes) modes.push_back(mode_name(m));
  os << "Diagnosis: which physical effect is missing\n";
  os << fmt::format("Data: {} points in {} operating cells ({} folds by cell), oil {} degC, {}; noise-floor MAPE {:.2f} %\n", r.n_points,
                    r.n_cells, r.folds_used, fmt::join(temps, "/"), fmt::join(modes, "+"), r.noise_floor_mape_pct);
}

void write_where_it_fails(std::ostream& os, const Report& r) {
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
}

void write_screening(std::ostream& os, const Report& r) {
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
}

void write_error_falling(std::ostream& os, const Report& r) {
  os << "\nThe error falling (forward selection, validated out of sample):\n";
  for (const auto& st : r.steps)
    os << fmt::format("  step {}: {:<26} MAPE {:6.2f} %  CV-MAPE {:6.2f} %  reduced chi^2 {:7.2f}  CV error {:7.3f}{}\n", st.step,
                      st.added < 0 ? "nominal model" : "+ " + id_of(r, st.added), st.fit.mape_pct, st.cv_mape_pct, st.fit.chi2_red, st.cv_error,
                      st.step > 0 ? fmt::format("  (gain {:.0f} %, dBIC {:+.1f})", 100.0 * st.cv_gain, st.delta_bic) : "");
  os << "  stopped: " << r.stop_reason << "\n";
}

void write_ranked_effects(std::ostream& os, const Report& r) {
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
  if (r.rejected.empty()) return;
  os << "Next rejected candidates:\n";
  for (const auto& t : r.rejected)
    os << fmt::format("  {:<24} CV error {:.3f} (gain {:+.1f} %), dBIC {:+.1f}: {}\n", id_of(r, t.effect), t.cv_error, 100.0 * t.cv_gain,
                      t.delta_bic, t.verdict);
}

void write_after(std::ostream& os, const Report& r) {
  os << "\nAfter" << (r.refit_done ? " (bounded refit" + std::string(r.refit_used_model ? " with the model" : ", linear") + ")" : "") << ": "
     << quality_line(r.after) << fmt::format("; CV-MAPE {:.2f} %\n", r.cv_mape_after_pct);
}

void write_confounding(std::ostream& os, const Report& r) {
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
}

void write_unexplained_and_next(std::ostream& os, const Report& r) {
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
}

void write_detectable_and_warnings(std::ostream& os, const Report& r) {
  os << fmt::format("\nSmallest detectable effect (sum (effect_i / sigma_i)^2 >= {:g}):", r.options.detectable_chi2);
  for (const auto& e : r.screening)
    if (e.has_signature) os << fmt::format(" {} |beta| >= {:.3g};", id_of(r, e.effect), e.detectable_beta);
  os << "\n";
  if (r.warnings.empty()) return;
  os << "\nWarnings:\n";
  for (const auto& w : r.warnings) os << "  - " << w << "\n";
}

}  // namespace

std::string to_text(const Report& r) {
  std::ostringstream os;
  write_data(os, r);
  write_where_it_fails(os, r);
  write_screening(os, r);
  write_error_falling(os, r);
  write_ranked_effects(os, r);
  write_after(os, r);
  write_confounding(os, r);
  write_unexplained_and_next(os, r);
  write_detectable_and_warnings(os, r);
  return os.str();
}

}  // namespace edrive::diagnose
