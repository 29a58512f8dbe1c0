#include "models/diagnose/gauss_newton_stepwise.h"

#include <cmath>
#include <memory>
#include <numeric>

namespace edrive::diagnose {

namespace {

RefitResult quick_refit(const RefitModel& model, const std::vector<int>& set, const std::vector<double>& start) {
  RefitOptions quick;
  quick.profile = false;
  return bounded_refit(model.problem(set, start), quick);
}

}  // namespace

bool relinearise_at_refit(const SelectionContext& ctx, const RefitModel& model, const std::vector<int>& set, const std::vector<double>& start,
                          Linearisation& out) {
  const RefitResult rr = quick_refit(model, set, start);
  if (!rr.ok) return false;
  std::vector<int> all(static_cast<std::size_t>(ctx.m));
  std::iota(all.begin(), all.end(), 0);
  std::vector<double> b_all(all.size(), 0.0), v;
  for (std::size_t c = 0; c < set.size(); ++c) b_all[static_cast<std::size_t>(set[c])] = rr.beta[c];
  auto J = std::make_shared<Eigen::MatrixXd>();
  if (!model.evaluate(all, b_all, v, J.get())) return false;
  out.sel = set;
  out.beta = out.offset = rr.beta;
  out.J_W = J;
  out.pred_W = out.base_W = Eigen::Map<const Eigen::VectorXd>(v.data(), ctx.n);
  const Eigen::VectorXd z = (ctx.y - out.pred_W).cwiseQuotient(ctx.sigma);
  out.g = std::make_shared<const FoldGrams>(fold_grams(ctx.weighted(*J), z, ctx.fold_of_point(), ctx.fold_count()));
  out.chi2 = z.squaredNorm();
  out.cv = cv_error(*out.g, set);
  return true;
}

bool trial_on_refit(const SelectionContext& ctx, const RefitModel& model, const std::vector<int>& Q, CandidateTrial& t) {
  const RefitResult rr = quick_refit(model, Q, t.betas);
  if (!rr.ok) return false;
  const Eigen::VectorXd z = (ctx.y - rr.model_W).cwiseQuotient(ctx.sigma);
  const FoldGrams gq = fold_grams(ctx.weighted(rr.jacobian_W), z, ctx.fold_of_point(), ctx.fold_count());
  std::vector<int> cols(Q.size());
  std::iota(cols.begin(), cols.end(), 0);
  t.betas = rr.beta;
  t.chi2 = rr.chi2;
  t.cv_error = cv_error(gq, cols);  // the model linearised at the refit betas, refit per fold
  return std::isfinite(t.cv_error);
}

}  // namespace edrive::diagnose
