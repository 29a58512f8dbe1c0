#include "models/diagnose/selection_screen.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace edrive::diagnose {

namespace {

EffectScreen no_signature(int j) {
  EffectScreen s;
  s.effect = j;
  s.has_signature = false;
  s.beta = s.se = s.cv_error = s.cv_mape_pct = s.delta_bic = std::numeric_limits<double>::quiet_NaN();
  s.detectable_beta = std::numeric_limits<double>::infinity();
  return s;
}

EffectScreen screen_one(const SelectionContext& ctx, int j) {
  EffectScreen s;
  s.effect = j;
  s.has_signature = true;
  const EffectInfo& e = ctx.effect(j);
  const double chi2_0 = ctx.grams->bb;
  const std::vector<int> Q{j};
  const SubsetFit fit = fit_subset(*ctx.grams, Q);
  s.beta = fit.beta(0);
  s.chi2 = fit.chi2;
  s.se = std::sqrt(fit.covariance(0, 0)) * std::max(1.0, std::sqrt(fit.chi2 / static_cast<double>(ctx.n - 1)));
  s.explained_share = chi2_0 > 0.0 ? 1.0 - fit.chi2 / chi2_0 : 0.0;
  s.cv_error = cv_error(*ctx.grams, Q);
  s.cv_mape_pct = cv_mape_pct(ctx.nominal, Q, ctx.y, ctx.fold_of_point());
  s.delta_bic = fit.chi2 - chi2_0 + ctx.lnN;
  s.in_range = in_plausible_range(e, s.beta);
  s.sign_ok = sign_as_expected(e, s.beta);
  s.plausible = s.in_range && s.sign_ok;
  s.detectable_beta = std::sqrt(ctx.options.detectable_chi2 / ctx.A.col(j).squaredNorm());
  return s;
}

}  // namespace

std::vector<EffectScreen> screen_effects(const SelectionContext& ctx) {
  std::vector<EffectScreen> screening;
  for (Eigen::Index j = 0; j < ctx.m; ++j) {
    const int e = static_cast<int>(j);
    screening.push_back(ctx.usable[static_cast<std::size_t>(j)] ? screen_one(ctx, e) : no_signature(e));
  }
  std::stable_sort(screening.begin(), screening.end(), [](const EffectScreen& a, const EffectScreen& b) {
    if (a.has_signature != b.has_signature) return a.has_signature;
    return a.has_signature && a.cv_error < b.cv_error;
  });
  for (std::size_t r = 0; r < screening.size(); ++r) screening[r].rank = screening[r].has_signature ? static_cast<int>(r) + 1 : 0;
  return screening;
}

}  // namespace edrive::diagnose
