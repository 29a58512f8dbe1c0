#include "models/diagnose/spin_load_split.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "models/diagnose/weighted_fit.h"

namespace edrive::diagnose {

namespace {

constexpr double kChi2_1_99 = 6.635;  // chi^2 quantiles 0.99 for 1 and 2 degrees of freedom
constexpr double kChi2_2_99 = 9.210;

}  // namespace

SpinLoadSplit spin_load_split(const std::vector<Observation>& obs, const Eigen::VectorXd& sigma_W, const Eigen::VectorXd& z) {
  SpinLoadSplit s;
  const Eigen::Index n = z.size();
  Eigen::MatrixXd X(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Observation& o = obs[static_cast<std::size_t>(i)];
    const double w = o.output_speed_rpm * std::numbers::pi / 30.0;
    X(i, 0) = w / sigma_W(i);
    X(i, 1) = w * w / sigma_W(i);
    X(i, 2) = std::abs(o.output_power_W) / sigma_W(i);
  }
  const Eigen::MatrixXd G = X.transpose() * X;
  const Eigen::VectorXd h = X.transpose() * z;
  const double bb = z.squaredNorm();
  const SubsetFit all = fit_subset(G, h, bb, {0, 1, 2});
  if (!all.ok || n <= 3) return s;
  const SubsetFit no_spin = fit_subset(G, h, bb, {2}), no_load = fit_subset(G, h, bb, {0, 1});
  if (!no_spin.ok || !no_load.ok) return s;
  s.valid = true;
  const double infl = std::max(1.0, std::sqrt(all.chi2 / static_cast<double>(n - 3)));
  s.c1_W_s = all.beta(0);
  s.c2_W_s2 = all.beta(1);
  s.k = all.beta(2);
  s.c1_se = std::sqrt(all.covariance(0, 0)) * infl;
  s.c2_se = std::sqrt(all.covariance(1, 1)) * infl;
  s.k_se = std::sqrt(all.covariance(2, 2)) * infl;
  s.spin_delta_chi2 = no_spin.chi2 - all.chi2;
  s.load_delta_chi2 = no_load.chi2 - all.chi2;
  if (s.spin_delta_chi2 < kChi2_2_99 && s.load_delta_chi2 < kChi2_1_99)
    s.dominant = "neither";
  else
    s.dominant = s.load_delta_chi2 > s.spin_delta_chi2 ? "load" : "spin";
  return s;
}

}  // namespace edrive::diagnose
