// Churning (no-load) losses of the dipping stage-2 wheel: ISO/TR 14179-2 (physics.md 6.1), Changenet/Amesim
// gear-side + teeth paddling (physics.md 6.2) and Changenet & Velex 2007 (physics.md 6.3), with the sump
// geometry helpers. Operating point of physics.md 6.2: 8000 rpm input -> 899.40 rpm at the output wheel,
// omega = 94.185 rad/s; R_t = 113.613 mm, R_p = 111.090 mm, h_t = 6.936 mm, b = 48 mm (erad2450.md),
// h_e = 20 mm and V_0 = 1.2 l (choices, component defaults), BOT350M3 oil.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "components/losses/churning_changenet.h"
#include "components/losses/churning_iso_tr14179.h"
#include "components/losses/sump_geometry.h"
#include "solver/transient_solver.h"
#include "components/signal/step.h"
#include "components/lubricant/lubricant.h"
#include "components/lubricant/lubricant_presets.h"
#include "tests/test_support.h"
#include "components/rotary/speed_source.h"
#include "components/signal/constant.h"
#include "components/thermal/fixed_temperature.h"
#include "lib/model.h"
#include "solver/steady_state_solver.h"

namespace edrive {
namespace {

constexpr double kW = 94.185;    // rad/s, physics.md 6.2
constexpr double kT40 = 313.15;  // K
constexpr double kT80 = 353.15;

// Local evaluation of a churning component: the torque it takes from its flange (row of the flange) and the
// heat flow row, at speed w and heat-port temperature T.
struct Local {
  double tau = 0.0, heat = 0.0, dtau_dw = 0.0;
};
Local evaluate(const Component& c, const Model& m, double w, double T) {
  const int sf = c.find_port("flange")->slot, sh = c.find_port("heat_port")->slot;
  const int rf = c.find_port("flange")->row, rh = c.find_port("heat_port")->row;
  std::vector<double> y(static_cast<std::size_t>(c.num_slots())), yp(y.size()), r(static_cast<std::size_t>(c.num_rows()));
  std::vector<double> J(static_cast<std::size_t>(c.num_slots() * c.num_rows()));
  y[static_cast<std::size_t>(sf)] = w;
  y[static_cast<std::size_t>(sh)] = T;
  const double* p = m.parameters().data() + c.param_base();
  c.local_residual(0.0, y.data(), yp.data(), p, nullptr, r.data());
  c.local_jacobian(0.0, y.data(), yp.data(), p, nullptr, 1.0, 0.0, J.data());
  return {r[static_cast<std::size_t>(rf)], r[static_cast<std::size_t>(rh)], J[static_cast<std::size_t>(rf * c.num_slots() + sf)]};
}

TEST(ChurningChangenet, DimensionlessNumbersOfPhysicsMd62) {
  // physics.md 6.2 table. nu(40) = 32 mm2/s exactly (fit point), nu(80) = 9.655 mm2/s (physics.md 2.1), g = 9.81.
  const double nu40 = lubricant::kinematic_viscosity_mm2_s(kT40, 32.0, 6.3, 0.7) * 1e-6;
  const double nu80 = lubricant::kinematic_viscosity_mm2_s(kT80, 32.0, 6.3, 0.7) * 1e-6;
  const double Rt = 0.113613, Rp = 0.111090, ht = 0.006936, g = 9.81;
  // Re = |w| R_t^2 / nu = 94.185 * 0.0129079 / 32e-6 = 37992; / 9.655e-6 = 125917.
  EXPECT_NEAR(changenet::side_reynolds(kW, Rt, nu40), 37992.0, 1.0);
  EXPECT_NEAR(changenet::side_reynolds(kW, Rt, nu80), 125917.0, 2.0);
  // Fr = w^2 R_t / g = 8870.81 * 0.113613 / 9.81 = 102.74.
  EXPECT_NEAR(changenet::side_froude(kW, Rt, g), 102.74, 0.005);
  // Re_A = |w| R_p h_t / nu = 94.185 * 0.11109 * 0.006936 / 32e-6 = 2268 (7516 at 80 degC).
  EXPECT_NEAR(changenet::teeth_reynolds(kW, Rp, ht, nu40), 2268.0, 0.5);
  EXPECT_NEAR(changenet::teeth_reynolds(kW, Rp, ht, nu80), 7516.0, 1.0);
  // Fr_A = w^2 R_p^2 / (g h_t) = 8870.81 * 0.0123410 / (9.81 * 0.006936) = 1608.9.
  const double FrA = changenet::teeth_froude(kW, Rp, ht, g);
  EXPECT_NEAR(FrA, 1608.9, 0.05);
  // Re_A^0.32 Fr_A^-0.23 = 2.169 / 3.183 (< 12: the "laminar" teeth branch at both temperatures).
  EXPECT_NEAR(changenet::teeth_criterion(changenet::teeth_reynolds(kW, Rp, ht, nu40), FrA), 2.169, 5e-4);
  EXPECT_NEAR(changenet::teeth_criterion(changenet::teeth_reynolds(kW, Rp, ht, nu80), FrA), 3.183, 5e-4);
}

TEST(ChurningChangenet, AmesimLossAt8000rpmInput) {
  Model m("bench");
  auto& c = m.add<ChurningChangenet>("churn");
  // Hand calculation, 40 degC (rho = 852 (1 - 9.742e-4 * 25) = 831.250 kg/m3, nu = 32 mm2/s):
  //  side, turbulent (Re = 37992 >= 2250): theta = acos(1 - 20/113.613) = 0.60269 rad,
  //    A_seg = R_t^2 theta - (R_t - h_e) sqrt(2 R_t h_e - h_e^2) = 1.74944e-3 m2, V_p = b A_seg = 8.3973e-5 m3,
  //    V_p/V_0 = 0.069978; rho w^2 R_t^4 b = 58.9723 N m;
  //    C_side = 0.97 * 37992^-0.31 * 102.736^-(0.464 + 0.037 * 113.613/20) * 0.069978^-0.576
  //             * (48/113.613)^-0.124 * (20/113.613)^0.74 * 58.9723 = 0.136425 N m
  //  teeth, laminar (Y = 2.169 < 12): rho w^2 R_p^3 b h_t = 3.36566 N m;
  //    C_teeth = 616.6 * 2267.86^-0.65 * 1608.92^-0.46 * (6.936/6.12)^-1.66 * (48/6.12)^-0.46 * 3.36566 = 0.144284 N m
  //  T = 0.280709 N m, P = T w = 26.4386 W.
  const Local l40 = evaluate(c, m, kW, kT40);
  EXPECT_NEAR(l40.tau, 0.280709, 2e-6);
  EXPECT_NEAR(-l40.heat, 26.4386, 2e-4);
  // 80 degC (rho = 798.049 kg/m3, nu = 9.6550 mm2/s): C_side = 0.0903376, C_teeth = 0.0635709, T = 0.153909 N m,
  // P = 14.4959 W: lower, since Re^-0.31, Re_A^-0.65 and rho all fall with temperature.
  const Local l80 = evaluate(c, m, kW, kT80);
  EXPECT_NEAR(l80.tau, 0.153909, 2e-6);
  EXPECT_NEAR(-l80.heat, 14.4959, 2e-4);
  EXPECT_LT(l80.tau, l40.tau);
}

TEST(ChurningChangenet, VelexLossInBothRegimes) {
  Model m("bench");
  ChurningChangenetSpec spec;
  spec.form = ChangenetForm::ChangenetVelex2007;
  auto& c = m.add<ChurningChangenet>("churn", spec);
  // 40 degC, w = 94.185: Re_c = w R_p b / nu = 15694.5 > 9000 (upper regime, physics.md 6.3).
  //  theta = acos(1 - 20/111.09) = 0.609445; S_m = R_p^2 (2 th - sin 2 th) + 2 R_p b th + 2 Z h_t b th / (pi cos 18deg)
  //        = 3.45761e-3 + 6.49951e-3 + 1.03222e-2 = 2.02793e-2 m2;
  //  Fr = w^2 R_p / g = 100.4545; D_p = 0.22218 m: h/D_p = 0.0900171, V_0/D_p^3 = 0.109412, b/D_p = 0.216041;
  //  C_m = 3.644 * 0.0900171^0.1 * 0.109412^-0.35 * 100.4545^-0.88 * 0.216041^0.85 = 0.0292389;
  //  T = 0.5 rho w^2 R_p^3 S_m C_m = 0.5 * 831.250 * 8870.81 * 1.37096e-3 * 2.02793e-2 * 0.0292389 = 2.99712 N m.
  EXPECT_NEAR(evaluate(c, m, kW, kT40).tau, 2.99712, 2e-5);
  // 80 degC: the upper regime has no viscosity term, only rho changes: 2.99712 * 798.049/831.250 = 2.87741 N m.
  EXPECT_NEAR(evaluate(c, m, kW, kT80).tau, 2.87741, 2e-5);
  // 40 degC, w = 10 rad/s: Re_c = 1666.35 < 6000 (lower regime); Re = w R_p^2/nu = 3856.56, Fr = 1.132416;
  //  C_m = 1.366 * 0.0900171^0.45 * 0.109412^0.1 * 1.132416^-0.6 * 3856.56^-0.21 = 0.0607153;
  //  T = 0.5 * 831.250 * 100 * 1.37096e-3 * 2.02793e-2 * 0.0607153 = 0.0701581 N m.
  EXPECT_NEAR(evaluate(c, m, 10.0, kT40).tau, 0.0701581, 1e-6);
}

TEST(Churning, LossScaleIsACalibrationFactor) {
  // loss_scale multiplies the torque (the thesis calibrated paddling by 3): 3 * 0.280709 = 0.842127 N m (6.2),
  // 3 * 0.210022 = 0.630066 N m (ISO); the heat flow follows (tau w).
  Model m("bench");
  auto& a = m.add<ChurningChangenet>("amesim");
  auto& c = m.add<ChurningIsoTr14179>("iso");
  m.parameters().set("bench.amesim.loss_scale", 3.0);
  m.parameters().set("bench.iso.loss_scale", 3.0);
  const Local la = evaluate(a, m, kW, kT40), lc = evaluate(c, m, kW, kT40);
  EXPECT_NEAR(la.tau, 0.842127, 6e-6);
  EXPECT_NEAR(lc.tau, 0.630066, 3e-6);
  EXPECT_NEAR(-la.heat, la.tau * kW, 1e-12);
  EXPECT_NEAR(-lc.heat, lc.tau * kW, 1e-12);
}

TEST(ChurningIsoTr14179, SplashLossAt8000rpmInput) {
  Model m("bench");
  auto& c = m.add<ChurningIsoTr14179>("churn");
  // physics.md 6.1 with h_e2 = 20 mm, h_e1 = 0, h_c = 113.613 mm, A_G = 0.06 m2, U_M = 1 m, b = 48 mm:
  //  l_h = 4 * 0.06 / 1 = 0.24 m; C_Sp = (4/3 * 20/113.613)^1.5 * 2 * 0.113613 / 0.24 = 0.107661;
  //  C_1 = 0.063 * 20/10 + 0.0128 * (48/10)^3 = 0.126 + 1.415578 = 1.541578; C_2 = 20/(80*10) + 0.2 = 0.225;
  //  v_t = 94.185 * 0.11109 = 10.46301 m/s; T_H = 0.107661 * 1.541578 * exp(0.225 * 1.046301) = 0.210022 N m;
  //  P = T_H w = 19.7809 W.
  const Local l = evaluate(c, m, kW, kT40);
  EXPECT_NEAR(l.tau, 0.210022, 1e-6);
  EXPECT_NEAR(-l.heat, 19.7809, 1e-4);
  // The printed law has no oil property in it: the same at 80 degC.
  EXPECT_DOUBLE_EQ(evaluate(c, m, kW, kT80).tau, l.tau);

  // The other reading of omega_ref (the pinion, u = 76/25): P = T_H * u w = 60.1339 W, all as torque on this shaft.
  Model m2("bench");
  ChurningIsoTr14179Spec spec;
  spec.omega_ref_ratio = 76.0 / 25.0;
  auto& c2 = m2.add<ChurningIsoTr14179>("churn", spec);
  EXPECT_NEAR(-evaluate(c2, m2, kW, kT40).heat, 60.1339, 1e-3);
}

TEST(SumpGeometry, SegmentAreaAndCylinderFill) {
  const double R = 0.125;
  // Half-filled circle: A = pi R^2 / 2; segment of height R/2: R^2 acos(1/2) - (R/2) sqrt(R^2 - R^2/4)
  //  = R^2 (pi/3 - sqrt(3)/4) = 0.0127825 m2 for R = 0.125.
  EXPECT_NEAR(sump::segment_area(R, R), 0.5 * std::numbers::pi * R * R, 1e-15);
  EXPECT_NEAR(sump::segment_area(R, 0.5 * R), R * R * (std::numbers::pi / 3.0 - std::sqrt(3.0) / 4.0), 1e-15);
  // Inverse: V = L A_seg(R, z) -> z; round trip, and dz/dV = 1 / (L chord) through the dual type.
  const double L = 0.10, z = 0.0733;
  const double V = L * sump::segment_area(R, z);
  EXPECT_NEAR(sump::cylinder_fill_height(V, R, L), z, 1e-12);
  const auto zd = sump::cylinder_fill_height(Dual<1>::seeded(V, 0), Dual<1>(R), Dual<1>(L));
  EXPECT_NEAR(zd.v, z, 1e-12);
  EXPECT_NEAR(zd.d[0], 1.0 / (L * 2.0 * std::sqrt(2.0 * R * z - z * z)), 1e-9);
  // Half full: V = L pi R^2 / 2 -> z = R.
  EXPECT_NEAR(sump::cylinder_fill_height(L * 0.5 * std::numbers::pi * R * R, R, L), R, 1e-12);
}

TEST(SumpGeometry, DerivedDepthGivesTheSameLossAsTheGivenDepth) {
  // Rectangular sump 300 mm x 100 mm, floor 133.6 mm below the wheel axis, 1.2 l:
  //  z = 1.2e-3 / (0.3 * 0.1) = 40 mm, h_e = z - (H - R_t) = 40 - (133.6 - 113.613) = 20.013 mm.
  Model m("bench");
  ChurningChangenetSpec rect;
  rect.immersion = ImmersionSpec::rectangular_sump(1.2e-3, RectangularSump{0.30, 0.10, 0.1336});
  auto& a = m.add<ChurningChangenet>("rect", rect);
  ChurningChangenetSpec given;
  given.immersion = ImmersionSpec::given(0.020013, 1.2e-3);
  auto& b = m.add<ChurningChangenet>("given", given);
  EXPECT_NEAR(evaluate(a, m, kW, kT40).tau, evaluate(b, m, kW, kT40).tau, 1e-12);

  // Cylindrical housing segment R_h = 125 mm, L_h = 100 mm, coaxial with the wheel, 1.2 l: the segment height z
  // solves 0.1 A_seg(0.125, z) = 1.2e-3, and h_e = z - (R_h - R_t).
  ChurningIsoTr14179Spec cyl;
  cyl.immersion = ImmersionSpec::cylindrical_sump(1.2e-3, CylindricalSump{0.125, 0.10, 0.0});
  auto& c = m.add<ChurningIsoTr14179>("cyl", cyl);
  const double z = sump::cylinder_fill_height(1.2e-3, 0.125, 0.10);
  EXPECT_NEAR(0.10 * sump::segment_area(0.125, z), 1.2e-3, 1e-15);
  ChurningIsoTr14179Spec cyl_given;
  cyl_given.immersion = ImmersionSpec::given(z - (0.125 - 0.113613), 1.2e-3);
  auto& d = m.add<ChurningIsoTr14179>("cyl_given", cyl_given);
  EXPECT_NEAR(evaluate(c, m, kW, kT40).tau, evaluate(d, m, kW, kT40).tau, 1e-12);
}

// One operating point of `c` at (w, T) counted in `log`.
void count_at(const Component& c, const Model& m, WarningLog& log, double w, double T, const std::string& where) {
  std::vector<double> y(static_cast<std::size_t>(c.num_slots()));
  y[static_cast<std::size_t>(c.find_port("flange")->slot)] = w;
  y[static_cast<std::size_t>(c.find_port("heat_port")->slot)] = T;
  test::count_local_occasion(c, m, log, y, where);
}

TEST(ChurningChangenet, ValidityWarningsAreCountedPerOperatingPoint) {
  Model m("bench");
  auto& c = m.add<ChurningChangenet>("churn");
  WarningLog log;
  // At 8000 rpm input, 40 degC (physics.md 6.2): Re = 37992 > 36000 and Re_A = 2268 > 2110; the geometric
  // ratio b/h_t0 = 48/6.12 = 7.84 is outside the printed 0.45..1.8 as well. Three warnings, at each of 5 points.
  for (int i = 0; i < 5; ++i) count_at(c, m, log, kW, kT40, "40 degC");
  count_at(c, m, log, kW, kT80, "80 degC");  // Re = 125917, Re_A = 7516: the same two ranges again
  ASSERT_EQ(log.entries().size(), 3u);
  EXPECT_EQ(log.occasions(Occasion::OperatingPoint), 6);
  const WarningEntry* re = test::find_warning(log, "10 < Re < 36000");
  const WarningEntry* re_a = test::find_warning(log, "7 < Re_A < 2110");
  const WarningEntry* bh = test::find_warning(log, "0.45 < b/h_t0 < 1.8");
  ASSERT_TRUE(re && re_a && bh);
  EXPECT_EQ(re->source, "bench.churn");
  EXPECT_EQ(re->count, 6);
  EXPECT_EQ(re_a->count, 6);
  EXPECT_EQ(bh->count, 6);
  EXPECT_EQ(re->first, "40 degC: Re = 37991.6");  // the values at the first occasion
  EXPECT_EQ(re_a->first, "40 degC: Re_A = 2267.86");
  EXPECT_EQ(bh->first, "40 degC: b/h_t0 = 7.84314");
  // Inside every speed-dependent range (w = 20 rad/s: Re = 8068, Fr = 4.63, Re_A = 481.6, Fr_A = 72.5) only the
  // geometric ratio holds.
  count_at(c, m, log, 20.0, kT40, "slow");
  EXPECT_EQ(log.occasions(Occasion::OperatingPoint), 7);
  EXPECT_EQ(re->count, 6);
  EXPECT_EQ(bh->count, 7);
  // Evaluations while the log does not listen (the solver's trial states) do not report.
  log.clear();
  evaluate(c, m, kW, kT40);
  log.count_occasion(Occasion::OperatingPoint, "not listened to");
  EXPECT_TRUE(log.entries().empty());
}

TEST(ChurningChangenet, DualEvaluationsDoNotReport) {
  Model m("bench");
  auto& c = m.add<ChurningChangenet>("churn");
  const int ns = c.num_slots(), nr = c.num_rows();
  std::vector<double> y(static_cast<std::size_t>(ns)), yp(y.size()), J(static_cast<std::size_t>(ns * nr));
  y[static_cast<std::size_t>(c.find_port("flange")->slot)] = kW;
  y[static_cast<std::size_t>(c.find_port("heat_port")->slot)] = kT40;
  WarningLog log;
  {
    const WarningListener listen(m, log);
    c.local_jacobian(0.0, y.data(), yp.data(), m.parameters().data() + c.param_base(), nullptr, 1.0, 0.0, J.data());
  }
  log.count_occasion(Occasion::OperatingPoint, "Jacobian only");
  EXPECT_TRUE(log.entries().empty());
  count_at(c, m, log, kW, kT40, "residual");  // the same state through the double residual does report
  EXPECT_EQ(log.entries().size(), 3u);
}

TEST(ChurningChangenet, NotImmersedGearIsReported) {
  // Rectangular sump whose floor is 100 mm below the tip circle: z = 40 mm < 100 mm, h_e = -60 mm -> floored.
  Model m("bench");
  ChurningChangenetSpec spec;
  spec.immersion = ImmersionSpec::rectangular_sump(1.2e-3, RectangularSump{0.30, 0.10, 0.213613});
  auto& c = m.add<ChurningChangenet>("dry", spec);
  const Local l = evaluate(c, m, kW, kT40);
  WarningLog log;
  EXPECT_TRUE(std::isfinite(l.tau));
  EXPECT_GT(l.tau, 0.0);
  count_at(c, m, log, kW, kT40, "dry");
  const WarningEntry* e = test::find_warning(log, "not immersed");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->count, 1);
  EXPECT_NE(e->first.find("h_e = -0.06"), std::string::npos) << e->first;
}

TEST(ChurningChangenet, TransientRunCountsWarningsPerOutputTime) {
  // The wheel speed steps from 20 rad/s (inside every speed-dependent range, see above) to 94.185 rad/s
  // (Re = 37992 > 36000 at 40 degC) at t = 4.5 s: the Re warning holds at the output times 5, 6, ..., 10 s, 6 of
  // the 11 (0, 1, ..., 10 s); the geometric ratio b/h_t0 = 7.84 at all 11.
  Model m("bench");
  auto& c = m.add<ChurningChangenet>("churn");
  auto& w = m.add<Step>("w", kW - 20.0, 20.0, 4.5, "rad/s");
  auto& drive = m.add<SpeedSource>("drive");
  auto& oil = m.add<FixedTemperature>("oil", kT40);
  m.connect(w.y, drive.w_ref);
  m.connect(drive.flange, c.flange);
  m.connect(oil.port, c.heat_port);
  m.assemble();
  const Result r = TransientSolver(m, TransientOptions{}).simulate(0.0, TransientSolver::grid(0.0, 10.0, 1.0));
  const WarningLog& log = r.warnings;
  ASSERT_EQ(r.num_samples(), 11u);
  EXPECT_EQ(log.occasions(Occasion::OutputTime), 11);
  const WarningEntry* re = test::find_warning(log, "10 < Re < 36000");
  const WarningEntry* bh = test::find_warning(log, "0.45 < b/h_t0 < 1.8");
  ASSERT_TRUE(re && bh);
  EXPECT_EQ(re->occasion, Occasion::OutputTime);
  EXPECT_EQ(re->count, 6);
  EXPECT_EQ(re->first.substr(0, 12), "t = 5 s: Re ");
  EXPECT_EQ(bh->count, 11);
}

TEST(ChurningChangenet, RegimeSwitchIsBlendedContinuously) {
  // Side switch at Re = 2250 (40 degC: w = 2250 * 32e-6 / 0.113613^2 = 5.57797 rad/s). The printed branches
  // jump there from 0.00468 N m (laminar-1, X = 0.01258 >= 8.7e-3) to 0.0519 N m (turbulent): the blend spreads
  // the jump over ln(Re/2250) in [-0.05, 0.05]. Check: no step between neighbouring samples 1e-3 rad/s apart exceeds
  // 2 % of the printed jump, the branches are exact outside the band, and the AD derivative matches differences.
  Model m("bench");
  auto& c = m.add<ChurningChangenet>("churn");
  const double w_c = 2250.0 * 32e-6 / (0.113613 * 0.113613);
  double prev = evaluate(c, m, 0.9 * w_c, kT40).tau, max_step = 0.0;
  for (double w = 0.9 * w_c + 1e-3; w < 1.1 * w_c; w += 1e-3) {
    const double t = evaluate(c, m, w, kT40).tau;
    max_step = std::max(max_step, std::abs(t - prev));
    prev = t;
  }
  EXPECT_LT(max_step, 0.02 * (0.0519444 - 0.0046845));
  for (double w : {0.97 * w_c, 0.99 * w_c, w_c, 1.01 * w_c, 1.04 * w_c}) {
    const double h = 1e-6;
    const double fd = (evaluate(c, m, w + h, kT40).tau - evaluate(c, m, w - h, kT40).tau) / (2.0 * h);
    EXPECT_NEAR(evaluate(c, m, w, kT40).dtau_dw, fd, 1e-6 * std::max(1.0, std::abs(fd))) << "w = " << w;
  }
  // Velex form: 6000 <= Re_c <= 9000 is bridged (w = Re_c nu / (R_p b) = 36.0 .. 54.0 rad/s at 40 degC).
  Model m2("bench");
  ChurningChangenetSpec spec;
  spec.form = ChangenetForm::ChangenetVelex2007;
  auto& v = m2.add<ChurningChangenet>("churn", spec);
  prev = evaluate(v, m2, 35.0, kT40).tau;
  double max_rel = 0.0;
  for (double w = 35.01; w < 55.0; w += 0.01) {
    const double t = evaluate(v, m2, w, kT40).tau;
    max_rel = std::max(max_rel, std::abs(t - prev) / t);
    prev = t;
  }
  EXPECT_LT(max_rel, 5e-3);  // ~ smooth growth (w^2 scaling alone gives 2 * 0.01/35 = 5.7e-4 per step)
}

TEST(Churning, ZeroSpeedIsRegularisedAndTorqueIsOdd) {
  Model m("bench");
  auto& a = m.add<ChurningChangenet>("amesim");
  ChurningChangenetSpec vs;
  vs.form = ChangenetForm::ChangenetVelex2007;
  auto& b = m.add<ChurningChangenet>("velex", vs);
  auto& c = m.add<ChurningIsoTr14179>("iso");
  for (const Component* k : {static_cast<const Component*>(&a), static_cast<const Component*>(&b),
                             static_cast<const Component*>(&c)}) {
    const Local z = evaluate(*k, m, 0.0, kT40);
    EXPECT_EQ(z.tau, 0.0) << k->name();
    EXPECT_TRUE(std::isfinite(z.dtau_dw) && z.dtau_dw > 0.0) << k->name();  // finite slope through w = 0
    for (double w : {1e-9, 0.05, 3.0, kW}) {
      EXPECT_DOUBLE_EQ(evaluate(*k, m, -w, kT40).tau, -evaluate(*k, m, w, kT40).tau) << k->name() << " w = " << w;
    }
  }
}

// Speed source at w_ref, the churning component, oil bath at a fixed temperature; steady state.
template <class Make>
void check_power_balance(Make make) {
  for (double w_ref : {kW, -kW}) {
    Model m("bench");
    auto& w = m.add<Constant>("w_ref", w_ref, "rad/s");
    auto& src = m.add<SpeedSource>("src");
    auto& churn = make(m);
    auto& bath = m.add<FixedTemperature>("oil_bath", kT40);
    m.connect(w.y, src.w_ref);
    m.connect(src.flange, churn.flange);
    m.connect(churn.heat_port, bath.port);
    m.assemble();
    SteadyStateSolver solver(m);
    const auto res = solver.solve(0.0);
    const double tau = res.y[static_cast<std::size_t>(m.index_of("bench.src.tau"))];
    const double q = res.y[static_cast<std::size_t>(m.index_of("bench.oil_bath.Q_flow"))];
    const auto [iw, fw] = m.across("bench.churn.flange.w");
    const double speed = fw * res.y[static_cast<std::size_t>(iw)];
    EXPECT_NEAR(speed, w_ref, 1e-9);
    EXPECT_GT(tau * speed, 0.0);                 // the source drives the loss in both directions
    EXPECT_NEAR(q / (tau * speed), 1.0, 1e-9);   // every watt leaves through the heat port
  }
}

TEST(Churning, PowerBalanceInBothDirections) {
  check_power_balance([](Model& m) -> ChurningChangenet& { return m.add<ChurningChangenet>("churn"); });
  check_power_balance([](Model& m) -> ChurningChangenet& {
    ChurningChangenetSpec s;
    s.form = ChangenetForm::ChangenetVelex2007;
    return m.add<ChurningChangenet>("churn", s);
  });
  check_power_balance([](Model& m) -> ChurningIsoTr14179& { return m.add<ChurningIsoTr14179>("churn"); });
}

}  // namespace
}  // namespace edrive
