#include "models/diagnose/bootstrap_inclusion.h"

#include <algorithm>
#include <limits>
#include <memory>

#include "models/diagnose/forward_selection.h"
#include "models/diagnose/seeded_random.h"

namespace edrive::diagnose {

namespace {

// The weighted residual of the final linearisation's beta = 0 point.
Eigen::VectorXd residual_at_zero(const SelectionContext& ctx, const Linearisation& fin, const Eigen::MatrixXd& A_b) {
  Eigen::VectorXd z_b = (ctx.y - fin.base_W).cwiseQuotient(ctx.sigma);
  for (std::size_t c = 0; c < fin.sel.size(); ++c) z_b += A_b.col(fin.sel[c]) * fin.offset[c];
  return z_b;
}

// The set one resample (multiplicity `counts` per point) selects.
std::vector<int> resample_selection(const SelectionContext& ctx, const Linearisation& fin, const Eigen::MatrixXd& A_b, const Eigen::VectorXd& z_b,
                                    const std::vector<double>& counts) {
  const auto gb = std::make_shared<const FoldGrams>(fold_grams(A_b, z_b, ctx.fold_of_point(), ctx.fold_count(), counts));
  const auto relinearise = [&](const std::vector<int>& set, const std::vector<double>&, Linearisation& out) {
    return linear_fit_state(ctx.model, gb, fin.J_W, set, out);
  };
  Linearisation nb;
  linear_fit_state(ctx.model, gb, fin.J_W, {}, nb);
  return forward_select(std::move(nb), relinearise, ctx.effects, ctx.usable, ctx.options, false).selected();
}

}  // namespace

double BootstrapInclusion::of_any(const std::vector<int>& members) const {
  if (selected_sets.empty()) return std::numeric_limits<double>::quiet_NaN();
  int any = 0;
  for (const auto& set : selected_sets)
    any += std::any_of(set.begin(), set.end(), [&](int e) { return std::find(members.begin(), members.end(), e) != members.end(); }) ? 1 : 0;
  return any / static_cast<double>(selected_sets.size());
}

BootstrapInclusion bootstrap_inclusion(const SelectionContext& ctx, const Linearisation& fin) {
  const int resamples = ctx.options.bootstrap;
  BootstrapInclusion b;
  b.per_effect.assign(static_cast<std::size_t>(ctx.m), std::numeric_limits<double>::quiet_NaN());
  if (resamples <= 0) return b;
  const Eigen::MatrixXd A_b = ctx.weighted(*fin.J_W);
  const Eigen::VectorXd z_b = residual_at_zero(ctx, fin, A_b);
  std::vector<int> included(static_cast<std::size_t>(ctx.m), 0);
  b.selected_sets.reserve(static_cast<std::size_t>(resamples));
  std::mt19937_64 rng = seeded_stream(ctx.options.seed, 2);
  std::vector<double> counts(static_cast<std::size_t>(ctx.n));
  for (int r = 0; r < resamples; ++r) {
    std::fill(counts.begin(), counts.end(), 0.0);
    for (Eigen::Index i = 0; i < ctx.n; ++i) counts[draw_index(rng, static_cast<std::size_t>(ctx.n))] += 1.0;
    b.selected_sets.push_back(resample_selection(ctx, fin, A_b, z_b, counts));
    for (int j : b.selected_sets.back()) ++included[static_cast<std::size_t>(j)];
  }
  for (std::size_t j = 0; j < included.size(); ++j) b.per_effect[j] = included[j] / static_cast<double>(resamples);
  return b;
}

}  // namespace edrive::diagnose
