// Radial shaft seal after ISO/TR 14179-2 (components/losses/seal_iso_tr14179.h) against physics.md 8.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "components/losses/seal_iso_tr14179.h"
#include "components/rotary/speed_source.h"
#include "components/signal/constant.h"
#include "lib/error.h"
#include "lib/model.h"
#include "solver/steady_state_solver.h"

namespace edrive {
namespace {

constexpr double kPi = 3.14159265358979323846;
double rad_s(double n_rpm) { return n_rpm * kPi / 30.0; }

// Seals on speed sources (heat ports to the implicit sinks), solved at steady state.
struct SealRig {
  struct Seal {
    std::string name;
    double d_sh_mm, n_rpm;
    SealContact contact = SealContact::ContactLip;
  };
  explicit SealRig(const std::vector<Seal>& seals) : m("rig"), list(seals) {
    for (const auto& s : seals) {
      auto& w = m.add<Constant>("w_" + s.name, rad_s(s.n_rpm), "rad/s");
      auto& src = m.add<SpeedSource>("src_" + s.name);
      auto& seal = m.add<SealIsoTr14179>(s.name, s.d_sh_mm * 1e-3, s.contact);
      m.connect(w.y, src.w_ref);
      m.connect(src.flange, seal.flange);
    }
    m.assemble();
    SteadyStateSolver solver(m);
    y = solver.solve(0.0).y;
  }
  double value(const std::string& n) const { return m.value_of(n, y.data()); }
  double torque(const std::string& seal) const { return value("rig.src_" + seal + ".tau"); }
  double heat(const std::string& seal) const { return value("rig." + seal + ".heat_port_sink.Q_flow"); }
  double speed(const std::string& seal) const {
    const auto [i, f] = m.across("rig." + seal + ".flange.w");
    return f * y[static_cast<std::size_t>(i)];
  }
  Model m;
  std::vector<Seal> list;
  std::vector<double> y;
};

TEST(SealIsoTr14179, TorqueAndPowerOfTheEradSealsAt8000rpmInput) {
  // physics.md 8: T = 7.69e-6 * 60/(2 pi) * d^2 = 7.3434e-5 d^2 [N m], P = 7.69e-6 d^2 n [W]:
  //   S01 d 38, 8000 rpm: T = 0.10604 N m, P = 7.69e-6 * 1444 * 8000 = 88.835 W
  //   S02 d 34, 8000 rpm: T = 0.08489 N m, P = 7.69e-6 * 1156 * 8000 = 71.117 W
  //   S31, S32 d 40, 899.40 rpm: T = 0.11749 N m, P = 7.69e-6 * 1600 * 899.40 = 11.066 W each
  //   sum 182.08 W.
  // The tanh(w/w_eps) factor is 1 - 2 exp(-2 w/w_eps): at 94.19 rad/s (899.40 rpm) and w_eps = 0.1 rad/s
  // that is exp(-1884), below double precision, so the regularisation does not change these numbers at all.
  SealRig rig({{"S01", 38, 8000.0}, {"S02", 34, 8000.0}, {"S31", 40, 899.40}, {"S32", 40, 899.40}});
  EXPECT_NEAR(rig.torque("S01"), 0.10604, 5e-6);
  EXPECT_NEAR(rig.torque("S02"), 0.08489, 5e-6);
  EXPECT_NEAR(rig.torque("S31"), 0.11749, 5e-6);
  EXPECT_NEAR(rig.torque("S32"), 0.11749, 5e-6);
  EXPECT_NEAR(rig.heat("S01"), 88.835, 5e-4);
  EXPECT_NEAR(rig.heat("S02"), 71.117, 5e-4);
  EXPECT_NEAR(rig.heat("S31"), 11.066, 5e-4);
  EXPECT_NEAR(rig.heat("S32"), 11.066, 5e-4);
  EXPECT_NEAR(rig.heat("S01") + rig.heat("S02") + rig.heat("S31") + rig.heat("S32"), 182.08, 5e-3);
  // Exactly the constant torque: 7.69e-6 * 60/(2 pi) * 38^2.
  EXPECT_DOUBLE_EQ(rig.torque("S01"), 7.69e-6 * 30.0 / kPi * 38.0 * 38.0);
}

TEST(SealIsoTr14179, PowerBalanceInBothRotationDirections) {
  // Mechanical power tau w into the seal equals the heat flow out of its heat port, to 1e-9, for either sign
  // of w; the torque has the sign of w (it opposes rotation).
  for (const double n : {8000.0, -8000.0, 3.0, -0.5}) {
    SealRig rig({{"S01", 38, n}});
    const double P_mech = rig.torque("S01") * rig.speed("S01");
    EXPECT_NEAR(rig.speed("S01"), rad_s(n), 1e-9 * std::abs(rad_s(n)));
    EXPECT_GT(P_mech, 0.0);
    EXPECT_GT(rig.torque("S01") * n, 0.0);
    EXPECT_NEAR(rig.heat("S01") / P_mech, 1.0, 1e-9) << n;
  }
}

TEST(SealIsoTr14179, ContactlessSealHasNoLoss) {
  // ISO/TR 14179-2 (physics.md 8): contactless seals lose nothing.
  SealRig rig({{"S01", 38, 8000.0, SealContact::Contactless}});
  EXPECT_EQ(rig.torque("S01"), 0.0);
  EXPECT_EQ(rig.heat("S01"), 0.0);
  EXPECT_FALSE(rig.m.parameters().contains("rig.S01.c_P"));
}

TEST(SealIsoTr14179, ZeroSpeedRegularisation) {
  // T(w) = T_VD tanh(w / w_eps): 0 at w = 0 with the finite slope T_VD / w_eps = 0.10604 / 0.1 N m s/rad
  // (S01), odd in w, 76 % of T_VD at w = w_eps (tanh 1 = 0.76159).
  Model m("zero");
  const auto& seal = m.add<SealIsoTr14179>("S01", 0.038);
  const double* p = m.parameters().data() + seal.param_base();
  const int ns = seal.num_slots(), nr = seal.num_rows();
  const double T_VD = 7.69e-6 * 30.0 / kPi * 38.0 * 38.0;
  auto eval = [&](double w, double* dT_dw) {
    std::vector<double> y(static_cast<std::size_t>(ns), 313.15), yp(y.size()), r(static_cast<std::size_t>(nr));
    y[static_cast<std::size_t>(seal.flange.slot)] = w;
    seal.local_residual(0.0, y.data(), yp.data(), p, nullptr, r.data());
    std::vector<double> J(static_cast<std::size_t>(ns * nr));
    seal.local_jacobian(0.0, y.data(), yp.data(), p, nullptr, 1.0, 0.0, J.data());
    if (dT_dw) *dT_dw = J[static_cast<std::size_t>(seal.flange.row * ns + seal.flange.slot)];
    return r[static_cast<std::size_t>(seal.flange.row)];
  };
  double slope = 0.0;
  EXPECT_EQ(eval(0.0, &slope), 0.0);
  EXPECT_NEAR(slope, T_VD / 0.1, 1e-12);
  EXPECT_NEAR(eval(0.1, nullptr), T_VD * std::tanh(1.0), 1e-15);
  EXPECT_NEAR(eval(-0.1, nullptr), -T_VD * std::tanh(1.0), 1e-15);
  EXPECT_NEAR(eval(1.0, nullptr) / T_VD, std::tanh(10.0), 1e-15);  // 1 - 4e-9 at 10 w_eps
}

TEST(SealIsoTr14179, ConstantIsAParameter) {
  // Doubling c_P doubles the loss: P = c_P d^2 n, S02 at 8000 rpm with 2 * 7.69e-6 -> 142.234 W.
  Model m("p");
  auto& w = m.add<Constant>("w", rad_s(8000.0), "rad/s");
  auto& src = m.add<SpeedSource>("src");
  auto& seal = m.add<SealIsoTr14179>("S02", 0.034, SealContact::ContactLip, 2.0 * 7.69e-6);
  m.connect(w.y, src.w_ref);
  m.connect(src.flange, seal.flange);
  m.assemble();
  SteadyStateSolver solver(m);
  const auto y = solver.solve(0.0).y;
  EXPECT_NEAR(m.value_of("p.S02.heat_port_sink.Q_flow", y.data()), 142.234, 1e-3);
  EXPECT_THROW(m.parameters().set("p.S02.d_sh", -0.01), ModelError);
}

}  // namespace
}  // namespace edrive
