// Forward selection and the bootstrap vote on the three-point problem of test_selection_screen.cpp, worked by
// hand: z = (1, 2, 3), sigma = 1, a level signature (1, 1, 1) and a tilt (1, 0, -1); leave-one-out folds.
#include <gtest/gtest.h>

#include <cmath>

#include "models/diagnose/bootstrap_inclusion.h"
#include "models/diagnose/forward_selection.h"
#include "models/diagnose/selection_context.h"

namespace edrive::diagnose {
namespace {

Input three_points(double level_max) {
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
  EffectInfo level, tilt;
  level.id = "level";
  level.beta_min = -level_max;
  level.beta_max = level_max;
  tilt.id = "tilt";
  in.effects = {level, tilt};
  in.signatures_W.resize(3, 2);
  in.signatures_W << 1, 1,
                     1, 0,
                     1, -1;
  return in;
}

Selection select(const SelectionContext& ctx) {
  const Relinearise linear = [&](const std::vector<int>& set, const std::vector<double>&, Linearisation& out) { return ctx.linear_state(set, out); };
  return forward_select(ctx.nominal, linear, ctx.effects, ctx.usable, ctx.options, true);
}

TEST(SelectionForward, AcceptsTheLevelAndStopsInsideTheBand) {
  const Input in = three_points(3.0);
  const SelectionContext ctx(in);
  // Nominal: chi^2 = 14, reduced 14 / 3 above the band 1 + 2.33 sqrt(2 / 3); CV = 14 / 3 (nothing fitted).
  EXPECT_NEAR(ctx.nominal.cv, 14.0 / 3.0, 1e-12);
  const Selection s = select(ctx);
  ASSERT_EQ(s.states.size(), 2u);
  EXPECT_EQ(s.selected(), (std::vector<int>{0}));
  EXPECT_NEAR(s.final_state().beta[0], 2.0, 1e-12);
  // The level's CV 1.5 against 14 / 3, and delta-BIC 2 - 14 + ln 3.
  EXPECT_NEAR(s.gain_path[1], (14.0 / 3.0 - 1.5) / (14.0 / 3.0), 1e-12);
  EXPECT_NEAR(s.bic_path[1], 2.0 - 14.0 + std::log(3.0), 1e-12);
  // chi^2 = 2 over 2 degrees of freedom: reduced 1 inside the band 1 + 2.33 = 3.33.
  EXPECT_EQ(s.stop_reason, "reduced chi^2 1.00 inside its band (<= 3.33)");
  ASSERT_EQ(s.final_trials.size(), 1u);
  EXPECT_EQ(s.final_trials[0].effect, 1);
}

TEST(SelectionForward, AnImplausibleBetaIsNotAccepted) {
  const Input in = three_points(1.0);  // the level's beta 2 lies outside [-1, 1]
  const SelectionContext ctx(in);
  const Selection s = select(ctx);
  EXPECT_TRUE(s.selected().empty());
  EXPECT_EQ(s.stop_reason.rfind("no candidate passes the gates", 0), 0u) << s.stop_reason;
  ASSERT_FALSE(s.final_trials.empty());
  EXPECT_EQ(s.final_trials[0].effect, 0);
  EXPECT_NE(s.final_trials[0].verdict.find("implausible: level: beta = 2 outside [-1, 1]"), std::string::npos) << s.final_trials[0].verdict;
}

TEST(SelectionBootstrap, GroupVoteCountsAnyMember) {
  BootstrapInclusion b;
  EXPECT_TRUE(std::isnan(b.of_any({0, 1})));  // no resamples
  b.selected_sets = {{0}, {1}, {0, 2}, {}};
  EXPECT_DOUBLE_EQ(b.of_any({0}), 0.5);
  EXPECT_DOUBLE_EQ(b.of_any({0, 1}), 0.75);  // twins split their votes; the group is selected in 3 of 4
  EXPECT_DOUBLE_EQ(b.of_any({3}), 0.0);
}

}  // namespace
}  // namespace edrive::diagnose
