// Lubricant properties against physics.md 2.1 / 2.2 (c = 0.7).
#include <gtest/gtest.h>

#include "components/lubricant/lubricant.h"
#include "components/lubricant/lubricant_presets.h"
#include "components/losses/churning_changenet.h"
#include "lib/model.h"
#include "tests/test_support.h"

namespace edrive {
namespace {

double nu(const LubricantSpec& s, double T_C, double c = 0.7) {
  return lubricant::kinematic_viscosity_mm2_s(T_C + 273.15, s.nu40_mm2_s, s.nu100_mm2_s, c);
}

TEST(Lubricant, OilViscosityUbbelohdeWalther) {
  const auto oil = lubricants::bot350m3();
  double A = 0, B = 0;
  lubricant::walther_constants(32.0, 6.3, 0.7, A, B);
  EXPECT_NEAR(A, 8.486534, 1e-6);  // physics.md 2.1 table
  EXPECT_NEAR(B, 3.328155, 1e-6);
  EXPECT_NEAR(nu(oil, 40.0), 32.0, 1e-10);  // exact at the fit points
  EXPECT_NEAR(nu(oil, 100.0), 6.3, 1e-10);
  EXPECT_NEAR(nu(oil, 80.0), 9.655, 5e-4);
  EXPECT_NEAR(nu(oil, 20.0), 76.317, 5e-4);
  EXPECT_NEAR(nu(oil, 60.0), 16.382, 5e-4);
  EXPECT_NEAR(nu(oil, 120.0), 4.432, 5e-4);
  // DIN 51563 constant c = 0.8: nu(80) = 9.683 (physics.md 2.1).
  EXPECT_NEAR(nu(oil, 80.0, 0.8), 9.683, 5e-4);
}

// The warnings of "lubricant BOT350M3" after one operating point of a churning component (which embeds the
// oil) at T_C and 20 rad/s.
std::vector<WarningEntry> oil_warnings_at(double T_C) {
  Model m("bench");
  auto& c = m.add<ChurningChangenet>("churn");
  std::vector<double> y(static_cast<std::size_t>(c.num_slots()));
  y[static_cast<std::size_t>(c.find_port("flange")->slot)] = 20.0;
  y[static_cast<std::size_t>(c.find_port("heat_port")->slot)] = T_C + 273.15;
  WarningLog log;
  test::count_local_occasion(c, m, log, y, "point");
  std::vector<WarningEntry> out;
  for (const auto& e : log.entries())
    if (e.source == "lubricant BOT350M3") out.push_back(e);
  return out;
}

TEST(Lubricant, WarnsOutsideTheRangeOfItsViscosityFit) {
  // physics.md 2.1: the 40/100 degC fit is used from -10 to 150 degC; the simplified D341 needs nu >= 2 mm2/s.
  // With A = 8.486534, B = 3.328155: nu(150) = 10^10^(A - B log10 423.15) - 0.7 = 2.898, nu(160) = 2.570,
  // nu(300) = 0.8943, nu(-20) = 1185.4 mm2/s.
  EXPECT_TRUE(oil_warnings_at(40.0).empty());
  EXPECT_TRUE(oil_warnings_at(150.0).empty());  // the end of the range, nu = 2.898 >= 2
  const auto hot = oil_warnings_at(160.0);     // outside the temperature range only
  ASSERT_EQ(hot.size(), 1u);
  EXPECT_NE(hot[0].message.find("from -10 to 150 degC"), std::string::npos) << hot[0].message;
  EXPECT_EQ(hot[0].first, "point: T = 160.0 degC, nu = 2.57 mm2/s");
  const auto very_hot = oil_warnings_at(300.0);  // `edrive map --temps 300`: both
  ASSERT_EQ(very_hot.size(), 2u);
  EXPECT_EQ(very_hot[0].first, "point: T = 300.0 degC, nu = 0.8943 mm2/s");
  EXPECT_NE(very_hot[1].message.find("below 2 mm2/s"), std::string::npos) << very_hot[1].message;
  const auto cold = oil_warnings_at(-20.0);
  ASSERT_EQ(cold.size(), 1u);
  EXPECT_EQ(cold[0].first, "point: T = -20.0 degC, nu = 1185 mm2/s");
}

TEST(Lubricant, GreaseBaseOilViscosity) {
  const auto grease = lubricants::norlith_stm3();
  EXPECT_TRUE(grease.grease);
  double A = 0, B = 0;
  lubricant::walther_constants(80.0, 10.0, 0.7, A, B);
  EXPECT_NEAR(A, 9.057612, 1e-6);
  EXPECT_NEAR(B, 3.516891, 1e-6);
  EXPECT_NEAR(nu(grease, 40.0), 80.0, 1e-9);
  EXPECT_NEAR(nu(grease, 80.0), 17.060, 5e-4);
  EXPECT_NEAR(nu(grease, 20.0), 253.429, 5e-3);
}

TEST(Lubricant, DensityAndDynamicViscosity) {
  // physics.md 2.2 with a_rho = 9.742e-4: rho(40) = 852 (1 - 9.742e-4 * 25) = 831.25 kg/m3,
  // rho(80) = 852 (1 - 9.742e-4 * 65) = 798.05 kg/m3; eta(40) = 831.25 * 32e-6 = 26.600 mPa s,
  // eta(80) = 798.05 * 9.655e-6 = 7.705 mPa s.
  const auto oil = lubricants::bot350m3();
  const double rho40 = lubricant::density_kg_m3(313.15, oil.rho15_kg_m3, oil.a_rho_per_K);
  const double rho80 = lubricant::density_kg_m3(353.15, oil.rho15_kg_m3, oil.a_rho_per_K);
  EXPECT_NEAR(rho40, 831.25, 0.01);
  EXPECT_NEAR(rho80, 798.05, 0.01);
  EXPECT_NEAR(rho40 * nu(oil, 40.0) * 1e-6 * 1e3, 26.600, 1e-3);
  EXPECT_NEAR(rho80 * nu(oil, 80.0) * 1e-6 * 1e3, 7.705, 1e-3);
  // Grease: rho(40) = 950 (1 - 8.421e-4 * 25) = 930.0 kg/m3 -> 74.4 mPa s (erad2450.md).
  const auto grease = lubricants::norlith_stm3();
  const double g40 = lubricant::density_kg_m3(313.15, grease.rho15_kg_m3, grease.a_rho_per_K);
  EXPECT_NEAR(g40, 930.0, 0.01);
  EXPECT_NEAR(g40 * 80.0e-6 * 1e3, 74.4, 1e-3);
  // Typical mineral-oil expansion 6.5e-4: rho(40) = 838.15, rho(80) = 816.00, eta(40) = 26.82 mPa s.
  EXPECT_NEAR(lubricant::density_kg_m3(313.15, 852.0, 6.5e-4), 838.155, 0.01);
  EXPECT_NEAR(lubricant::density_kg_m3(353.15, 852.0, 6.5e-4), 816.00, 0.01);
}

TEST(Lubricant, ViscosityDerivativeThroughDualNumbers) {
  // d nu / dT on the dual type equals a central difference (the residuals differentiate through it).
  const double T = 333.15, h = 1e-4;
  const auto d = lubricant::kinematic_viscosity_mm2_s(Dual<1>::seeded(T, 0), Dual<1>(32.0), Dual<1>(6.3), Dual<1>(0.7));
  const double fd = (lubricant::kinematic_viscosity_mm2_s(T + h, 32.0, 6.3, 0.7) -
                     lubricant::kinematic_viscosity_mm2_s(T - h, 32.0, 6.3, 0.7)) / (2 * h);
  EXPECT_NEAR(d.d[0], fd, 1e-6 * std::abs(fd));
  EXPECT_LT(d.d[0], 0.0);  // oil thins when hot
}

}  // namespace
}  // namespace edrive
