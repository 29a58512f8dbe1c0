// Gear mesh loss laws (physics.md 4.3, 5) and the GearPair component on a steady-state bench:
// torque source on the pinion, speed source on the wheel, heat port at a fixed 313.15 K.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "components/losses/gear_pair.h"
#include "components/losses/helical_gear_geometry.h"
#include "components/losses/mesh_loss_niemann.h"
#include "components/losses/mesh_loss_sliding_rolling.h"
#include "components/rotary/speed_source.h"
#include "components/rotary/torque_source.h"
#include "components/signal/constant.h"
#include "components/thermal/fixed_temperature.h"
#include "lib/error.h"
#include "solver/steady_state_solver.h"

namespace edrive {
namespace {

using gear::GearHand;
using gear::GearLossFactorForm;
using gear::HelicalGearPairSpec;

constexpr double kPi = 3.14159265358979323846;
constexpr double kRpm = 2.0 * kPi / 60.0;

// erad2450.md "Gears" with physics.md 3.2's corrections.
HelicalGearPairSpec stage1(double a_mm = 104.0) {
  return {27, 79, 1.86, 18.0, 18.0, 42.0, 39.0, 58.411, 158.08, a_mm, GearHand::Right};
}
HelicalGearPairSpec stage2(double a_mm = 148.0) {
  return {25, 76, 2.72, 18.0, 21.5, 51.0, 48.0, 81.565, 227.226, a_mm, GearHand::Left};
}
HelicalGearPairSpec at_a0(HelicalGearPairSpec spec) {
  spec.a_mm = gear::helical_gear_geometry("a0", spec).a0 * 1e3;
  return spec;
}

// physics.md 4.3 test vector: 100 N m at 8000 rpm into stage 1; stage 2 gets the same power, 100 * 79/27 =
// 292.593 N m at 8000 * 27/79 = 2734.18 rpm. 40 degC, eta = 26.6 mPa s, R_a = 0.5 um, K_A = X_L = 1.
constexpr double kT1 = 100.0, kN1 = 8000.0;
constexpr double kT2 = 100.0 * 79.0 / 27.0, kN2 = 8000.0 * 27.0 / 79.0;
constexpr double kEta40 = 26.6e-3;

// Niemann loss torque referred to the pinion, T_L = T mu_mZ(F_bt = T / r_b1) H_V (physics.md 4.1, 4.3).
double niemann_torque(const gear::HelicalGearPairGeometry<double>& g, GearLossFactorForm form, double T, double w1,
                      double eta = kEta40) {
  const double mu = niemann::mean_friction_coefficient(T / g.r_b1, g.b, 2.0 * w1 * g.rho_1C, g.rho_redC_n, eta,
                                                       niemann::Coefficients<double>{});
  return T * mu * gear::gear_loss_factor(form, g);
}

sliding_rolling::DrivingMesh<double> pinion_driving(const gear::HelicalGearPairGeometry<double>& g, double beta, double T,
                                                    double w1) {
  sliding_rolling::DrivingMesh<double> m;
  m.F_N = T / g.r_b1 / std::cos(g.beta_b);
  m.omega_d = w1;
  m.z_ratio = 1.0 / g.u;
  m.rho_dC = g.rho_1C;
  m.rho_nC = g.rho_2C;
  m.g_f = g.g_a2;
  m.g_r = g.g_a1;
  m.beta = beta;
  m.beta_b = g.beta_b;
  m.b_0 = g.b;
  m.eta_Pa_s = kEta40;
  m.alpha_p_per_Pa = 2.4e-8;  // physics.md 2.3
  return m;
}

// ---------------------------------------------------------------------------------------------------------------
TEST(MeshLossNiemann, TestVectorStage1) {
  // physics.md 4.3, stage 1, a = 104: F_t = 100 / 26.4906 mm = 3774.9 N, F_bt = F_t / cos(19.4138) = 4002.5 N,
  // F_bt/b = 102.63 N/mm, v_SigmaC = 2 * 22.193 * sin(19.4138) = 14.7532 m/s, X_R = 1.1429, mu_mZ = 0.04376,
  // P_VZP = 83775.8 W * mu * H_V = 539.65 W (Ohlendorf 0.14719) / 566.41 W (uniform 0.15449).
  const auto g = gear::helical_gear_geometry("stage1", stage1());
  const double w1 = kN1 * kRpm;
  const double F_t = kT1 / g.r_w1, F_bt = F_t / std::cos(g.alpha_wt);
  EXPECT_NEAR(F_t, 3774.9, 0.05);
  EXPECT_NEAR(F_bt, 4002.5, 0.05);
  EXPECT_NEAR(F_bt / (g.b * 1e3), 102.63, 5e-3);
  const double v_Sigma = 2.0 * w1 * g.r_w1 * std::sin(g.alpha_wt);
  EXPECT_NEAR(v_Sigma, 14.7532, 5e-5);
  EXPECT_NEAR(niemann::roughness_factor(2.2, 0.5e-6, g.rho_redC_n), 1.1429, 5e-5);
  const double mu = niemann::mean_friction_coefficient(F_bt, g.b, v_Sigma, g.rho_redC_n, kEta40, niemann::Coefficients<double>{});
  EXPECT_NEAR(mu, 0.04376, 5e-6);
  const double P_in = kT1 * w1;  // 83775.8 W
  EXPECT_NEAR(P_in, 83775.8, 0.05);
  EXPECT_NEAR(niemann::mesh_power_loss(P_in, mu, gear::gear_loss_factor(GearLossFactorForm::Ohlendorf, g)), 539.65, 5e-3);
  EXPECT_NEAR(niemann::mesh_power_loss(P_in, mu, gear::gear_loss_factor(GearLossFactorForm::Uniform, g)), 566.41, 5e-3);
}

TEST(MeshLossNiemann, TestVectorStage1AtReferenceCentreDistance) {
  // physics.md 4.3, stage 1, a = a0: F_t = 3787.6 N, F_bt = 4002.5 N, v_SigmaC = 14.3017 m/s, X_R = 1.1518,
  // mu = 0.04466, P = 635.96 W (Ohlendorf) / 623.46 W (uniform).
  const auto g = gear::helical_gear_geometry("stage1", at_a0(stage1()));
  const double w1 = kN1 * kRpm;
  EXPECT_NEAR(kT1 / g.r_w1, 3787.6, 0.05);
  EXPECT_NEAR(2.0 * w1 * g.rho_1C, 14.3017, 5e-5);
  EXPECT_NEAR(niemann::roughness_factor(2.2, 0.5e-6, g.rho_redC_n), 1.1518, 5e-5);
  const double mu = niemann::mean_friction_coefficient(kT1 / g.r_b1, g.b, 2.0 * w1 * g.rho_1C, g.rho_redC_n, kEta40,
                                                       niemann::Coefficients<double>{});
  EXPECT_NEAR(mu, 0.04466, 5e-6);
  EXPECT_NEAR(niemann_torque(g, GearLossFactorForm::Ohlendorf, kT1, w1) * w1, 635.96, 0.01);
  EXPECT_NEAR(niemann_torque(g, GearLossFactorForm::Uniform, kT1, w1) * w1, 623.46, 0.01);
}

TEST(MeshLossNiemann, TestVectorStage2) {
  // physics.md 4.3, stage 2, a = 148 (292.593 N m at 2734.18 rpm): F_t = 7987.0 N, F_bt = 8481.1 N,
  // F_bt/b = 176.69 N/mm, v_SigmaC = 7.0555 m/s, X_R = 1.0432, mu = 0.04797, P = 639.18 W / 673.50 W.
  const auto g = gear::helical_gear_geometry("stage2", stage2());
  const double w1 = kN2 * kRpm;
  EXPECT_NEAR(kT2 / g.r_w1, 7987.0, 0.05);
  EXPECT_NEAR(kT2 / g.r_b1, 8481.1, 0.05);
  EXPECT_NEAR(kT2 / g.r_b1 / (g.b * 1e3), 176.69, 5e-3);
  EXPECT_NEAR(2.0 * w1 * g.rho_1C, 7.0555, 5e-5);
  EXPECT_NEAR(niemann::roughness_factor(2.2, 0.5e-6, g.rho_redC_n), 1.0432, 5e-5);
  const double mu = niemann::mean_friction_coefficient(kT2 / g.r_b1, g.b, 2.0 * w1 * g.rho_1C, g.rho_redC_n, kEta40,
                                                       niemann::Coefficients<double>{});
  EXPECT_NEAR(mu, 0.04797, 5e-6);
  EXPECT_NEAR(niemann_torque(g, GearLossFactorForm::Ohlendorf, kT2, w1) * w1, 639.18, 5e-3);
  EXPECT_NEAR(niemann_torque(g, GearLossFactorForm::Uniform, kT2, w1) * w1, 673.50, 5e-3);
}

TEST(MeshLossNiemann, SpeedFloorAndFrictionCap) {
  niemann::Coefficients<double> c;
  c.mu_max = 1e3;  // cap out of the way for the floor check
  // v_SigmaC = 0 behaves as v_min = 0.5 m/s: floor (0^8 + 0.5^8)^(1/8) = 0.5, while v = 0.5 itself is floored to
  // 0.5 * 2^(1/8); mu ~ v^-0.2 -> mu(0) = mu(0.5) * 2^(0.2/8).
  EXPECT_NEAR(niemann::mean_friction_coefficient(4000.0, 0.039, 0.0, 6.8655e-3, kEta40, c),
              niemann::mean_friction_coefficient(4000.0, 0.039, 0.5, 6.8655e-3, kEta40, c) * std::pow(2.0, 0.2 / 8.0), 1e-15);
  // Far above the floor the smooth floor is the identity to < 1e-12 (14.75 m/s: (0.5/14.75)^8/8 = 2e-13).
  EXPECT_NEAR(smath::smooth_floor(14.7532, 0.5), 14.7532, 1e-11);
  c.mu_max = 0.2;
  // The cap: an extreme load at low speed would give mu >> 0.2; the smooth cap keeps it below 0.2.
  const double mu_hi = niemann::mean_friction_coefficient(1e9, 0.039, 0.0, 6.8655e-3, kEta40, c);
  EXPECT_LT(mu_hi, 0.2);
  EXPECT_GT(mu_hi, 0.199);
}

// ---------------------------------------------------------------------------------------------------------------
TEST(MeshLossSlidingRolling, PointValuesStage1) {
  // physics.md 5 test vector, stage 1, a = 104: F_nu = F_N cos(beta)/b_0 = 102.1 N/mm, X_eq(C) = 6.8655 mm,
  // e_h(C) = 0.7783 um, F_r(C) = 2.873 N; at A (s = -g_a2): V_g = 4.825 m/s, V_r = 12.386 m/s, f_g = 0.02777.
  const auto g = gear::helical_gear_geometry("stage1", stage1());
  const auto m = pinion_driving(g, 18.0 * kPi / 180.0, kT1, kN1 * kRpm);
  const sliding_rolling::Coefficients<double> c;
  EXPECT_NEAR(m.F_N, 4187.4, 0.05);  // physics.md 4.3 table
  EXPECT_NEAR(sliding_rolling::load_per_contact_length(m) * 1e-3, 102.1, 0.05);
  EXPECT_NEAR(sliding_rolling::effective_modulus(210e9, 0.3), 230.77e9, 0.005e9);
  const auto C = sliding_rolling::contact_point(m, 0.0, c);
  EXPECT_NEAR(C.X_eq * 1e3, 6.8655, 5e-5);
  EXPECT_NEAR(C.e_h * 1e6, 0.7783, 5e-5);
  EXPECT_NEAR(C.F_r, 2.873, 5e-4);
  EXPECT_NEAR(C.V_r, 14.7532, 5e-5);  // 2 v_t sin(alpha_wt) at C
  const auto A = sliding_rolling::contact_point(m, -g.g_a2, c);
  EXPECT_NEAR(A.V_g, 4.825, 5e-4);
  EXPECT_NEAR(A.V_r, 12.386, 5e-4);
  EXPECT_NEAR(A.f_g, 0.02777, 5e-6);
}

TEST(MeshLossSlidingRolling, PointValuesStage2AndReferenceCentreDistance) {
  // physics.md 5: stage 1 a0: X_eq(C) 6.6554 mm, e_h 0.7515 um, F_r 2.773 N, at A 5.712 / 11.500 m/s, f_g 0.02766;
  // stage 2 a = 148: F_nu 175.4 N/mm, X_eq 9.8916 mm, e_h 0.5065 um, F_r 2.352 N, at A 2.370 / 5.859, f_g 0.04294.
  const sliding_rolling::Coefficients<double> c;
  {
    const auto g = gear::helical_gear_geometry("stage1", at_a0(stage1()));
    const auto m = pinion_driving(g, 18.0 * kPi / 180.0, kT1, kN1 * kRpm);
    const auto C = sliding_rolling::contact_point(m, 0.0, c);
    EXPECT_NEAR(C.X_eq * 1e3, 6.6554, 5e-5);
    EXPECT_NEAR(C.e_h * 1e6, 0.7515, 5e-5);
    EXPECT_NEAR(C.F_r, 2.773, 5e-4);
    const auto A = sliding_rolling::contact_point(m, -g.g_a2, c);
    EXPECT_NEAR(A.V_g, 5.712, 5e-4);
    EXPECT_NEAR(A.V_r, 11.500, 5e-4);
    EXPECT_NEAR(A.f_g, 0.02766, 5e-6);
  }
  {
    const auto g = gear::helical_gear_geometry("stage2", stage2());
    const auto m = pinion_driving(g, 21.5 * kPi / 180.0, kT2, kN2 * kRpm);
    EXPECT_NEAR(sliding_rolling::load_per_contact_length(m) * 1e-3, 175.4, 0.05);
    const auto C = sliding_rolling::contact_point(m, 0.0, c);
    EXPECT_NEAR(C.X_eq * 1e3, 9.8916, 5e-5);
    EXPECT_NEAR(C.e_h * 1e6, 0.5065, 5e-5);
    EXPECT_NEAR(C.F_r, 2.352, 5e-4);
    const auto A = sliding_rolling::contact_point(m, -g.g_a2, c);
    EXPECT_NEAR(A.V_g, 2.370, 5e-4);
    EXPECT_NEAR(A.V_r, 5.859, 5e-4);
    EXPECT_NEAR(A.f_g, 0.04294, 5e-6);
  }
}

TEST(MeshLossSlidingRolling, PathAveragesMatchTheTestVector) {
  // physics.md 5 (4000-point midpoint rule): P_g / P_r = 342.29 / 46.55 W (stage 1, a = 104), 371.74 / 42.68 W
  // (stage 1, a0), 579.21 / 18.50 W (stage 2). The required agreement is 0.5 %; 2 x 8 Gauss points give 0.002 %
  // against the unrounded midpoint values; tested to 0.05 % (the printed 18.50 is itself 0.023 % off 18.4958).
  struct Case {
    HelicalGearPairSpec spec;
    double beta_deg, T, n, P_g, P_r;
  };
  for (const Case& k : {Case{stage1(), 18.0, kT1, kN1, 342.29, 46.55}, Case{at_a0(stage1()), 18.0, kT1, kN1, 371.74, 42.68},
                        Case{stage2(), 21.5, kT2, kN2, 579.21, 18.50}}) {
    const auto g = gear::helical_gear_geometry("stage", k.spec);
    const double w1 = k.n * kRpm;
    const auto L = sliding_rolling::mesh_loss(pinion_driving(g, k.beta_deg * kPi / 180.0, k.T, w1), {});
    EXPECT_NEAR(L.T_sliding * w1 / k.P_g, 1.0, 5e-4) << "a = " << k.spec.a_mm;
    EXPECT_NEAR(L.T_rolling * w1 / k.P_r, 1.0, 5e-4) << "a = " << k.spec.a_mm;
  }
}

TEST(MeshLossSlidingRolling, GeneratorRoleGivesTheSamePathAverage) {
  // With the wheel driving (g_f = g_a1, omega_d = omega_2, z_d/z_n = u) the contact positions are mirrored and the
  // gears exchanged: V_g, V_r and X_eq are the same functions of position, so for the same F_N the path average is
  // the same power, and the torque on the wheel is u times the pinion-referred torque.
  const auto g = gear::helical_gear_geometry("stage1", stage1());
  const double w1 = kN1 * kRpm;
  const auto mp = pinion_driving(g, 18.0 * kPi / 180.0, kT1, w1);
  auto mw = mp;
  mw.omega_d = w1 / g.u;
  mw.z_ratio = g.u;
  mw.rho_dC = g.rho_2C;
  mw.rho_nC = g.rho_1C;
  mw.g_f = g.g_a1;
  mw.g_r = g.g_a2;
  const auto Lp = sliding_rolling::mesh_loss(mp, {});
  const auto Lw = sliding_rolling::mesh_loss(mw, {});
  EXPECT_NEAR(Lw.T_sliding * mw.omega_d, Lp.T_sliding * w1, 1e-10 * Lp.T_sliding * w1);
  EXPECT_NEAR(Lw.T_rolling * mw.omega_d, Lp.T_rolling * w1, 1e-10 * Lp.T_rolling * w1);
  // At the first contact point A (s = -g_f) the wheel-driving mesh touches at the pinion tip: V_r there equals
  // the pinion-driving V_r at E (s = +g_a1).
  EXPECT_NEAR(sliding_rolling::contact_point(mw, -g.g_a1, {}).V_r, sliding_rolling::contact_point(mp, g.g_a1, {}).V_r, 1e-9);
}

TEST(MeshLossSlidingRolling, Guards) {
  const sliding_rolling::Coefficients<double> c;
  // Argument < 1 (here 1e-3): log10 < 0 -> the guard keeps f_g >= 0 (softplus, ~ 1e-4 * exp(-381) = 0).
  const double big = 1e3;
  const double f_low = sliding_rolling::benedict_kelley(0.02966 * 1e-3 * big * 1.0, 1.0, big, 1.0, c);  // arg = 1e-3
  EXPECT_GE(f_low, 0.0);
  EXPECT_LT(f_low, 1e-12);
  // Argument 10^40: 0.0127 * 40 = 0.508 -> capped smoothly below f_max = 0.2.
  const double f_high = sliding_rolling::benedict_kelley(1e40 / 0.02966, 1.0, 1.0, 1.0, c);
  EXPECT_LT(f_high, 0.2);
  EXPECT_GT(f_high, 0.199);
  // Moderate argument: plain Benedict-Kelley (0.0127 log10(1e3) = 0.0381), less the cap's (0.0381/0.2)^8/8 = 2.2e-7.
  EXPECT_NEAR(sliding_rolling::benedict_kelley(1e3 / 0.02966, 1.0, 1.0, 1.0, c),
              0.0381 * std::pow(1.0 + std::pow(0.0381 / 0.2, 8.0), -1.0 / 8.0), 1e-15);
  // Zero load: finite losses (rolling from the floored film, no sliding).
  const auto g = gear::helical_gear_geometry("stage1", stage1());
  const auto L = sliding_rolling::mesh_loss(pinion_driving(g, 18.0 * kPi / 180.0, 0.0, 837.758), c);
  EXPECT_DOUBLE_EQ(L.T_sliding, 0.0);
  EXPECT_TRUE(std::isfinite(L.T_rolling));
  EXPECT_GT(L.T_rolling, 0.0);
}

// ---------------------------------------------------------------------------------------------------------------
// Bench: Constant -> TorqueSource on the pinion, Constant -> SpeedSource on the wheel, heat port -> 313.15 K.
struct Bench {
  Bench(const HelicalGearPairSpec& spec, MeshLossMethod method, GearLossFactorForm form, double T_pinion_N_m,
        double n_pinion_rpm, double T_oil_K = 313.15)
      : m("bench") {
    // The speed source is added first so that the wheel speed names the kinematic cluster's unknown: w_b = w_ref then
    // holds exactly. (Named the other way, w_b = y / u cannot always hit w_ref to the last bit, and the steady-state
    // Newton, which needs a sufficient decrease below a 1e-14 residual, cycles at that rounding floor; see the report.)
    auto& w = m.add<Constant>("w", n_pinion_rpm * kRpm * spec.z1 / spec.z2, "rad/s");
    auto& w_src = m.add<SpeedSource>("w_src");
    GearPairOptions o;
    o.H_V_form = form;
    mesh = &m.add<GearPair>("mesh", spec, method, o);
    auto& T = m.add<Constant>("T", T_pinion_N_m, "N.m");
    auto& src = m.add<TorqueSource>("src");
    auto& oil = m.add<FixedTemperature>("oil", T_oil_K);
    m.connect(T.y, src.tau);
    m.connect(src.flange, mesh->flange_a);
    m.connect(w.y, w_src.w_ref);
    m.connect(w_src.flange, mesh->flange_b);
    m.connect(mesh->heat_port, oil.port);
    m.assemble();
    SteadyStateSolver solver(m);
    res = solver.solve(0.0);
  }
  double y(const std::string& name) const { return res.y[static_cast<std::size_t>(m.index_of(name))]; }
  double across(const std::string& name) const {
    const auto [i, f] = m.across(name);
    return f * res.y[static_cast<std::size_t>(i)];
  }
  double w_a() const { return across("bench.mesh.flange_a.w"); }
  double w_b() const { return across("bench.mesh.flange_b.w"); }
  double heat() const { return y("bench.oil.Q_flow"); }
  // Power delivered by the two sources: torque source T w_a, speed source tau w_b (it applies tau to its flange).
  double power_in() const { return y("bench.T.y") * w_a() + y("bench.w_src.tau") * w_b(); }

