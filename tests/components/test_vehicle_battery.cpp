// Battery: current from the power, energy integral, internal-resistance loss and power balance.
#include <gtest/gtest.h>

#include <cmath>

#include "components/signal/constant.h"
#include "components/vehicle/battery.h"
#include "solver/transient_solver.h"
#include "tests/test_support.h"

namespace edrive {
namespace {

Result run(double P, double R_i, double t_end) {
  Model m("hv");
  BatterySpec spec;
  spec.R_i_ohm = R_i;
  auto& bat = m.add<Battery>("bat", spec);
  auto& p = m.add<Constant>("P", P, "W");
  m.connect(p.y, bat.P_el);
  m.assemble();
  TransientOptions opt;
  opt.rtol = 1e-10;
  opt.atol = 1e-10;
  TransientSolver solver(m, opt);
  return solver.simulate(0.0, {t_end});
}

TEST(VehicleBattery, ConstantVoltageCurrentAndEnergy) {
  // erad2450.md: constant 340 V. 34 kW -> I = 34e3 / 340 = 100 A; after 10 s E = 340 kJ.
  const Result r = run(34e3, 0.0, 10.0);
  EXPECT_NEAR(r.final_value("hv.bat.I"), 100.0, 1e-9);
  EXPECT_NEAR(r.final_value("hv.bat.U"), 340.0, 1e-9);
  EXPECT_NEAR(r.final_value("hv.bat.E"), 340e3, 1e-3);
  EXPECT_NEAR(r.final_value("hv.bat.P_loss"), 0.0, 1e-12);
  // Charging (regeneration): -17 kW -> -50 A, E = -170 kJ after 10 s.
  const Result c = run(-17e3, 0.0, 10.0);
  EXPECT_NEAR(c.final_value("hv.bat.I"), -50.0, 1e-9);
  EXPECT_NEAR(c.final_value("hv.bat.E"), -170e3, 1e-3);
}

TEST(VehicleBattery, InternalResistanceRootAndPowerBalance) {
  // R_i = 0.1 Ohm, P = 34 kW: I = 2 * 34e3 / (340 + sqrt(340^2 - 4 * 0.1 * 34e3)) = 68e3 / (340 + 319.3744)
  // = 103.12806 A; U = 340 - 10.312806 = 329.68719 V; P_loss = 0.1 * 103.12806^2 = 1063.5396 W;
  // U0 I = 35 063.540 W = P + P_loss; E(10 s) = 350 635.40 J.
  const Result r = run(34e3, 0.1, 10.0);
  const double I = r.final_value("hv.bat.I");
  EXPECT_NEAR(I, 103.1280577328688, 1e-9);
  EXPECT_NEAR(r.final_value("hv.bat.U"), 329.68719422671313, 1e-9);
  EXPECT_NEAR(r.final_value("hv.bat.P_loss"), 1063.539629175392, 1e-8);
  EXPECT_NEAR((34e3 + r.final_value("hv.bat.P_loss")) / (340.0 * I), 1.0, 1e-12);
  EXPECT_NEAR(r.final_value("hv.bat.U") * I / 34e3, 1.0, 1e-12);
  EXPECT_NEAR(r.final_value("hv.bat.E") / (10.0 * 340.0 * I), 1.0, 1e-9);
}

TEST(VehicleBattery, PowerBeyondItsMaximumWarns) {
  // R_i = 0.1 Ohm: P_max = U0^2 / (4 R_i) = 340^2 / 0.4 = 289 kW. At 300 kW the current is held at
  // U0 / (2 R_i) = 1700 A and the battery warns; at 289 kW - 1 W it does not.
  Model m("hv");
  BatterySpec spec;
  spec.R_i_ohm = 0.1;
  auto& bat = m.add<Battery>("bat", spec);
  std::vector<double> y(static_cast<std::size_t>(bat.num_slots()));
  const std::size_t p_slot = static_cast<std::size_t>(bat.find_port("P_el")->slot);
  y[p_slot] = 289e3 - 1.0;
  WarningLog log;
  test::count_local_occasion(bat, m, log, y, "t = 1 s");
  EXPECT_TRUE(log.entries().empty());
  y[p_slot] = 300e3;
  test::count_local_occasion(bat, m, log, y, "t = 2 s");
  ASSERT_EQ(log.entries().size(), 1u);
  EXPECT_EQ(log.entries()[0].source, "hv.bat");
  EXPECT_EQ(log.entries()[0].count, 1);
  EXPECT_EQ(log.entries()[0].first, "t = 2 s: P_el = 300000 W");
}

}  // namespace
}  // namespace edrive
