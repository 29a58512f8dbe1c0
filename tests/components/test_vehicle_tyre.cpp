// Tyre: magic-formula force at a given slip (hand calculation), steady driving against the body's road load
// with the power balance T w = P_slip + P_road, sign symmetry.
#include <gtest/gtest.h>

#include <cmath>

#include "components/rotary/torque_source.h"
#include "components/signal/constant.h"
#include "components/vehicle/tyre.h"
#include "components/vehicle/vehicle_body.h"
#include "solver/steady_state_solver.h"

namespace edrive {
namespace {

// Evaluates the tyre's output equations at a state (v, w): the output rows are y_out - value, so with the
// output unknowns at 0 the residual is -value.
struct TyreProbe {
  explicit TyreProbe(const TyreSpec& spec) : m("t") {
    tyre = &m.add<Tyre>("tyre", spec);
    m.assemble_unchecked();
  }
  double output(const std::string& out, double v, double w) {
    std::vector<double> y(static_cast<std::size_t>(m.size()), 0.0), yp(y.size(), 0.0), F(y.size(), 0.0);
    const auto [iv, fv] = m.across("t.tyre.road.v");
    const auto [iw, fw] = m.across("t.tyre.hub.w");
    y[static_cast<std::size_t>(iv)] = v / fv;
    y[static_cast<std::size_t>(iw)] = w / fw;
    Workspace ws = m.make_workspace();
    m.residual(ws, 0.0, y.data(), yp.data(), F.data());
    const int k = m.index_of("t.tyre." + out);
    // The output's equation row is the one matched to its unknown: find it by name.
    for (int row = 0; row < m.size(); ++row)
      if (m.equations()[static_cast<std::size_t>(row)].name.find(out + " output") != std::string::npos) return -F[static_cast<std::size_t>(row)];
    ADD_FAILURE() << "no output row for " << out << " (unknown " << k << ")";
    return 0.0;
  }
  Model m;
  Tyre* tyre = nullptr;
};

TEST(VehicleTyre, MagicFormulaForceAtGivenSlip) {
  // v = 20 m/s, w r - v = 1 m/s: s = 1 / sqrt(20^2 + 0.5^2) = 0.04998438; B s = 0.4998438;
  // x = B s - E (B s - atan(B s)) = 0.4998438 - 0.97 (0.4998438 - 0.4635227) = 0.4646123;
  // F_x = mu F_z sin(C atan(x)) = 6131.25 * sin(1.9 * 0.4349388) = 6131.25 * 0.7354861 = 4509.449 N.
  TyreProbe p(TyreSpec{});
  const double w = 21.0 / 0.336;
  EXPECT_NEAR(p.output("slip", 20.0, w), 0.04998438232040614, 1e-12);
  EXPECT_NEAR(p.output("F_x", 20.0, w), 4509.448987094672, 1e-8);
  // Slip power F_x (w r - v) = 4509.449 * 1 W.
  EXPECT_NEAR(p.output("P_loss", 20.0, w), 4509.448987094672, 1e-8);
  // Odd in the slip speed: braking at the same slip gives the opposite force.
  EXPECT_NEAR(p.output("F_x", 20.0, 19.0 / 0.336), -4509.448987094672, 1e-8);
  // Low-speed regularisation: at standstill the denominator is v_min = 0.5 m/s, finite force:
  // w r = 0.01 m/s -> s = 0.02, B s = 0.2, x = 0.2 - 0.97 (0.2 - 0.1973956) = 0.1974737,
  // F_x = 6131.25 sin(1.9 atan(0.1974737)) = 6131.25 sin(0.3704340) = 6131.25 * 0.3620200 = 2219.635 N.
  const double x = 0.2 - 0.97 * (0.2 - std::atan(0.2));
  EXPECT_NEAR(p.output("F_x", 0.0, 0.01 / 0.336), 6131.25 * std::sin(1.9 * std::atan(x)), 1e-8);
  EXPECT_NEAR(p.output("F_x", 0.0, 0.01 / 0.336), 2219.635, 1e-3);
}

TEST(VehicleTyre, SteadyDriveAgainstRoadLoadClosesThePowerBalance) {
  // 300 N m at the hub of one slip tyre pushing the body: at steady state F_x = T / r = 892.857 N equals the
  // road load F_roll(v) + F_aero(v), and T w = F_x v (road load power) + F_x (w r - v) (slip power).
  Model m("car");
  VehicleBodySpec bs;
  bs.v_start_m_s = 30.0;
  auto& body = m.add<VehicleBody>("body", bs);
  auto& slope = m.add<Constant>("slope", 0.0, "%");
  m.connect(slope.y, body.slope);
  TyreSpec ts;
  ts.w_start_rad_s = 30.0 / 0.336;
  ts.normal_load_input = true;
  auto& tyre = m.add<Tyre>("tyre", ts);
  m.connect(body.F_z, tyre.F_z_in);
  m.connect(tyre.road, body.road);
  auto& T = m.add<Constant>("T", 300.0, "N.m");
  auto& src = m.add<TorqueSource>("src");
  m.connect(T.y, src.tau);
  m.connect(src.flange, tyre.hub);
  m.assemble();
  SteadyStateSolver solver(m);
  const auto res = solver.solve(0.0);
  auto val = [&](const std::string& n) { return m.value_of(n, res.y.data()); };
  const auto [iv, fv] = m.across("car.body.road.v");
  const auto [iw, fw] = m.across("car.tyre.hub.w");
  const double v = fv * res.y[static_cast<std::size_t>(iv)], w = fw * res.y[static_cast<std::size_t>(iw)];
  EXPECT_NEAR(val("car.tyre.F_x"), 300.0 / 0.336, 1e-8);
  EXPECT_NEAR(val("car.body.F_roll") + val("car.body.F_aero"), 300.0 / 0.336, 1e-8);
  // v solves 24 525 (0.007 + 0.002 v / 27.78) + 0.547225 v^2 = 892.857: v = 34.725 m/s (125 km/h).
  EXPECT_NEAR(v, 34.72517, 1e-4);
  EXPECT_GT(val("car.tyre.slip"), 0.0);
  const double p_in = 300.0 * w;
  EXPECT_NEAR((val("car.tyre.P_loss") + val("car.body.P_loss")) / p_in, 1.0, 1e-9);
  EXPECT_NEAR(val("car.tyre.P_loss") / (val("car.tyre.F_x") * (w * 0.336 - v)), 1.0, 1e-9);
  // The slip heat leaves through the tyre's heat port (implicit sink) too.
  EXPECT_NEAR(val("car.tyre.heat_port_sink.Q_flow") / val("car.tyre.P_loss"), 1.0, 1e-9);
}

}  // namespace
}  // namespace edrive