  Model m;
  GearPair* mesh = nullptr;
  SteadyStateResult res;
};

TEST(GearPair, NiemannBenchReproducesTheTestVector) {
  // physics.md 4.3 at the bench: motor mode (pinion drives), the tooth load comes from the pinion torque exactly as
  // in the test vector (F_bt = tau_a / r_b1 = F_t / cos(alpha_wt)), so the only differences are the smooth
  // regularisations (|tau| tanh, tanh(w/w_eps), the v and mu clamps): < 1e-6 relative. Had the load been taken from
  // the output (wheel) torque, it would be low by the loss fraction mu H_V = 0.64 % (P -0.77 %).
  struct Case {
    HelicalGearPairSpec spec;
    GearLossFactorForm form;
    double T, n, P;
  };
  for (const Case& k : {Case{stage1(), GearLossFactorForm::Ohlendorf, kT1, kN1, 539.65},
                        Case{stage1(), GearLossFactorForm::Uniform, kT1, kN1, 566.41},
                        Case{at_a0(stage1()), GearLossFactorForm::Ohlendorf, kT1, kN1, 635.96},
                        Case{at_a0(stage1()), GearLossFactorForm::Uniform, kT1, kN1, 623.46},
                        Case{stage2(), GearLossFactorForm::Ohlendorf, kT2, kN2, 639.18},
                        Case{stage2(), GearLossFactorForm::Uniform, kT2, kN2, 673.50}}) {
    SCOPED_TRACE(gear::to_string(k.form) + " a = " + std::to_string(k.spec.a_mm));
    Bench b(k.spec, MeshLossMethod::Niemann, k.form, k.T, k.n);
    EXPECT_FALSE(b.res.used_transient_fallback);
    EXPECT_NEAR(b.heat(), k.P, 0.01) << gear::to_string(k.form) << " a = " << k.spec.a_mm;
    // The same, without the physics.md rounding: the pure law at the bench's speed and torque.
    const auto g = gear::helical_gear_geometry("s", k.spec);
    EXPECT_NEAR(b.heat() / (niemann_torque(g, k.form, k.T, k.n * kRpm) * k.n * kRpm), 1.0, 1e-6);
    EXPECT_NEAR(b.y("bench.mesh.tau_a"), k.T, 1e-9 * k.T);
    EXPECT_NEAR(b.power_in() / b.heat(), 1.0, 1e-9);
  }
}

TEST(GearPair, SlidingRollingBenchReproducesTheTestVector) {
  // physics.md 5: P_g + P_r = 342.29 + 46.55 = 388.84 W (stage 1, a = 104), 579.21 + 18.50 = 597.71 W (stage 2);
  // required within 0.5 %.
  {
    Bench b(stage1(), MeshLossMethod::SlidingRolling, GearLossFactorForm::RigidSharing, kT1, kN1);
    EXPECT_NEAR(b.heat() / 388.84, 1.0, 5e-4);
    EXPECT_NEAR(b.power_in() / b.heat(), 1.0, 1e-9);
  }
  {
    Bench b(stage2(), MeshLossMethod::SlidingRolling, GearLossFactorForm::RigidSharing, kT2, kN2);
    EXPECT_NEAR(b.heat() / 597.71, 1.0, 5e-4);
    EXPECT_NEAR(b.power_in() / b.heat(), 1.0, 1e-9);
  }
}

TEST(GearPair, KinematicsAndDefaultLossFactor) {
  // w_a = u w_b with u = 79/27; the default H_V is the exact rigid sharing (physics.md 4.2 recommends it for
  // eps_1 > 1): 83775.8 W * 0.043763 * 0.145962 = 535.14 W.
  Bench b(stage1(), MeshLossMethod::Niemann, GearLossFactorForm::RigidSharing, kT1, kN1);
  EXPECT_EQ(b.mesh->H_V_form(), GearLossFactorForm::RigidSharing);
  EXPECT_NEAR(b.w_a(), kN1 * kRpm, 1e-9);  // 837.758 rad/s
  EXPECT_NEAR(b.w_a() / b.w_b(), 79.0 / 27.0, 1e-12);
  EXPECT_NEAR(b.heat(), 535.14, 0.01);
  // One speed unknown for both shafts: w_a and w_b refer to the same unknown.
  EXPECT_EQ(b.m.across("bench.mesh.flange_a.w").first, b.m.across("bench.mesh.flange_b.w").first);
}

TEST(GearPair, GeneratorModeTakesTheLoadFromTheWheel) {
  // Coast: the pinion is braked with 100 N m, the wheel driven at 2734.18 rpm; power enters at the wheel.
  // The driving torque referred to the pinion is T_d = |tau_b|/u = 100 + T_L(T_d); the component takes one
  // fixed-point step T_d = 100 + T_L(100) = 100.6442 N m and the loss T_L(T_d) w_1.
  const auto g = gear::helical_gear_geometry("stage1", stage1());
  const double w1 = kN1 * kRpm;
  const auto form = GearLossFactorForm::Ohlendorf;
  const double T_d = kT1 + niemann_torque(g, form, kT1, w1);
  const double P_expected = niemann_torque(g, form, T_d, w1) * w1;
  double T_exact = kT1;
  for (int i = 0; i < 50; ++i) T_exact = kT1 + niemann_torque(g, form, T_exact, w1);
  const double P_exact = niemann_torque(g, form, T_exact, w1) * w1;
  EXPECT_NEAR(P_expected / P_exact, 1.0, 1e-4);  // one step: relative error ~ (mu H_V)^2

  Bench b(stage1(), MeshLossMethod::Niemann, form, -kT1, kN1);
  EXPECT_NEAR(b.heat(), P_expected, 1e-6 * P_expected);
  // ~ 539.65 * (1 + 1.2 * 0.0064) = 543.8 W: more than in motor mode, since the wheel carries the higher torque.
  EXPECT_NEAR(b.heat(), 543.8, 0.2);
  EXPECT_GT(b.heat(), 539.65);
  // Torques: tau_a = -100 (braking), wheel torque tau_b = u (100 + T_loss) > 0 (power in at the wheel), supplied by
  // the speed source.
  EXPECT_NEAR(b.y("bench.mesh.tau_a"), -kT1, 1e-9 * kT1);
  EXPECT_NEAR(b.y("bench.w_src.tau"), g.u * (kT1 + P_expected / w1), 1e-6);
  EXPECT_NEAR(b.power_in() / b.heat(), 1.0, 1e-9);

  // Sliding + rolling in generator mode: the same law in the wheel's frame with the wheel-side load.
  Bench s(stage1(), MeshLossMethod::SlidingRolling, form, -kT1, kN1);
  const auto T_sr = [&](double T) {
    const auto L = sliding_rolling::mesh_loss(pinion_driving(g, 18.0 * kPi / 180.0, T, w1), {});
    return L.T_sliding + L.T_rolling;
  };
  EXPECT_NEAR(s.heat(), T_sr(kT1 + T_sr(kT1)) * w1, 1e-6 * s.heat());
  // Independent anchor by hand from physics.md 5 (stage 1, a = 104, 100 N m, 8000 rpm): P_g + P_r = 342.29 + 46.55
  // = 388.84 W, T_L(100) = 388.84 / 837.758 = 0.46415 N m, so the driving load is T_d = 100.46415 N m
  // (eps = 0.0046415). P_g ~ F_N f_g with f_g = 0.0127 log10(0.02966 F_nu / ...): d f_g / d ln F = 0.0127 / ln 10
  // = 0.0055155, at f_g ~ 0.028 (0.02777 at A): P_g x (1 + eps (1 + 0.0055155 / 0.028)) = 342.29 x 1.005556
  // = 344.19 W; P_r ~ F_r ~ e_h ~ F_nu^-0.13: 46.55 x (1 - 0.13 eps) = 46.52 W. Sum 390.71 W (f_g 0.025..0.030
  // moves it by < 0.1 W).
  std::printf("[ generator, sliding + rolling ] heat %.3f W (hand 390.71 W)\n", s.heat());
  EXPECT_NEAR(s.heat(), 390.71, 0.4);
  EXPECT_NEAR(s.power_in() / s.heat(), 1.0, 1e-9);
}

TEST(GearPair, PowerBalanceInAllFourQuadrants) {
  // tau_a w_a + tau_b w_b = P_loss = heat out, to rounding, for motor/generator and both rotation directions.
  for (const auto method : {MeshLossMethod::Niemann, MeshLossMethod::SlidingRolling}) {
    for (const double T : {kT1, -kT1}) {
      for (const double n : {kN1, -kN1, 200.0}) {
        Bench b(stage1(), method, GearLossFactorForm::RigidSharing, T, n);
        EXPECT_GT(b.heat(), 0.0);
        EXPECT_NEAR(b.power_in() / b.heat(), 1.0, 1e-9) << to_string(method) << " T = " << T << " n = " << n;
        // The loss opposes the motion: with the rotation reversed the loss is the same (symmetric law).
        if (n == -kN1) {
          Bench fwd(stage1(), method, GearLossFactorForm::RigidSharing, -T, kN1);
          EXPECT_NEAR(b.heat() / fwd.heat(), 1.0, 1e-9);
        }
      }
    }
  }
}

TEST(GearPair, MeshForcesAtTheTestVector) {
  // Stage 1, a = 104, motor, 100 N m, Ohlendorf (P_loss = 539.654 W, T_loss = 539.654/837.758 = 0.644164 N m).
  //   pinion: F_t1 = 100 / 0.0264906 = 3774.929 N, F_r1 = F_t1 tan(19.4138) = 3774.929 * 0.352427 = 1330.386 N,
  //           F_a1 = +F_t1 tan(beta_w) (right hand), tan(beta_w) = tan(17.0911)/cos(19.4138) = 0.326007 -> 1230.653 N
  //   wheel:  tau_b = u (T_loss - 100) = 2.925926 * (-99.355836) = -290.7078 N m, F_t2 = tau_b / 0.0775094 = -3750.612 N
  //           (drives the wheel), F_r2 = |F_t2| tan(alpha_wt) = 1321.816 N, F_a2 = -h_1 F_t2 tan(beta_w) = +1222.726 N
  //           (left hand along the wheel's own axis, which points opposite to the pinion's: equal and opposite thrust).
  Bench b(stage1(), MeshLossMethod::Niemann, GearLossFactorForm::Ohlendorf, kT1, kN1);
  EXPECT_NEAR(b.y("bench.mesh.F_t1"), 3774.929, 1e-3);
  EXPECT_NEAR(b.y("bench.mesh.F_r1"), 1330.386, 1e-3);
  EXPECT_NEAR(b.y("bench.mesh.F_a1"), 1230.653, 1e-3);
  EXPECT_NEAR(b.y("bench.mesh.F_t2"), -3750.612, 1e-3);
  EXPECT_NEAR(b.y("bench.mesh.F_r2"), 1321.816, 1e-3);
  EXPECT_NEAR(b.y("bench.mesh.F_a2"), 1222.726, 1e-3);
  // The speed source balances the wheel: its torque equals tau_b (it absorbs the output power).
  EXPECT_NEAR(b.y("bench.w_src.tau"), -290.7078, 1e-4);

  // Left-hand pinion (stage 2) reverses the axial force; generator mode reverses the tangential ones.
  Bench c(stage2(), MeshLossMethod::Niemann, GearLossFactorForm::Ohlendorf, -kT2, kN2);
  const auto g2 = gear::helical_gear_geometry("stage2", stage2());
  EXPECT_NEAR(c.y("bench.mesh.F_t1"), -kT2 / g2.r_w1, 1e-6);
  EXPECT_NEAR(c.y("bench.mesh.F_a1"), -1.0 * (-kT2 / g2.r_w1) * std::tan(g2.beta_w), 1e-6);
  EXPECT_GT(c.y("bench.mesh.F_r1"), 0.0);
  EXPECT_GT(c.y("bench.mesh.F_t2"), 0.0);
}

TEST(GearPair, OilTemperatureFromTheHeatPort) {
  // At 80 degC eta = 7.705 mPa s (physics.md 2.2, BOT350M3 with a_rho = 9.742e-4): mu_mZ ~ eta^-0.05, so
  // P(80)/P(40) = (7.705/26.6)^-0.05 = 1.0639 (all else equal).
  Bench hot(stage1(), MeshLossMethod::Niemann, GearLossFactorForm::Ohlendorf, kT1, kN1, 353.15);
  Bench cold(stage1(), MeshLossMethod::Niemann, GearLossFactorForm::Ohlendorf, kT1, kN1, 313.15);
  EXPECT_NEAR(hot.heat() / cold.heat(), std::pow(7.705 / 26.6, -0.05), 2e-5);
}

// The gear pair's validity warnings at the bench's steady state (one operating point).
std::vector<WarningEntry> warnings_at(Bench& b) {
  Workspace ws = b.m.make_workspace();
  b.m.count_warning_occasion(ws, Occasion::OperatingPoint, [] { return std::string("p"); }, 0.0, b.res.y.data());
  return ws.warning_log().entries();
}

TEST(GearPair, WarnsWhereTheStatedValidityOfItsLawsDoesNotHold) {
  // physics.md 3.3, stage 1 at a = 104 mm: eps_1 = 1.08684 > 1, eps_2 = 0.73831, eps_alpha = 1.82515: Ohlendorf's
  // H_V (valid for eps_1, eps_2 <= 1, physics.md 4.2) is used outside its range; the rigid-sharing form is not.
  Bench ohlendorf(stage1(), MeshLossMethod::Niemann, GearLossFactorForm::Ohlendorf, kT1, kN1);
  const auto w = warnings_at(ohlendorf);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].source, "bench.mesh");
  EXPECT_NE(w[0].message.find("Ohlendorf"), std::string::npos);
  EXPECT_EQ(w[0].first, "p: eps_alpha = 1.825, eps_1 = 1.087, eps_2 = 0.7383");
  Bench rigid(stage1(), MeshLossMethod::Niemann, GearLossFactorForm::RigidSharing, kT1, kN1);
  EXPECT_TRUE(warnings_at(rigid).empty());
  // 160 degC: above the property clamp 150 degC (and the lubricant's fit range, physics.md 2.1, which the clamped
  // temperature no longer violates).
  Bench hot(stage1(), MeshLossMethod::Niemann, GearLossFactorForm::RigidSharing, kT1, kN1, 433.15);
  const auto h = warnings_at(hot);
  ASSERT_EQ(h.size(), 1u);
  EXPECT_EQ(h[0].first, "p: T = 160.0 degC");
  // physics.md 4.3: v_SigmaC = 2 w_a rho_1C floored at 0.5 m/s; rho_1C = 8.8052 mm, so below w_a = 28.39 rad/s
  // (271 rpm). 200 rpm: v_SigmaC = 2 * 20.944 * 0.0088052 = 0.369 m/s; 300 rpm: 0.553 m/s, inside.
  Bench slow(stage1(), MeshLossMethod::Niemann, GearLossFactorForm::RigidSharing, kT1, 200.0);
  const auto s = warnings_at(slow);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].first, "p: v_SigmaC = 0.369 m/s");
  Bench faster(stage1(), MeshLossMethod::Niemann, GearLossFactorForm::RigidSharing, kT1, 300.0);
  EXPECT_TRUE(warnings_at(faster).empty());
}

