// VehicleControlUnit: the series regenerative split at several brake demands, checked against every limit
// (erad2450.md "Full vehicle": 8240.4 N m max at the wheels = 24 525 N * 0.336 m, 70 % front / 30 % rear,
// regeneration within the rear share and 245 kW, machine 626 N m; total ratio 8.895).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "components/signal/constant.h"
#include "components/vehicle/vehicle_control_unit.h"
#include "solver/steady_state_solver.h"

namespace edrive {
namespace {

struct Split {
  double req, front, rear, demand, regen;
};

Split vcu(double a, double b, double w_m) {
  Model m("v");
  auto& u = m.add<VehicleControlUnit>("vcu");
  auto& ca = m.add<Constant>("a", a);
  auto& cb = m.add<Constant>("b", b);
  auto& cw = m.add<Constant>("w", w_m, "rad/s");
  m.connect(ca.y, u.accelerate);
  m.connect(cb.y, u.brake);
  m.connect(cw.y, u.w_m);
  m.assemble();
  SteadyStateSolver solver(m);
  const auto res = solver.solve(0.0);
  auto val = [&](const std::string& n) { return res.y[static_cast<std::size_t>(m.index_of("v.vcu." + n))]; };
  return {val("tau_request"), val("T_brake_front"), val("T_brake_rear"), val("T_demand"), val("T_regen")};
}

// Every limit of the series strategy, for any state.
void expect_limits(const Split& s, double w_m) {
  const double i = 8.895;
  EXPECT_NEAR(2.0 * s.front + 2.0 * s.rear + s.regen, s.demand, 1e-9 * std::max(1.0, s.demand));  // demand met
  EXPECT_NEAR(2.0 * s.front, 0.7 * s.demand, 1e-9 * std::max(1.0, s.demand));                  // 70 % front
  EXPECT_LE(s.regen, 0.3 * s.demand + 1e-9);                                                    // rear share
  EXPECT_GE(s.rear, -1e-12);
  if (s.demand > 0.0) {
    EXPECT_LE(std::abs(s.req * w_m), 245e3 * (1.0 + 1e-12));  // 245 kW
    EXPECT_LE(std::abs(s.req), 626.0 + 1e-9);                 // machine torque
    EXPECT_NEAR(s.regen, std::abs(s.req) * i, 1e-9 * std::max(1.0, s.regen));  // regen = machine torque * i
  }
}

TEST(VehicleControlUnit, LightBrakingIsAllRegenerative) {
  // b = 0.1 at w_m = 500 rad/s (v = 500 * 0.336 / 8.895 = 18.89 m/s): demand 824.04 N m; front 0.7 * 824.04
  // = 576.828 (288.414 per wheel); rear 247.212 < cap 8.895 * 245e3 / 500 = 4358.55 -> all regenerative,
  // machine -247.212 / 8.895 = -27.7922 N m, rear friction 0.
  const Split s = vcu(0.0, 0.1, 500.0);
  EXPECT_NEAR(s.demand, 824.04, 1e-9);
  EXPECT_NEAR(s.front, 288.414, 1e-9);
  EXPECT_NEAR(s.regen, 247.212, 1e-9);
  EXPECT_NEAR(s.rear, 0.0, 1e-9);
  EXPECT_NEAR(s.req, -27.792242833052278, 1e-9);
  expect_limits(s, 500.0);
}

TEST(VehicleControlUnit, FullBrakingAtHighSpeedIsPowerLimited) {
  // b = 1 at w_m = 1500 rad/s: demand 8240.4; rear 2472.12; cap 8.895 * 245e3 / 1500 = 1452.85 N m (245 kW):
  // regen 1452.85, machine -163.333 N m (-163.333 * 1500 = -245 kW), rear friction 2472.12 - 1452.85 = 1019.27
  // (509.635 per wheel); front 5768.28 (2884.14 per wheel).
  const Split s = vcu(0.0, 1.0, 1500.0);
  EXPECT_NEAR(s.regen, 1452.85, 1e-9);
  EXPECT_NEAR(s.req, -245e3 / 1500.0, 1e-9);
  EXPECT_NEAR(s.rear, 509.635, 1e-9);
  EXPECT_NEAR(s.front, 2884.14, 1e-9);
  expect_limits(s, 1500.0);
}

TEST(VehicleControlUnit, MediumBrakingIsRearShareLimited) {
  // b = 0.5 at w_m = 300 rad/s: demand 4120.2; rear 1236.06 < cap 8.895 * 626 = 5568.27 -> regen 1236.06
  // (= 30 % of the demand), machine -1236.06 / 8.895 = -138.961 N m, rear friction 0; front 1442.07 per wheel.
  const Split s = vcu(0.0, 0.5, 300.0);
  EXPECT_NEAR(s.regen, 1236.06, 1e-9);
  EXPECT_NEAR(s.req, -138.9612141652614, 1e-9);
  EXPECT_NEAR(s.rear, 0.0, 1e-9);
  EXPECT_NEAR(s.front, 1442.07, 1e-9);
  expect_limits(s, 300.0);
}

TEST(VehicleControlUnit, RegenerationFadesAtStandstill) {
  // w_m = 0: tanh(0) = 0, no regeneration; the rear friction brakes take the whole rear share,
  // 1236.06 / 2 = 618.03 N m per wheel.
  const Split s = vcu(0.0, 0.5, 0.0);
  EXPECT_NEAR(s.regen, 0.0, 1e-12);
  EXPECT_NEAR(s.req, 0.0, 1e-12);
  EXPECT_NEAR(s.rear, 618.03, 1e-9);
  expect_limits(s, 0.0);
}

TEST(VehicleControlUnit, RegenerationFadesAsTheSquareOfTanhAtLowSpeed) {
  // b = 0.5 at v = 0.25 m/s (w_m = 0.25 * 8.895 / 0.336 = 6.618304 rad/s): f = tanh(0.25 / 0.5) = 0.4621172,
  // f^2 = 0.2135523. Rear share 1236.06 N m < cap -> T_regen = 1236.06 * 0.2135523 = 263.9633 N m, machine
  // -263.9633 / 8.895 = -29.67547 N m, rear friction per wheel 0.5 * 1236.06 * (1 - 0.2135523) = 486.0483 N m.
  const double w = 0.25 * 8.895 / 0.336;
  const double f = std::tanh(0.5);
  const Split s = vcu(0.0, 0.5, w);
  EXPECT_NEAR(f * f, 0.2135523, 1e-7);
  EXPECT_NEAR(s.regen, 263.9633, 1e-3);
  EXPECT_NEAR(s.req, -29.67547, 1e-4);
  EXPECT_NEAR(s.rear, 486.0483, 1e-3);
  expect_limits(s, w);
  // Reversing: the machine's torque changes sign with the direction of travel (f |f|), the magnitude does not.
  const Split back = vcu(0.0, 0.5, -w);
  EXPECT_NEAR(back.req, 29.67547, 1e-4);
  EXPECT_NEAR(back.regen, 263.9633, 1e-3);
}

TEST(VehicleControlUnit, RearFrictionIsExactlyZeroWhileRegenerationCoversTheRearShare) {
  // Above v = 18.9 m/s (w_m = 500 rad/s, v / v_fade = 37.8) tanh(v / v_fade) = 1 in double, so T_rear (1 - f^2) is
  // exactly 0 (not rounding noise around 0, where the brakes' max(T_cmd, 0) would switch slopes under Newton's
  // iterates); below, it is 1 - tanh^2 > 0 of the rear share (7.55 m/s: 4 exp(-30.2) = 3e-13), never negative.
  for (double b : {1e-6, 0.01, 0.1, 0.5}) {
    for (double w : {500.0, 1000.0}) EXPECT_EQ(vcu(0.0, b, w).rear, 0.0) << "b = " << b << ", w_m = " << w;
    const Split slow = vcu(0.0, b, 200.0);
    EXPECT_GE(slow.rear, 0.0);
    EXPECT_LT(slow.rear, 1e-12 * slow.demand);
  }
  // A released pedal's command just below 0 is not clamped (no kink at the rest value): demand -8.2404 N m.
  EXPECT_NEAR(vcu(0.0, -1e-3, 500.0).demand, -8.2404, 1e-9);
}

TEST(VehicleControlUnit, AccelerateScalesTheEnvelope) {
  // a = 0.5 at 1000 rad/s: 0.5 * 245e3 / 1000 = 122.5 N m; at 200 rad/s: 0.5 * 626 = 313 N m. No brakes.
  const Split s = vcu(0.5, 0.0, 1000.0);
  EXPECT_NEAR(s.req, 122.5, 1e-9);
  EXPECT_NEAR(s.front + s.rear + s.regen, 0.0, 1e-12);
  EXPECT_NEAR(vcu(0.5, 0.0, 200.0).req, 313.0, 1e-9);
  // Commands above 1 act as 1.
  EXPECT_NEAR(vcu(1.5, 0.0, 200.0).req, 626.0, 1e-9);
}

}  // namespace
}  // namespace edrive
