// Schaeffler/Palmgren rolling bearing (components/losses/bearing_schaeffler.h) against physics.md 7.1-7.3.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "components/losses/bearing_geometry.h"
#include "components/losses/bearing_schaeffler.h"
#include "components/lubricant/lubricant_presets.h"
#include "components/rotary/speed_source.h"
#include "components/signal/constant.h"
#include "components/thermal/fixed_temperature.h"
#include "lib/error.h"
#include "lib/model.h"
#include "solver/steady_state_solver.h"

namespace edrive {
namespace {

using bearing::M0_Nmm;
using bearing::M1_Nmm;
using bearing::rad_s_from_rpm;

// Shaft speeds at 8000 rpm input (physics.md 7.3): input 8000, intermediate 8000/(79/27) = 2734.18,
// output 8000/8.89481 = 899.40 rpm.
constexpr double kInput = 8000.0, kInter = 2734.18, kOutput = 899.40;
constexpr double kT40 = 313.15, kT80 = 353.15;

// One eRAD2450 bearing (erad2450.md "Bearings"; f_0, f_1 from physics.md 7.2(a), column grease / oil bath).
struct EradBearing {
  const char* name;
  BearingType type;
  double d_mm, D_mm, C0_N, f0, f1, n_rpm;
  bool grease;
  double M0_per_f0_40, M0_per_f0_80;  // physics.md 7.3 [N mm]
};

const std::array<EradBearing, 9> kBox = {{
    {"B01", BearingType::DeepGrooveBall, 45, 75, 14600, 1.1, 0.0007, kInput, true, 160.41, 57.26},  // 6009-2RS
    {"B02", BearingType::DeepGrooveBall, 45, 75, 14600, 1.1, 0.0007, kInput, true, 160.41, 57.26},
    {"B11", BearingType::CylindricalRoller, 30, 62, 37500, 2.0, 0.00030, kInput, false, 39.24, 17.65},  // NU206
    {"B12", BearingType::DeepGrooveBall, 40, 90, 25000, 2.3, 0.0009, kInput, false, 110.72, 49.81},     // 6308
    {"B21", BearingType::TaperedRoller, 55, 90, 118000, 4.5, 0.0004, kInter, false, 75.10, 33.79},      // 32011-X
    {"B22", BearingType::TaperedRoller, 55, 90, 118000, 4.5, 0.0004, kInter, false, 75.10, 33.79},
    {"B31", BearingType::TaperedRoller, 55, 90, 118000, 4.5, 0.0004, kOutput, false, 35.79, 16.10},
    {"B32", BearingType::TaperedRoller, 55, 90, 118000, 4.5, 0.0004, kOutput, false, 35.79, 16.10},
    {"B33", BearingType::DeepGrooveBall, 40, 68, 11500, 1.1, 0.0007, kOutput, true, 27.24, 9.72},  // 6008-2RS-C4
}};

LubricantSpec lube_of(const EradBearing& b) { return b.grease ? lubricants::norlith_stm3() : lubricants::bot350m3(); }

double nu_at(const EradBearing& b, double T_K) {
  const LubricantSpec s = lube_of(b);
  return lubricant::kinematic_viscosity_mm2_s(T_K, s.nu40_mm2_s, s.nu100_mm2_s, s.walther_c);
}

BearingSchaefflerSpec spec_of(const EradBearing& b) {
  BearingSchaefflerSpec s;
  s.d_bore_m = b.d_mm * 1e-3;
  s.D_outer_m = b.D_mm * 1e-3;
  s.C0_N = b.C0_N;
  s.f0 = b.f0;
  s.f1 = b.f1;
  s.Y = 1.48;  // 32011-X (physics.md 7.1)
  return s;
}

// The component's torque at its default smoothing, by the helper API (what the component must reproduce):
// M0 with the nu n floor smoothed by nu_n_eps = 20, M1 with the max() rules smoothed by F_eps = 1 N.
double component_M_Nmm(const EradBearing& b, double nu, double n_rpm, double Fr, double Fa) {
  const double dM = 0.5 * (b.d_mm + b.D_mm);
  return M0_Nmm<double>(b.f0, nu, n_rpm, dM, 160.0, 20.0) + M1_Nmm<double>(b.type, b.f1, Fr, Fa, dM, b.C0_N, 1.48, 1.0);
}

// Direct evaluation of a bearing's residual rows at a local state (flange torque row, heat-port row).
struct LocalEval {
  double torque = 0.0, heat = 0.0;  // flow into the flange [N m], flow into the heat port [W]
  double dtorque_dw = 0.0;          // exact (dual-number) derivative of the flange row
};
LocalEval evaluate(const Model& m, const BearingSchaeffler& b, double w, double Fr, double Fa, double T_K) {
  const int ns = b.num_slots();
  std::vector<double> y(static_cast<std::size_t>(ns)), yp(y.size()), r(static_cast<std::size_t>(b.num_rows()));
  y[static_cast<std::size_t>(b.flange.slot)] = w;
  y[static_cast<std::size_t>(b.load.radial.slot)] = Fr;
  y[static_cast<std::size_t>(b.load.axial.slot)] = Fa;
  y[static_cast<std::size_t>(b.heat_port.slot)] = T_K;
  const double* p = m.parameters().data() + b.param_base();
  b.local_residual(0.0, y.data(), yp.data(), p, nullptr, r.data());
  std::vector<double> J(static_cast<std::size_t>(ns * b.num_rows()));
  b.local_jacobian(0.0, y.data(), yp.data(), p, nullptr, 1.0, 0.0, J.data());
  LocalEval e;
  e.torque = r[static_cast<std::size_t>(b.flange.row)];
  e.heat = r[static_cast<std::size_t>(b.heat_port.row)];
  e.dtorque_dw = J[static_cast<std::size_t>(b.flange.row * ns + b.flange.slot)];
  return e;
}

TEST(BearingSchaeffler, M0OverF0OfEveryEradBearingAt40And80degC) {
  // physics.md 7.3: M0/f0 = (nu n)^(2/3) d_M^3 1e-7, e.g. B01: nu = 80 (grease base oil), n = 8000,
  // (640000)^(2/3) = 7426.5, d_M = (45 + 75)/2 = 60 -> 7426.5 * 216000 * 1e-7 = 160.41 N mm.
  // At 80 degC nu_oil = 9.655, nu_grease = 17.06 mm2/s (physics.md 2.1).
  for (const auto& b : kBox) {
    const double dM = 0.5 * (b.d_mm + b.D_mm);
    EXPECT_NEAR(M0_Nmm(1.0, nu_at(b, kT40), b.n_rpm, dM), b.M0_per_f0_40, 0.005) << b.name;
    EXPECT_NEAR(M0_Nmm(1.0, nu_at(b, kT80), b.n_rpm, dM), b.M0_per_f0_80, 0.005) << b.name;
    // All these points are far above the nu n switch: catalogue branch = continuous variant.
    EXPECT_DOUBLE_EQ(M0_Nmm(1.0, nu_at(b, kT80), b.n_rpm, dM), bearing::M0_catalogue_Nmm(1.0, nu_at(b, kT80), b.n_rpm, dM));
    // The default smoothing (nu_n_eps = 20) changes M0 by < 2e-6 relative there: eps^2 / (4 (nu n - 2023.9))
    // / (nu n) * 2/3, worst case B31 at 80 degC (nu n = 8684): 400 / 26640 / 8684 * 2/3 = 1.2e-6.
    EXPECT_NEAR(M0_Nmm<double>(1.0, nu_at(b, kT80), b.n_rpm, dM, 160.0, 20.0) / M0_Nmm(1.0, nu_at(b, kT80), b.n_rpm, dM),
                1.0, 2e-6)
        << b.name;
  }
}

TEST(BearingSchaeffler, NuNSwitchIsContinuousAndExactOutsideItsBand) {
  // Catalogue eq. 2.34 below nu n = 2000: M0 = f0 160 d_M^3 1e-7; the continuous form max((nu n)^(2/3), 160)
  // is identical there, identical above nu n = 160^1.5 = 2023.9, and at most 160/158.74 - 1 = 0.8 % high
  // in between. d_M = 65 mm, f0 = 2.3: f0 160 d_M^3 1e-7 = 2.3 * 160 * 274625 * 1e-7 = 10.106 N mm.
  const double dM = 65.0, nu = 32.0;
  EXPECT_NEAR(M0_Nmm(2.3, nu, 1000.0 / nu, dM), 10.106, 5e-4);
  EXPECT_DOUBLE_EQ(M0_Nmm(2.3, nu, 1000.0 / nu, dM), bearing::M0_catalogue_Nmm(2.3, nu, 1000.0 / nu, dM));
  EXPECT_DOUBLE_EQ(M0_Nmm(2.3, nu, 3000.0 / nu, dM), bearing::M0_catalogue_Nmm(2.3, nu, 3000.0 / nu, dM));
  EXPECT_NEAR(M0_Nmm(2.3, nu, 0.0, dM), 10.106, 5e-4);  // standstill: the constant branch, finite
  // In the band, nu n = 2010: 160 instead of 2010^(2/3) = 159.27, i.e. 0.46 % high.
  const double n_band = 2010.0 / nu;
  const double in_band = M0_Nmm(2.3, nu, n_band, dM) / bearing::M0_catalogue_Nmm(2.3, nu, n_band, dM);
  EXPECT_NEAR(in_band, 160.0 / std::pow(nu * n_band, 2.0 / 3.0), 1e-12);
  EXPECT_NEAR(in_band, 1.0046, 1e-4);
  EXPECT_LT(in_band, 160.0 / std::pow(2000.0, 2.0 / 3.0));  // the worst case, 1.0079, just above 2000
  // Smoothed (nu_n_eps = 20): at the corner nu n = 2023.9 the argument is 2023.9 + 10, so M0 is
  // (1 + 10/2023.9)^(2/3) = 1.0033 times the exact value.
  const double corner = std::pow(160.0, 1.5) / nu;
  EXPECT_NEAR(M0_Nmm<double>(2.3, nu, corner, dM, 160.0, 20.0) / M0_Nmm(2.3, nu, corner, dM),
              std::pow(1.0 + 10.0 / std::pow(160.0, 1.5), 2.0 / 3.0), 1e-9);
}

TEST(BearingSchaeffler, P1RulesPerTypeWithFloorAndSwitch) {
  using bearing::equivalent_load_P1_N;
  const double Y = 1.48;
  // Deep groove ball: P1 = max(3.3 Fa - 0.1 Fr, Fr) (physics.md 7.1).
  EXPECT_NEAR(equivalent_load_P1_N(BearingType::DeepGrooveBall, 3000.0, 0.0, Y), 3000.0, 1e-9);     // pure radial
  EXPECT_NEAR(equivalent_load_P1_N(BearingType::DeepGrooveBall, 3000.0, 500.0, Y), 3000.0, 1e-9);   // 1350 < Fr: floor
  EXPECT_NEAR(equivalent_load_P1_N(BearingType::DeepGrooveBall, 1000.0, 2000.0, Y), 6500.0, 1e-9);  // 6600 - 100
  EXPECT_NEAR(equivalent_load_P1_N(BearingType::DeepGrooveBall, 0.0, 1000.0, Y), 3300.0, 1e-9);     // pure axial
  // Switch at Fa/Fr = 1.1/3.3 = 1/3: 3.3 * 1000 - 0.1 * 3000 = 3000 = Fr.
  EXPECT_NEAR(equivalent_load_P1_N(BearingType::DeepGrooveBall, 3000.0, 1000.0, Y), 3000.0, 1e-9);
  EXPECT_NEAR(equivalent_load_P1_N(BearingType::DeepGrooveBall, 3000.0, 1100.0, Y), 3330.0, 1e-9);  // 3630 - 300
  // Cylindrical roller: M1 uses Fr only.
  EXPECT_NEAR(equivalent_load_P1_N(BearingType::CylindricalRoller, 4000.0, 900.0, Y), 4000.0, 1e-9);
  // Tapered single: P1 = max(2 Y Fa, Fr), switch at Fa/Fr = 1/(2 Y) = 0.33784 (physics.md 7.1, 32011-X).
  const double e = 1.0 / (2.0 * Y);
  EXPECT_NEAR(e, 0.33784, 1e-5);
  EXPECT_NEAR(equivalent_load_P1_N(BearingType::TaperedRoller, 5000.0, 1000.0, Y), 5000.0, 1e-9);  // 2960 < Fr
  EXPECT_NEAR(equivalent_load_P1_N(BearingType::TaperedRoller, 5000.0, 3000.0, Y), 8880.0, 1e-9);  // 2.96 * 3000
  EXPECT_NEAR(equivalent_load_P1_N(BearingType::TaperedRoller, 1000.0, 0.99 * e * 1000.0, Y), 1000.0, 1e-9);
  EXPECT_NEAR(equivalent_load_P1_N(BearingType::TaperedRoller, 1000.0, 1.01 * e * 1000.0, Y), 1010.0, 1e-9);
  // Tapered pair (DB/DF/DT at one location): max(1.21 Y Fa, Fr): 1.21 * 1.48 * 3000 = 5372.4.
  EXPECT_NEAR(equivalent_load_P1_N(BearingType::TaperedRollerPair, 5000.0, 3000.0, Y), 5372.4, 1e-9);
  EXPECT_NEAR(equivalent_load_P1_N(BearingType::TaperedRollerPair, 5000.0, 2000.0, Y), 5000.0, 1e-9);  // 3581.6
  // Smooth rules (F_eps = 1 N, the component's default): +eps/2 = 0.5 N at the switch, and
  // eps^2/(4 |a - b|) = 1/(4 * 2040) = 1.2e-4 N at 2960 vs 5000.
  EXPECT_NEAR(equivalent_load_P1_N(BearingType::TaperedRoller, 1000.0, e * 1000.0, Y, 1.0), 1000.5, 1e-9);
  EXPECT_NEAR(equivalent_load_P1_N(BearingType::TaperedRoller, 5000.0, 1000.0, Y, 1.0), 5000.0, 2e-4);
  EXPECT_NEAR(equivalent_load_P1_N(BearingType::DeepGrooveBall, 3000.0, 1000.0, Y, 1.0), 3000.5, 1e-9);
  // Static load of the DGBB f1 law: P0 = max(0.6 Fr + 0.5 Fa, Fr): 600 + 1000 = 1600 for (1000, 2000).
  EXPECT_DOUBLE_EQ(bearing::static_load_P0_N(1000.0, 2000.0), 1600.0);
  EXPECT_DOUBLE_EQ(bearing::static_load_P0_N(3000.0, 500.0), 3000.0);  // 2050 < Fr: floor
}

TEST(BearingSchaeffler, M1PerTypeByHand) {
  // Deep groove ball 6308 (d_M = 65 mm, C0 = 25 kN, z = 0.0009), Fr = 3000 N, Fa = 500 N:
  //   P1 = max(1650 - 300, 3000) = 3000, P0 = max(1800 + 250, 3000) = 3000,
  //   f1 = 0.0009 sqrt(3000/25000) = 3.117691e-4, M1 = 3.117691e-4 * 3000 * 65 = 60.795 N mm.
  EXPECT_NEAR(M1_Nmm(BearingType::DeepGrooveBall, 0.0009, 3000.0, 500.0, 65.0, 25000.0, 0.0), 60.795, 1e-3);
  // Axial-dominated, Fr = 1000 N, Fa = 2000 N: P1 = 6500, P0 = 1600, f1 = 0.0009 sqrt(0.064) = 2.276840e-4,
  //   M1 = 2.276840e-4 * 6500 * 65 = 96.197 N mm.
  EXPECT_NEAR(M1_Nmm(BearingType::DeepGrooveBall, 0.0009, 1000.0, 2000.0, 65.0, 25000.0, 0.0), 96.197, 1e-3);
  // Cylindrical roller NU206 (d_M = 46, f1 = 0.0003), Fr = 4000 N: M1 = 0.0003 * 4000 * 46 = 55.2 N mm, Fa ignored.
  EXPECT_NEAR(M1_Nmm(BearingType::CylindricalRoller, 0.0003, 4000.0, 900.0, 46.0, 37500.0, 0.0), 55.2, 1e-9);
  // Tapered 32011-X (d_M = 72.5, f1 = 0.0004, Y = 1.48), Fr = 5000 N:
  //   Fa = 3000: P1 = 2.96 * 3000 = 8880, M1 = 0.0004 * 8880 * 72.5 = 257.52 N mm;
  //   Fa = 1000: P1 = Fr = 5000, M1 = 0.0004 * 5000 * 72.5 = 145.0 N mm.
  EXPECT_NEAR(M1_Nmm(BearingType::TaperedRoller, 0.0004, 5000.0, 3000.0, 72.5, 118000.0, 1.48), 257.52, 1e-9);
  EXPECT_NEAR(M1_Nmm(BearingType::TaperedRoller, 0.0004, 5000.0, 1000.0, 72.5, 118000.0, 1.48), 145.0, 1e-9);
}

// Nine bearings on speed sources, all heat ports on one sump at fixed temperature: the no-load loss of the box.
struct NoLoadBox {
  explicit NoLoadBox(double T_K) : m("box") {
    auto& zero = m.add<Constant>("zero", 0.0, "N");
    auto& sump = m.add<FixedTemperature>("sump", T_K);
    for (const auto& b : kBox) {
      const std::string n = b.name;
      auto& w = m.add<Constant>("w_" + n, rad_s_from_rpm(b.n_rpm), "rad/s");
      auto& src = m.add<SpeedSource>("src_" + n);
      auto& brg = m.add<BearingSchaeffler>(n, b.type, spec_of(b), lube_of(b));
      m.connect(w.y, src.w_ref);
      m.connect(src.flange, brg.flange);
      m.connect(zero.y, brg.load.radial);
      m.connect(zero.y, brg.load.axial);
      m.connect(sump.port, brg.heat_port);
    }
    m.assemble();
    SteadyStateSolver solver(m);
    y = solver.solve(0.0).y;
  }
  double value(const std::string& name) const { return y[static_cast<std::size_t>(m.index_of(name))]; }
  double mechanical_power() const {
    double P = 0.0;
    for (const auto& b : kBox) P += value("box.src_" + std::string(b.name) + ".tau") * rad_s_from_rpm(b.n_rpm);
    return P;
  }
  Model m;
  std::vector<double> y;
};

void check_no_load_box(double T_K, double table_sum_W) {
  // Reference by the helper API: catalogue M0 (no smoothing) with column (a) f0, and the component's own
  // smoothing (nu_n_eps = 20, F_eps = 1 N; at zero load the smooth max gives P1 = 0.5 N, i.e. M1 = 0.0145 N mm
  // per tapered bearing, 0.011 W for the box).
  double P_catalogue = 0.0, P_component = 0.0;
  for (const auto& b : kBox) {
    const double dM = 0.5 * (b.d_mm + b.D_mm), nu = nu_at(b, T_K);
    P_catalogue += bearing::power_W(bearing::M0_catalogue_Nmm(b.f0, nu, b.n_rpm, dM), b.n_rpm);
    P_component += bearing::power_W(component_M_Nmm(b, nu, b.n_rpm, 0.0, 0.0), b.n_rpm);
  }
  EXPECT_NEAR(P_catalogue, table_sum_W, 0.05);  // physics.md 7.3 prints the sum to 0.1 W
  EXPECT_NEAR(P_component - P_catalogue, 0.011, 0.002);
  NoLoadBox box(T_K);
  const double P_mech = box.mechanical_power();
  const double Q = box.value("box.sump.Q_flow");
  EXPECT_NEAR(P_mech / P_component, 1.0, 1e-9);
  EXPECT_NEAR(Q / P_mech, 1.0, 1e-9);  // every watt leaves through the heat ports
}

TEST(BearingSchaeffler, NoLoadLossOfTheBoxAt40degC) {
  // physics.md 7.3, f0 column (a): 2 x 147.83 + 65.75 + 213.34 + 2 x 96.77 + 2 x 15.17 + 2.82 = 801.4 W
  // (unrounded 801.445 W).
  check_no_load_box(kT40, 801.4);
}

TEST(BearingSchaeffler, NoLoadLossOfTheBoxAt80degC) {
  // physics.md 7.3: 2 x 52.76 + 29.58 + 95.97 + 2 x 43.53 + 2 x 6.82 + 1.01 = 332.8 W (unrounded 332.799 W).
  check_no_load_box(kT80, 332.8);
}

// One bearing on a speed source with constant loads; heat port left to the implicit sink (313.15 K) or on a
// fixed temperature.
struct Rig {
  Rig(const EradBearing& b, double w, double Fr, double Fa, double T_K = 0.0) : m("rig") {
    auto& wc = m.add<Constant>("w", w, "rad/s");
    auto& fr = m.add<Constant>("Fr", Fr, "N");
    auto& fa = m.add<Constant>("Fa", Fa, "N");
    auto& src = m.add<SpeedSource>("src");
    auto& brg = m.add<BearingSchaeffler>("B", b.type, spec_of(b), lube_of(b));
    m.connect(wc.y, src.w_ref);
    m.connect(src.flange, brg.flange);
    m.connect(fr.y, brg.load.radial);
    m.connect(fa.y, brg.load.axial);
    if (T_K > 0.0) {
      auto& fix = m.add<FixedTemperature>("oil", T_K);
      m.connect(fix.port, brg.heat_port);
      heat_name = "rig.oil.Q_flow";
    }
    m.assemble();
    SteadyStateSolver solver(m);
    const auto res = solver.solve(0.0);
    y = res.y;
    const auto [iw, fw] = m.across("rig.B.flange.w");
    speed = fw * y[static_cast<std::size_t>(iw)];
    tau = y[static_cast<std::size_t>(m.index_of("rig.src.tau"))];
    heat = m.value_of(heat_name, y.data());
  }
  Model m;
  std::vector<double> y;
  std::string heat_name = "rig.B.heat_port_sink.Q_flow";
  double speed = 0.0, tau = 0.0, heat = 0.0;
};

TEST(BearingSchaeffler, PowerBalanceInBothRotationDirections) {
  // B12 (6308, oil) at +-8000 rpm with Fr = 3000 N and an axial force of either sign (magnitude 500 N):
  // M = f0 M0 + M1 = 2.3 * 110.72 + 60.795 = 315.45 N mm at 40 degC; the source supplies the loss torque
  // (sign of w), the mechanical power tau w is > 0 and leaves entirely through the heat port.
  const EradBearing& b12 = kBox[3];
  const double w = rad_s_from_rpm(kInput);
  const double M_expected = component_M_Nmm(b12, 32.0, kInput, 3000.0, 500.0);
  EXPECT_NEAR(M_expected, 2.3 * 110.7219 + 60.795, 0.01);
  for (const double dir : {1.0, -1.0}) {
    for (const double Fa : {500.0, -500.0}) {
      Rig rig(b12, dir * w, 3000.0, Fa);
      EXPECT_NEAR(rig.speed, dir * w, 1e-9 * w);
      EXPECT_NEAR(rig.tau, dir * M_expected * 1e-3, 1e-9 * M_expected * 1e-3) << "dir " << dir << ", Fa " << Fa;
      const double P_mech = rig.tau * rig.speed;
      EXPECT_GT(P_mech, 0.0);
      EXPECT_NEAR(rig.heat / P_mech, 1.0, 1e-9) << "dir " << dir;
    }
  }
}

TEST(BearingSchaeffler, HeatPortTemperatureSetsTheViscosity) {
  // B31 (tapered, oil) at 899.40 rpm, no load, heat port on 80 degC oil: nu = 9.655 mm2/s,
  // M0 = 4.5 * 16.10 = 72.45 N mm (physics.md 7.3) -> P0 = 6.82 W; at the implicit 40 degC sink 15.17 W.
  const EradBearing& b31 = kBox[6];
  const double w = rad_s_from_rpm(kOutput);
  Rig hot(b31, w, 0.0, 0.0, kT80);
  // (+ 0.0014 W of M1 from the zero-load smoothing, P1 = F_eps/2: 0.0004 * 0.5 * 72.5 = 0.0145 N mm.)
  EXPECT_NEAR(hot.heat, 6.82, 0.01);
  EXPECT_NEAR(hot.heat / bearing::power_W(component_M_Nmm(b31, nu_at(b31, kT80), kOutput, 0.0, 0.0), kOutput), 1.0, 1e-9);
  Rig warm(b31, w, 0.0, 0.0);
  EXPECT_NEAR(warm.heat, 15.17, 0.01);
}

TEST(BearingSchaeffler, ZeroSpeedRegularisation) {
  // T(w) = M(|w|) 1e-3 tanh(w / w_eps), w_eps = 0.1 rad/s: T(0) = 0, dT/dw(0) = M(0) 1e-3 / w_eps (finite),
  // T(-w) = -T(w), and at 10 w_eps T = M tanh(10) (1 - 4e-9 of the full torque).
  Model m("zero");
  const EradBearing& b12 = kBox[3];
  const auto& brg = m.add<BearingSchaeffler>("B", b12.type, spec_of(b12), lube_of(b12));
  const double Fr = 3000.0, Fa = 500.0;
  // M(0): nu n = 0 -> the floor, smoothed: 0.5 (2023.9 + sqrt(2023.9^2 + 20^2)) = 2023.95 -> 160.003;
  // M0 = 2.3 * 160.003 * 65^3 * 1e-7 = 10.106 N mm, plus M1 = 60.795 N mm.
  const double M_zero = component_M_Nmm(b12, 32.0, 0.0, Fr, Fa);
  EXPECT_NEAR(M_zero, 10.106 + 60.795, 2e-3);
  const LocalEval at0 = evaluate(m, brg, 0.0, Fr, Fa, kT40);
  EXPECT_EQ(at0.torque, 0.0);
  EXPECT_EQ(at0.heat, 0.0);
  EXPECT_TRUE(std::isfinite(at0.dtorque_dw));
  EXPECT_NEAR(at0.dtorque_dw, M_zero * 1e-3 / 0.1, 1e-9);
  for (const double w : {1e-4, 1e-2, 0.05, 1.0}) {
    const LocalEval p = evaluate(m, brg, w, Fr, Fa, kT40), n = evaluate(m, brg, -w, Fr, Fa, kT40);
    EXPECT_NEAR(p.torque, -n.torque, 1e-15);  // odd in w
    EXPECT_GT(p.torque, 0.0);
    EXPECT_NEAR(p.heat, -p.torque * w, 1e-15);  // heat leaves (flow into the port is negative)
    EXPECT_TRUE(std::isfinite(p.dtorque_dw));
  }
  EXPECT_NEAR(evaluate(m, brg, 1e-4, Fr, Fa, kT40).torque, M_zero * 1e-3 * std::tanh(1e-3), 1e-9);
  EXPECT_NEAR(evaluate(m, brg, 1.0, Fr, Fa, kT40).torque / (component_M_Nmm(b12, 32.0, 30.0 / bearing::kPi, Fr, Fa) * 1e-3),
              std::tanh(10.0), 1e-10);
  // Standstill with an extremely cold (even non-physical) heat-port state stays finite: T_min guard.
  const LocalEval cold = evaluate(m, brg, 1.0, Fr, Fa, -100.0);
  EXPECT_TRUE(std::isfinite(cold.torque));
  EXPECT_TRUE(std::isfinite(cold.dtorque_dw));
}

TEST(BearingSchaeffler, AdJacobianMatchesFiniteDifferencesForEveryType) {
  // Every type and lubricant (the registry's generic check covers the deep groove ball bearing only):
  // d(rows)/d(slots) by dual numbers vs central differences, at states with either sign of w and F,
  // near the P1 switch and in the low-speed floor.
  Model m("jac");
  std::vector<const BearingSchaeffler*> bearings;
  bearings.push_back(&m.add<BearingSchaeffler>("dgbb", BearingType::DeepGrooveBall, spec_of(kBox[0]), lubricants::norlith_stm3()));
  bearings.push_back(&m.add<BearingSchaeffler>("cyl", BearingType::CylindricalRoller, spec_of(kBox[2]), lubricants::bot350m3()));
  bearings.push_back(&m.add<BearingSchaeffler>("tap", BearingType::TaperedRoller, spec_of(kBox[4]), lubricants::bot350m3()));
  bearings.push_back(&m.add<BearingSchaeffler>("pair", BearingType::TaperedRollerPair, spec_of(kBox[4]), lubricants::bot350m3()));
  const std::vector<std::array<double, 4>> states = {
      {837.8, 3000.0, 500.0, 313.15}, {-837.8, -3000.0, 1200.0, 353.15}, {0.3, 1000.0, 337.0, 290.0},
      {-0.05, -20.0, -5.0, 400.0},   {2.0, 0.0, 0.0, 313.15},            {95.0, 5000.0, -3000.0, 340.0}};
  for (const BearingSchaeffler* b : bearings) {
    const int ns = b->num_slots(), nr = b->num_rows();
    const double* p = m.parameters().data() + b->param_base();
    for (const auto& s : states) {
      std::vector<double> y(static_cast<std::size_t>(ns)), yp(y.size());
      y[static_cast<std::size_t>(b->flange.slot)] = s[0];
      y[static_cast<std::size_t>(b->load.radial.slot)] = s[1];
      y[static_cast<std::size_t>(b->load.axial.slot)] = s[2];
      y[static_cast<std::size_t>(b->heat_port.slot)] = s[3];
      std::vector<double> J(static_cast<std::size_t>(ns * nr)), rp(static_cast<std::size_t>(nr)), rm(rp.size());
      b->local_jacobian(0.0, y.data(), yp.data(), p, nullptr, 1.0, 0.0, J.data());
      for (int k = 0; k < ns; ++k) {
        const double h = 1e-6 * std::max(1.0, std::abs(y[static_cast<std::size_t>(k)]));
        auto yy = y;
        yy[static_cast<std::size_t>(k)] += h;
        b->local_residual(0.0, yy.data(), yp.data(), p, nullptr, rp.data());
        yy[static_cast<std::size_t>(k)] -= 2.0 * h;
        b->local_residual(0.0, yy.data(), yp.data(), p, nullptr, rm.data());
        for (int i = 0; i < nr; ++i) {
          const double fd = (rp[static_cast<std::size_t>(i)] - rm[static_cast<std::size_t>(i)]) / (2.0 * h);
          const double ad = J[static_cast<std::size_t>(i * ns + k)];
          EXPECT_NEAR(ad, fd, 1e-6 * std::max(1.0, std::abs(fd))) << b->name() << " row " << i << " slot " << k;
        }
      }
    }
  }
}

TEST(BearingSchaeffler, InvalidParametersThrowNamingComponentAndParameter) {
  Model m("bad");
  BearingSchaefflerSpec s;
  s.D_outer_m = 0.030;  // smaller than the 40 mm bore
  try {
    m.add<BearingSchaeffler>("B12", BearingType::DeepGrooveBall, s, lubricants::bot350m3());
    FAIL() << "expected a ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.B12"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'D'"), std::string::npos) << e.what();
  }
  BearingSchaefflerSpec neg;
  neg.f0 = -1.0;
  try {
    m.add<BearingSchaeffler>("B13", BearingType::TaperedRoller, neg, lubricants::bot350m3());
    FAIL() << "expected a ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.B13"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'f0'"), std::string::npos) << e.what();
  }
}

TEST(BearingSchaeffler, ParametersDeclaredPerType) {
  // C0 only where the f1 law uses it (deep groove ball), Y only for tapered roller bearings.
  Model m("p");
  m.add<BearingSchaeffler>("dgbb", BearingType::DeepGrooveBall, BearingSchaefflerSpec{}, lubricants::bot350m3());
  m.add<BearingSchaeffler>("tap", BearingType::TaperedRoller, BearingSchaefflerSpec{}, lubricants::bot350m3());
  m.add<BearingSchaeffler>("cyl", BearingType::CylindricalRoller, BearingSchaefflerSpec{}, lubricants::bot350m3());
  EXPECT_TRUE(m.parameters().contains("p.dgbb.C0"));
  EXPECT_FALSE(m.parameters().contains("p.dgbb.Y"));
  EXPECT_TRUE(m.parameters().contains("p.tap.Y"));
  EXPECT_FALSE(m.parameters().contains("p.tap.C0"));
  EXPECT_FALSE(m.parameters().contains("p.cyl.C0"));
  EXPECT_FALSE(m.parameters().contains("p.cyl.Y"));
  EXPECT_TRUE(m.parameters().contains("p.cyl.oil.nu40"));
}

}  // namespace
}  // namespace edrive
