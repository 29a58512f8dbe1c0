// The screening stage alone (diagnosis.md step 2) on a three-point problem worked by hand: sigma = 1, model
// 10 W everywhere, measured 11 / 12 / 13 W, so z = (1, 2, 3). Three cells and five requested folds give three
// folds of one point each: the cross-validation is leave-one-out whatever the shuffle.
#include <gtest/gtest.h>

#include <cmath>

#include "models/diagnose/selection_context.h"
#include "models/diagnose/selection_screen.h"

namespace edrive::diagnose {
namespace {

Input three_points() {
  Input in;
  for (int i = 0; i < 3; ++i) {
    Observation o;
    o.output_torque_Nm = 100.0 * (i + 1);
    o.output_speed_rpm = 300.0;
    o.model_W = 10.0;
    o.measured_W = 11.0 + i;
    o.sigma_W = 1.0;
    in.obs.push_back(o);
  }
  EffectInfo level, tilt, none;
  level.id = "level";   // signature (1, 1, 1)
  tilt.id = "tilt";     // signature (1, 0, -1)
  tilt.expected_sign = +1;
  none.id = "none";     // no signature on these points
  in.effects = {level, tilt, none};
  in.signatures_W.resize(3, 3);
  in.signatures_W << 1, 1, 0,
                     1, 0, 0,
                     1, -1, 0;
  return in;
}

TEST(SelectionScreen, OneEffectFitsMatchTheHandCalculation) {
  const Input in = three_points();
  const SelectionContext ctx(in);
  ASSERT_EQ(ctx.fold_count(), 3);
  const std::vector<EffectScreen> s = screen_effects(ctx);
  ASSERT_EQ(s.size(), 3u);

  // level: beta = a.z / a.a = 6 / 3 = 2, chi^2 = 1 + 0 + 1 = 2 of chi^2_0 = 14; SE = sqrt(1/3) (Birge ratio
  // sqrt(2 / 2) = 1); leave-one-out betas 2.5 / 2 / 1.5 leave 2.25 + 0 + 2.25 = 4.5 over 3 points.
  const EffectScreen& level = s[0];
  EXPECT_EQ(level.effect, 0);
  EXPECT_EQ(level.rank, 1);
  EXPECT_NEAR(level.beta, 2.0, 1e-12);
  EXPECT_NEAR(level.chi2, 2.0, 1e-12);
  EXPECT_NEAR(level.se, std::sqrt(1.0 / 3.0), 1e-12);
  EXPECT_NEAR(level.explained_share, 1.0 - 2.0 / 14.0, 1e-12);
  EXPECT_NEAR(level.cv_error, 1.5, 1e-12);
  // Held-out predictions 12.5 / 12 / 11.5 W against 11 / 12 / 13 W.
  EXPECT_NEAR(level.cv_mape_pct, 100.0 / 3.0 * (1.5 / 11.0 + 1.5 / 13.0), 1e-10);
  EXPECT_NEAR(level.delta_bic, 2.0 - 14.0 + std::log(3.0), 1e-12);
  EXPECT_NEAR(level.detectable_beta, std::sqrt(30.0 / 3.0), 1e-12);
  EXPECT_FALSE(level.in_range);  // 2 outside the default [-1, 1]
  EXPECT_TRUE(level.sign_ok);
  EXPECT_FALSE(level.plausible);

  // tilt: beta = -2 / 2 = -1 (against its expected sign), chi^2 = 4 + 4 + 4 = 12; leave-one-out betas -3 / -1 / 1
  // leave 16 + 4 + 16 = 36 over 3 points. SE = sqrt(1/2) sqrt(12 / 2).
  const EffectScreen& tilt = s[1];
  EXPECT_EQ(tilt.effect, 1);
  EXPECT_EQ(tilt.rank, 2);
  EXPECT_NEAR(tilt.beta, -1.0, 1e-12);
  EXPECT_NEAR(tilt.chi2, 12.0, 1e-12);
  EXPECT_NEAR(tilt.se, std::sqrt(0.5) * std::sqrt(6.0), 1e-12);
  EXPECT_NEAR(tilt.cv_error, 12.0, 1e-12);
  EXPECT_TRUE(tilt.in_range);
  EXPECT_FALSE(tilt.sign_ok);

  // No signature: last, rank 0, not estimated, never detectable.
  const EffectScreen& none = s[2];
  EXPECT_EQ(none.effect, 2);
  EXPECT_EQ(none.rank, 0);
  EXPECT_FALSE(none.has_signature);
  EXPECT_TRUE(std::isnan(none.beta));
  EXPECT_TRUE(std::isinf(none.detectable_beta));
}

TEST(SelectionContext, WeightedViewAndWarnings) {
  Input in = three_points();
  for (auto& o : in.obs) o.sigma_W = 2.0;
  const SelectionContext ctx(in);
  EXPECT_NEAR(ctx.z(2), 1.5, 1e-15);       // (13 - 10) / 2
  EXPECT_NEAR(ctx.A(2, 1), -0.5, 1e-15);   // -1 / 2
  EXPECT_NEAR(ctx.grams->bb, 0.25 + 1.0 + 2.25, 1e-15);
  EXPECT_EQ(ctx.usable, (std::vector<bool>{true, true, false}));
  ASSERT_EQ(ctx.warnings.size(), 1u);
  EXPECT_NE(ctx.warnings[0].find("'none' has no signature"), std::string::npos);
  EXPECT_TRUE(ctx.nominal.sel.empty());
  EXPECT_NEAR(ctx.nominal.chi2, 3.5, 1e-15);
}

}  // namespace
}  // namespace edrive::diagnose
