#include "models/diagnose/fit_quality.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace edrive::diagnose {

double chi2_band(int dof) { return dof > 0 ? 1.0 + 2.33 * std::sqrt(2.0 / dof) : std::numeric_limits<double>::infinity(); }

FitQuality fit_quality(const Eigen::VectorXd& measured_W, const Eigen::VectorXd& pred_W, const Eigen::VectorXd& sigma_W, int p) {
  FitQuality q;
  q.n = static_cast<int>(measured_W.size());
  q.p = p;
  double sum_abs = 0.0, sum = 0.0;
  for (Eigen::Index i = 0; i < measured_W.size(); ++i) {
    const double r = (measured_W(i) - pred_W(i)) / sigma_W(i);
    q.chi2 += r * r;
    const double dP = (1.0 - pred_W(i) / measured_W(i)) * 100.0;
    sum_abs += std::abs(dP);
    sum += dP;
    q.max_abs_dP_pct = std::max(q.max_abs_dP_pct, std::abs(dP));
  }
  const int dof = q.n - p;
  q.chi2_red = dof > 0 ? q.chi2 / dof : std::numeric_limits<double>::infinity();
  q.chi2_band = chi2_band(dof);
  q.inside_band = q.chi2_red <= q.chi2_band;
  q.mape_pct = sum_abs / q.n;
  q.signed_mean_pct = sum / q.n;
  return q;
}

std::vector<double> deviation_pct(const Eigen::VectorXd& measured_W, const Eigen::VectorXd& pred_W) {
  std::vector<double> dP;
  for (Eigen::Index i = 0; i < measured_W.size(); ++i) dP.push_back((1.0 - pred_W(i) / measured_W(i)) * 100.0);
  return dP;
}

}  // namespace edrive::diagnose
