// The gates of a selection step (diagnosis.md step 3) and the fit quality every step reports, on hand numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "models/diagnose/candidate_trials.h"
#include "models/diagnose/fit_quality.h"

namespace edrive::diagnose {
namespace {

EffectInfo effect(const std::string& id, double lo, double hi, int sign) {
  EffectInfo e;
  e.id = id;
  e.beta_min = lo;
  e.beta_max = hi;
  e.expected_sign = sign;
  return e;
}

TEST(SelectionGates, GainBicAndPlausibility) {
  Linearisation cur;
  cur.sel = {0};
  cur.cv = 10.0;
  cur.chi2 = 60.0;
  const std::vector<EffectInfo> effects = {effect("a", -1, 1, 0), effect("b", -1, 1, +1)};
  const Options o;  // gain >= 10 %, delta-BIC <= -6
  CandidateTrial t;
  t.effect = 1;
  t.betas = {0.5, 0.2};
  t.chi2 = 50.0;
  t.cv_error = 8.0;
  judge_trial(t, {0, 1}, cur, effects, o, std::log(20.0));
  EXPECT_NEAR(t.cv_gain, 0.2, 1e-15);                           // (10 - 8) / 10
  EXPECT_NEAR(t.delta_bic, 50.0 - 60.0 + std::log(20.0), 1e-12);  // -7.0
  EXPECT_TRUE(t.plausible);
  EXPECT_EQ(t.verdict, "passes the gates");
  EXPECT_TRUE(passes_gates(t, o));

  // A 5 % gain, a BIC rise, and b against its sign: every failed gate is named.
  t.cv_error = 9.5;
  t.chi2 = 58.0;
  t.betas = {0.5, -0.2};
  judge_trial(t, {0, 1}, cur, effects, o, std::log(20.0));
  EXPECT_FALSE(t.plausible);
  EXPECT_FALSE(passes_gates(t, o));
  EXPECT_EQ(t.verdict, "CV gain 5.0 % < 10 %; delta-BIC +1.0 > -6; implausible: b: beta = -0.2 has the opposite of the expected sign");
}

TEST(SelectionGates, ImplausibilityChecksSignThenRange) {
  EXPECT_EQ(implausibility(effect("e", -0.7, 2.0, 0), 2.5), "e: beta = 2.5 outside [-0.7, 2]");
  EXPECT_EQ(implausibility(effect("e", -0.7, 2.0, +1), -3.0), "e: beta = -3 has the opposite of the expected sign");
  EXPECT_EQ(implausibility(effect("e", -0.7, 2.0, +1), 1.0), "");
}

TEST(SelectionGates, FitQualityAndItsBand) {
  // dP = +10 % and -10 %; chi^2 = 1 + 4 over 2 degrees of freedom; band 1 + 2.33 sqrt(2 / 2).
  Eigen::VectorXd y(2), pred(2), sigma(2);
  y << 100.0, 200.0;
  pred << 90.0, 220.0;
  sigma << 10.0, 10.0;
  const FitQuality q = fit_quality(y, pred, sigma, 0);
  EXPECT_NEAR(q.chi2, 5.0, 1e-12);
  EXPECT_NEAR(q.chi2_red, 2.5, 1e-12);
  EXPECT_NEAR(q.chi2_band, 3.33, 1e-12);
  EXPECT_TRUE(q.inside_band);
  EXPECT_NEAR(q.mape_pct, 10.0, 1e-12);
  EXPECT_NEAR(q.signed_mean_pct, 0.0, 1e-12);
  EXPECT_NEAR(q.max_abs_dP_pct, 10.0, 1e-12);
  EXPECT_TRUE(std::isinf(fit_quality(y, pred, sigma, 2).chi2_red));  // no degrees of freedom left
  const std::vector<double> dP = deviation_pct(y, pred);
  ASSERT_EQ(dP.size(), 2u);
  EXPECT_NEAR(dP[0], 10.0, 1e-12);
  EXPECT_NEAR(dP[1], -10.0, 1e-12);
}

}  // namespace
}  // namespace edrive::diagnose
