#include "models/diagnose/linearisation.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace edrive::diagnose {

std::vector<double> absolute_betas(const Linearisation& lin, const std::vector<int>& Q, const Eigen::VectorXd& delta) {
  std::vector<double> b(Q.size());
  for (std::size_t c = 0; c < Q.size(); ++c) {
    const auto it = std::find(lin.sel.begin(), lin.sel.end(), Q[c]);
    b[c] = delta(static_cast<Eigen::Index>(c)) + (it == lin.sel.end() ? 0.0 : lin.offset[static_cast<std::size_t>(it - lin.sel.begin())]);
  }
  return b;
}

double cv_mape_pct(const Linearisation& lin, const std::vector<int>& cols, const Eigen::VectorXd& measured_W,
                   const std::vector<int>& fold_of_point) {
  const std::vector<Eigen::VectorXd> deltas = fold_betas(*lin.g, cols);
  if (deltas.empty()) return std::numeric_limits<double>::quiet_NaN();
  const Eigen::Index n = measured_W.size();
  double sum = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto f = static_cast<std::size_t>(fold_of_point[static_cast<std::size_t>(i)]);
    const Eigen::VectorXd& d = deltas.size() == 1 ? deltas[0] : deltas[f];
    double pred = lin.base_W(i);
    for (std::size_t c = 0; c < cols.size(); ++c) pred += (*lin.J_W)(i, cols[c]) * d(static_cast<Eigen::Index>(c));
    sum += std::abs((1.0 - pred / measured_W(i)) * 100.0);
  }
  return sum / static_cast<double>(n);
}

bool linear_fit_state(const Eigen::VectorXd& base_W, std::shared_ptr<const FoldGrams> g, std::shared_ptr<const Eigen::MatrixXd> S_W,
                      const std::vector<int>& set, Linearisation& out) {
  const SubsetFit fit = fit_subset(*g, set);
  if (!fit.ok) return false;
  out.sel = set;
  out.beta.assign(fit.beta.data(), fit.beta.data() + fit.beta.size());
  out.offset.assign(set.size(), 0.0);
  out.chi2 = fit.chi2;
  out.cv = cv_error(*g, set);
  out.base_W = base_W;
  out.pred_W = base_W;
  for (std::size_t c = 0; c < set.size(); ++c) out.pred_W += S_W->col(set[c]) * out.beta[c];
  out.g = std::move(g);
  out.J_W = std::move(S_W);
  return true;
}

}  // namespace edrive::diagnose
