#include "models/diagnose/unexplained_residual.h"

#include <cmath>

#include <fmt/format.h>

namespace edrive::diagnose {

namespace {

void add_reasons(Unexplained& u, const SelectionContext& ctx, const RefitOutcome& refit, std::size_t k) {
  const Options& o = ctx.options;
  if (!refit.after.inside_band)
    u.reasons.push_back(fmt::format("reduced chi^2 {:.2f} stays above its band ({:.2f}) after the selection{}", refit.after.chi2_red,
                                    refit.after.chi2_band, static_cast<int>(k) >= o.max_effects && k > 0 ? " (the maximum number of effects was reached)" : ""));
  if (u.structured && u.best_remaining_gain < o.min_cv_gain)
    u.reasons.push_back(fmt::format("the best remaining candidate{} gains {:.1f} % (< {:.0f} %) while the residual is still structured: "
                                    "|sum z|/sqrt(n) = {:.1f} in {} (permutation p = {:.3f})",
                                    u.best_remaining >= 0 ? fmt::format(" ({})", ctx.effect(u.best_remaining).id) : "",
                                    100.0 * u.best_remaining_gain, 100.0 * o.min_cv_gain, u.region.score, u.region.description, u.region.p_value));
}

}  // namespace

Unexplained find_unexplained(const SelectionContext& ctx, const SelectionOutcome& selection, const RefitOutcome& refit) {
  const Options& o = ctx.options;
  Unexplained u;
  u.region = find_region(ctx.region_x, refit.z_after, refit.dP_after_pct, ctx.region);
  u.structured = u.region.found && u.region.score > o.structured_score && (o.region_permutations == 0 || u.region.p_value < o.region_alpha);
  const std::vector<CandidateTrial>& remaining = selection.selection.final_trials;
  if (!remaining.empty() && std::isfinite(remaining.front().cv_error)) {
    u.best_remaining = remaining.front().effect;
    u.best_remaining_gain = remaining.front().cv_gain;
  }
  add_reasons(u, ctx, refit, selection.selected().size());
  u.flag = !u.reasons.empty();
  if (!u.flag) return u;
  u.laws = fit_empirical_laws(u.region, ctx.region_x, ctx.y - refit.pred_W, ctx.sigma, ctx.fold_of_point(), ctx.fold_count());
  u.message = fmt::format("no catalogued effect explains the remaining deviation; it concentrates in {} (mean dP {:+.1f} %, {} points)",
                          u.region.description, u.region.mean_dP_pct, u.region.points.size());
  return u;
}

}  // namespace edrive::diagnose
