// The loss-map gearbox warns when it is evaluated beyond 10 % of an axis' span outside its grid (edge values held).
#include <gtest/gtest.h>

#include <vector>

#include "components/losses/loss_map_gearbox.h"
#include "lib/model.h"
#include "tests/test_support.h"

namespace edrive {
namespace {

TEST(LossMapGearbox, WarnsBeyondTenPercentOfAnAxisSpanOutsideItsGrid) {
  // Axes: oil temperature 273.15..373.15 K (span 100 K: margin 10 K), speed 0..200 rad/s, torque -3000..3000 N m.
  std::vector<double> T = {273.15, 373.15}, w = {0.0, 200.0}, tq = {-3000.0, 3000.0};
  Table3D table("test map", {T, w, tq}, std::vector<double>(8, 1.0), Interpolation::Linear, Extrapolation::Hold);
  Model m("car");
  auto& g = m.add<LossMapGearbox>("gearbox", 8.0, std::move(table));
  WarningLog log;
  auto at = [&](double T_K, const std::string& where) {
    std::vector<double> y(static_cast<std::size_t>(g.num_slots()));
    y[static_cast<std::size_t>(g.find_port("flange_a")->slot)] = 8.0 * 100.0;
    y[static_cast<std::size_t>(g.find_port("flange_b")->slot)] = 100.0;
    y[static_cast<std::size_t>(g.find_port("heat_port")->slot)] = T_K;
    for (std::size_t s = 0; s < g.slots().size(); ++s)  // tau_b = -100 N m: the gearbox delivers T_out = 100 N m
      if (g.slots()[s].kind == SlotKind::OwnVariable) y[s] = -100.0;
    test::count_local_occasion(g, m, log, y, where);
  };
  at(383.0, "110 degC");  // 9.85 K above the grid: inside the margin
  EXPECT_TRUE(log.entries().empty());
  at(393.15, "120 degC");  // 20 K above
  at(263.0, "-10 degC");   // 10.15 K below
  ASSERT_EQ(log.entries().size(), 1u);
  const WarningEntry& e = log.entries()[0];
  EXPECT_EQ(e.source, "car.gearbox");
  EXPECT_EQ(e.count, 2);
  EXPECT_EQ(e.first, "120 degC: T = 120.0 degC, n_out = 955 rpm, T_out = 100 N m");
}

}  // namespace
}  // namespace edrive
