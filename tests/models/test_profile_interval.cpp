// Profile-likelihood interval ends of a nonlinear refit (models/diagnose/profile_interval.h): located to the
// documented 1e-4 SE, checked by re-minimising chi^2 with the beta held at each reported end.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "models/diagnose/bounded_refit.h"

namespace edrive::diagnose {
namespace {

// P = b0 exp(b1 x) on 30 points with 30 % noise: wide enough intervals for asymmetric profiles.
RefitProblem exponential_problem() {
  const int n = 30;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> N01(0.0, 1.0);
  auto x = std::make_shared<Eigen::VectorXd>(n);
  RefitProblem p;
  p.measured_W.resize(n);
  p.sigma_W.resize(n);
  for (int i = 0; i < n; ++i) {
    (*x)(i) = 2.0 * i / (n - 1.0);
    const double truth = 10.0 * std::exp(0.8 * (*x)(i));
    p.sigma_W(i) = 0.3 * truth;
    p.measured_W(i) = truth + p.sigma_W(i) * N01(rng);
  }
  p.lower = {0.0, -5.0};
  p.upper = {100.0, 5.0};
  p.start = {5.0, 0.0};
  p.model = [x](const std::vector<double>& b, Eigen::VectorXd& m, Eigen::MatrixXd* J) {
    const Eigen::ArrayXd e = (b[1] * x->array()).exp();
    m = b[0] * e.matrix();
    if (J != nullptr) {
      J->resize(x->size(), 2);
      J->col(0) = e.matrix();
      J->col(1) = (b[0] * x->array() * e).matrix();
    }
    return true;
  };
  return p;
}

// sqrt(chi^2_profile(t) - chi^2_min) for beta_j held at t, the other beta re-minimised at full tolerance.
double root_delta_chi2(RefitProblem p, const RefitResult& fit, std::size_t j, double t) {
  p.lower[j] = p.upper[j] = t;
  p.start = fit.beta;
  RefitOptions o;
  o.profile = false;
  const RefitResult held = bounded_refit(p, o);
  EXPECT_TRUE(held.ok) << held.message;
  return std::sqrt(std::max(0.0, held.chi2 - fit.chi2));
}

TEST(ProfileInterval, NonlinearEndsSitWithinTheirToleranceOfTheThreshold) {
  const RefitProblem p = exponential_problem();
  const RefitResult r = bounded_refit(p);
  ASSERT_TRUE(r.ok) << r.message;
  const double target = std::sqrt(RefitOptions{}.delta_chi2) * r.inflation;
  for (std::size_t j = 0; j < 2; ++j) {
    EXPECT_FALSE(r.ci_low_open[j] || r.ci_high_open[j]);
    EXPECT_LT(r.ci_low[j], r.beta[j]);
    EXPECT_GT(r.ci_high[j], r.beta[j]);
    // d sqrt(delta chi^2) / d beta = inflation / SE near the ends, so 1e-4 SE is 1e-4 x inflation in g; 3x margin
    // for the curvature of the profile.
    for (double end : {r.ci_low[j], r.ci_high[j]})
      EXPECT_NEAR(root_delta_chi2(p, r, j, end), target, 3e-4 * r.inflation) << "beta " << j << " end " << end;
  }
  // The profile of the exponent is asymmetric, unlike beta +- 1.96 SE.
  EXPECT_GT(std::abs((r.ci_high[1] - r.beta[1]) - (r.beta[1] - r.ci_low[1])), 1e-3 * r.se[1]);
}

}  // namespace
}  // namespace edrive::diagnose
