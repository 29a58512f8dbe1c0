// `edrive diagnose` on the shipped 40 degC measurement with the command's defaults (noise model for sigma, the
// model in the bounded refit, profile intervals, 200 bootstrap resamples). docs/diagnosis.md "On the real data"
// quotes these figures from the command's output; this test keeps them in step (to the digits printed there).
#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "lib/units.h"
#include "models/analysis/operating_point.h"
#include "models/diagnose/gearbox_diagnosis.h"
#include "models/diagnose/synthetic_measurement.h"
#include "models/gearbox/gearbox_bench.h"
#include "models/gearbox/gearbox_spec.h"

namespace edrive::diagnose {
namespace {

const Report& real_map_report() {
  static const Report report = [] {
    const std::string dir = std::string(EDRIVE_SOURCE_DIR) + "/models/erad2450/";
    const auto spec = gearbox::read_gearbox_spec(dir + "erad2450.json");
    gearbox::GearboxBench bench(spec);
    auto measured = analysis::read_measured_map(dir + "measured_loss_40C.csv");
    const NoiseModel noise;  // what the command uses when the file has no sigma column
    for (auto& p : measured.points) {
      const double w_out = units::rpm_to_rad_s(p.op.output_speed_rpm);
      p.sigma_W = noise.sigma_W(p.loss_W, w_out * bench.ratio(), w_out);
    }
    Options options;
    options.nonlinear_trials = 0;  // the command line's default
    const auto in = map_diagnosis_input(bench, spec.lubricants.at(spec.oil), measured, options, true);
    return diagnose(in.input);
  }();
  return report;
}

const std::string& id_of(const Report& r, int effect) { return r.effects[static_cast<std::size_t>(effect)].id; }

double correlation_with(const Report& r, const std::string& feature) {
  for (const auto& c : r.correlations)
    if (c.feature == feature) return c.rho;
  ADD_FAILURE() << "no correlation with " << feature;
  return 0.0;
}

TEST(DiagnoseRealMap, WhatFails) {
  const Report& r = real_map_report();
  EXPECT_EQ(r.n_points, 34);
  EXPECT_NEAR(r.noise_floor_mape_pct, 2.17, 0.005);
  EXPECT_NEAR(r.before.mape_pct, 21.47, 0.005);
  EXPECT_NEAR(r.before.signed_mean_pct, -8.22, 0.005);
  EXPECT_NEAR(r.before.chi2_red, 128.10, 0.005);
  EXPECT_NEAR(r.before.chi2_band, 1.57, 0.005);
  EXPECT_NEAR(correlation_with(r, "ln T"), -0.94, 0.005);
  EXPECT_NEAR(correlation_with(r, "ln P_out"), -0.70, 0.005);
  EXPECT_NEAR(correlation_with(r, "ln n"), 0.32, 0.005);
  EXPECT_NEAR(correlation_with(r, "acquisition order"), -0.89, 0.005);
  EXPECT_EQ(r.region_before.description, "T > 512 N m");
  EXPECT_NEAR(r.region_before.mean_dP_pct, -32.4, 0.05);
}

TEST(DiagnoseRealMap, WhichEffects) {
  const Report& r = real_map_report();
  ASSERT_EQ(r.selected.size(), 3u);
  EXPECT_EQ(id_of(r, r.selected[0].effect), "mesh_mu_scale");
  EXPECT_EQ(id_of(r, r.selected[1].effect), "bearing_f0_scale");
  EXPECT_EQ(id_of(r, r.selected[2].effect), "mesh_mu_speed_law");
  // Alone (the screening's first rank) the mesh friction comes out lower than beside the bearing drag.
  ASSERT_FALSE(r.screening.empty());
  EXPECT_EQ(id_of(r, r.screening[0].effect), "mesh_mu_scale");
  EXPECT_NEAR(r.screening[0].beta, -0.3243, 5e-5);
  EXPECT_NEAR(r.selected[0].beta, -0.3988, 5e-5);
  EXPECT_NEAR(r.selected[0].ci_low, -0.4267, 5e-5);
  EXPECT_NEAR(r.selected[0].ci_high, -0.3709, 5e-5);
  EXPECT_NEAR(r.selected[1].beta, 0.4338, 5e-5);
  EXPECT_NEAR(r.selected[1].inclusion_probability, 0.81, 0.005);
  EXPECT_NEAR(r.selected[2].beta, -0.1278, 5e-5);
  ASSERT_EQ(r.steps.size(), 4u);
  EXPECT_NEAR(r.steps[1].cv_mape_pct, 11.33, 0.005);
  EXPECT_NEAR(r.steps[2].cv_mape_pct, 6.22, 0.005);
  EXPECT_NEAR(r.steps[3].cv_mape_pct, 5.45, 0.005);
  EXPECT_NEAR(r.collinearity_index, 1.41, 0.005);
  // mesh friction and load-dependent bearing friction: alike on one temperature.
  ASSERT_FALSE(r.confounded.empty());
  const auto& g = r.confounded.front();
  std::vector<std::string> ids;
  for (const auto& m : g.members) ids.push_back(id_of(r, m.effect));
  EXPECT_NE(std::find(ids.begin(), ids.end(), "bearing_f1_scale"), ids.end());
  EXPECT_NE(std::find(ids.begin(), ids.end(), "mesh_mu_scale"), ids.end());
}

TEST(DiagnoseRealMap, TheErrorFallsAndTheRestIsUnexplained) {
  const Report& r = real_map_report();
  EXPECT_NEAR(r.after.mape_pct, 4.85, 0.005);
  EXPECT_NEAR(r.cv_mape_after_pct, 5.45, 0.005);
  EXPECT_NEAR(r.after.chi2_red, 4.96, 0.005);
  EXPECT_TRUE(r.unexplained.flag);
  EXPECT_EQ(r.unexplained.region.description, "n > 143 rpm and T <= 70 N m");
  EXPECT_NEAR(r.unexplained.region.mean_dP_pct, 10.0, 0.05);
}

}  // namespace
}  // namespace edrive::diagnose