TEST(GearPair, PublishedCentreDistanceIsRejectedNamingTheComponent) {
  Model m("bench");
  try {
    m.add<GearPair>("stage1", stage1(90.0));
    FAIL() << "expected a ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("bench.stage1"), std::string::npos) << e.what();
  }
}

TEST(GearPair, ParametersAreNamedWithTheirUnits) {
  // Geometry in the data-sheet units (mm, deg; converted to SI in the residual), coefficients as in physics.md.
  Model m("bench");
  auto& mesh = m.add<GearPair>("mesh", stage1());
  EXPECT_EQ(m.parameters().value("bench.mesh.a"), 104.0);
  EXPECT_EQ(m.parameters().info(m.parameters().index_of("bench.mesh.a")).unit, "mm");
  EXPECT_EQ(m.parameters().value("bench.mesh.m_n"), 1.86);
  EXPECT_EQ(m.parameters().value("bench.mesh.beta"), 18.0);
  EXPECT_NEAR(m.parameters().value("bench.mesh.R_a"), 0.5, 1e-15);
  EXPECT_NEAR(m.parameters().value("bench.mesh.mu_0"), 0.045, 1e-15);
  EXPECT_NEAR(m.parameters().value("bench.mesh.oil.nu40"), 32.0, 1e-15);
  // The geometry follows the parameters (e.g. for a centre-distance study).
  m.parameters().set("bench.mesh.a", at_a0(stage1()).a_mm);
  EXPECT_NEAR(mesh.geometry().x_sum, 0.0, 1e-9);
  EXPECT_THROW(m.parameters().set("bench.mesh.K_A", -1.0), ModelError);
}

}  // namespace
}  // namespace edrive
