// Driver: the PI response on the brake and accelerate sides against closed-form solutions, the accelerate
// cut-off, the anti-windup; and a closed-loop speed trace with the whole vehicle chain
// (driver -> VCU -> e-machine -> rotor -> gear -> rigid wheel -> body, friction brakes on the wheel).
#include <gtest/gtest.h>

#include <cmath>

#include "components/rotary/ideal_gear.h"
#include "components/rotary/inertia.h"
#include "components/rotary/speed_sensor.h"
#include "components/signal/constant.h"
#include "components/signal/time_table.h"
#include "components/vehicle/driver.h"
#include "components/vehicle/e_machine.h"
#include "components/vehicle/rigid_wheel.h"
#include "components/vehicle/vehicle_body.h"
#include "components/vehicle/vehicle_control_unit.h"
#include "components/vehicle/wheel_brake.h"
#include "solver/transient_solver.h"
#include "tests/test_support.h"

namespace edrive {
namespace {

// c_eps -> 0 gives the sharp switching law the closed-form checks below are written for; the default smooth
// corners are checked on their own (SmoothCornersAtStandstillByHand), as is the standstill hold (off here).
Result open_loop(double v_ref, double a_ref, double v, double t_end, double c_eps = 1e-12, double b_hold = 0.0) {
  Model m("d");
  DriverSpec spec;
  spec.c_eps = c_eps;
  spec.b_hold = b_hold;
  auto& drv = m.add<Driver>("driver", spec);
  auto& cr = m.add<Constant>("v_ref", v_ref, "m/s");
  auto& ca = m.add<Constant>("a_ref", a_ref, "m/s2");
  auto& cv = m.add<Constant>("v", v, "m/s");
  m.connect(cr.y, drv.v_ref);
  m.connect(ca.y, drv.a_ref);
  m.connect(cv.y, drv.v);
  m.assemble();
  TransientOptions opt;
  opt.rtol = 1e-10;
  opt.atol = 1e-12;
  TransientSolver solver(m, opt);
  return solver.simulate(0.0, TransientSolver::grid(0.0, t_end, 0.25));
}

// Feed-forward at v_ref = 10 m/s, a_ref = 0: F_road = 24 525 (0.007 + 0.002 * 0.36) + 0.547225 * 100
// = 189.333 + 54.7225 = 244.0555 N; F_env(|v| <= 14.8 m/s) = 626 * 8.895 / 0.336 = 16 572.23 N:
// c_ff = 244.0555 / 16 572.23 = 0.0147268.
constexpr double kCff = 244.0555 / (626.0 * 8.895 / 0.336);

TEST(VehicleDriver, BrakeSideProportionalPlusIntegralThroughTheLag) {
  // v = 11 m/s > v_ref = 10 m/s: e = -1. c = c_ff + x_i + 0.3 e (brake gain), x_i = -0.2 t (K_i = 0.2):
  // brake input a + b t with a = 0.3 - c_ff = 0.2852732, b = 0.2; through T_f = 0.05 s from 0:
  // B(t) = a + b t - b T + (b T - a) exp(-t / T); B(0.5) = 0.2852732 + 0.1 - 0.01 - 0.2752732 e^-10
  // = 0.3752607. Accelerate is cut (B > 1e-4).
  const Result r = open_loop(10.0, 0.0, 11.0, 0.5);
  const double a = 0.3 - kCff, b = 0.2, T = 0.05;
  for (double t : {0.25, 0.5}) {
    EXPECT_NEAR(test::at(r, "d.driver.brake", t), a + b * t - b * T + (b * T - a) * std::exp(-t / T), 1e-7) << t;
    EXPECT_NEAR(test::at(r, "d.driver.accelerate", t), 0.0, 1e-12);
  }
  EXPECT_NEAR(test::at(r, "d.driver.brake", 0.5), 0.3752607296673938, 1e-5);
}

TEST(VehicleDriver, AccelerateSideSaturatesWithAntiWindup) {
  // v = 9 m/s: e = +1, c = c_ff + x_i + 2 e = 2.0147 > 1 -> accelerate saturated at 1 (A = 1 - e^(-t/0.05)),
  // brake 0. Anti-windup equilibrium: K_i e + (1 - c) / T_aw = 0 -> c = 1 + 0.2 * 0.1 = 1.02,
  // x_i = 1.02 - 2 - c_ff = -0.9947268 (time constant T_aw = 0.1 s, settled at 5 s).
  // (F_env at v = 9: min(16 572.2, 245e3 / 9 = 27 222) = 16 572.2 N, so c_ff is the same.)
  const Result r = open_loop(10.0, 0.0, 9.0, 5.0);
  EXPECT_NEAR(test::at(r, "d.driver.accelerate", 0.25), 1.0 - std::exp(-5.0), 1e-7);
  EXPECT_NEAR(test::at(r, "d.driver.accelerate", 5.0), 1.0, 1e-9);
  EXPECT_NEAR(test::at(r, "d.driver.brake", 5.0), 0.0, 1e-12);
  EXPECT_NEAR(test::at(r, "d.driver.x_i", 5.0), 1.02 - 2.0 - kCff, 1e-7);
}

TEST(VehicleDriver, FeedForwardAloneHoldsACruise) {
  // e = 0 at v = v_ref = 10 m/s, a_ref = 0: the command is the road-load feed-forward c_ff = 0.0147268 plus
  // the (zero) integrator: accelerate -> 0.0147268, brake 0.
  const Result r = open_loop(10.0, 0.0, 10.0, 2.0);
  EXPECT_NEAR(test::at(r, "d.driver.accelerate", 2.0), kCff, 1e-9);
  EXPECT_NEAR(test::at(r, "d.driver.brake", 2.0), 0.0, 1e-12);
}

TEST(VehicleDriver, SmoothCornersAtStandstillByHand) {
  // v_ref = v = 0, a_ref = 0: c_ff = 0 and e = 0, so c_a = c_b = 0. With pos(x) = (x + sqrt(x^2 + eps^2)) / 2,
  // eps = c_eps = 1e-3: max(c_a, c_b) -> c_b + pos(0) = eps / 2; c = pos(0) - pos(-eps / 2)
  // = eps / 2 - eps (sqrt(1.25) - 0.5) / 2 = 0.190983 eps; the lags settle at pos(c) = 0.604529 eps and
  // pos(-c) = 0.413546 eps (sqrt(0.190983^2 + 1) = 1.018074) (x_i stays 0: e = 0). Accelerate = A (1 - S(B / b_cut)), S(x) = x^2 (3 - 2 x),
  // B / b_cut = 0.413546e-3 / 1e-4 > 1 with the component default b_cut = 1e-4: cut to 0.
  const Result r = open_loop(0.0, 0.0, 0.0, 2.0, 1e-3);
  const double eps = 1e-3;
  const double c = 0.5 * eps - 0.5 * eps * (std::sqrt(1.25) - 0.5);
  EXPECT_NEAR(c / eps, 0.190983, 1e-6);
  const double A = 0.5 * (c + std::sqrt(c * c + eps * eps)), B = 0.5 * (-c + std::sqrt(c * c + eps * eps));
  EXPECT_NEAR(A / eps, 0.604529, 1e-6);
  EXPECT_NEAR(B / eps, 0.413546, 1e-6);
  EXPECT_NEAR(test::at(r, "d.driver.A", 2.0), A, 1e-9);
  EXPECT_NEAR(test::at(r, "d.driver.brake", 2.0), B, 1e-9);
  EXPECT_NEAR(test::at(r, "d.driver.accelerate", 2.0), 0.0, 1e-12);
  // Away from the corners the smooth law is within eps^2 / (4 |x|) per corner of the sharp one: the brake-side
  // case above (c = -0.2853 at t = 0, two corners in series, 8.8e-7 each) differs from its closed form by < 2e-6.
  const Result s = open_loop(10.0, 0.0, 11.0, 0.5, 1e-3);
  const double a = 0.3 - kCff, b = 0.2, T = 0.05;
  EXPECT_NEAR(test::at(s, "d.driver.brake", 0.5), a + b * 0.5 - b * T + (b * T - a) * std::exp(-0.5 / T), 2e-6);
}

TEST(VehicleDriver, HoldsTheBrakeWhileTheTargetIsAtRest) {
  // v_ref = v = 0, the default hold b_hold = 0.1 (v_hold = 0.1 m/s) and corners c_eps = 1e-3: c0 = -0.1,
  // c_a = c_b = -0.1, max(c_a, c_b) -> -0.1 + pos(0) = -0.0995; c = pos(-0.1) - pos(0.0995) with
  // pos(x) = (x + sqrt(x^2 + 1e-6)) / 2: c = 2.4938e-6 - 0.099502 = -0.099500 (x_i stays 0: e = 0);
  // brake B = pos(0.0995) = 0.099502, accelerate A = pos(-0.0995) = 2.51e-6, cut to 0 (B > b_cut).
  const Result r = open_loop(0.0, 0.0, 0.0, 2.0, 1e-3, 0.1);
  auto pos = [](double x) { return 0.5 * (x + std::sqrt(x * x + 1e-6)); };
  const double c = pos(-0.1) - pos(-(-0.1 + pos(0.0)));
  EXPECT_NEAR(c, -0.099500, 2e-6);
  EXPECT_NEAR(test::at(r, "d.driver.brake", 2.0), pos(-c), 1e-9);
  EXPECT_NEAR(test::at(r, "d.driver.brake", 2.0), 0.099502, 2e-6);
  EXPECT_NEAR(test::at(r, "d.driver.accelerate", 2.0), 0.0, 1e-12);
  // At v_ref = 0.5 m/s the hold has faded: 0.1 exp(-25) = 1.4e-12.
  const Result moving = open_loop(0.5, 0.0, 0.5, 2.0, 1e-12, 0.1);
  EXPECT_NEAR(test::at(moving, "d.driver.brake", 2.0), 0.0, 1e-9);
}

TEST(VehicleDriver, ClosedLoopTracksARampCruiseAndStopWithRegeneration) {
  // v_ref: 0 -> 20 m/s at 1 m/s2 (0..20 s), hold to 40 s, down at -1 m/s2 to 0 at 60 s, hold to 70 s.
  Model m("car");
  auto& vref = m.add<TimeTable>("v_ref", std::vector<double>{0.0, 20.0, 40.0, 60.0, 70.0},
                                std::vector<double>{0.0, 20.0, 20.0, 0.0, 0.0}, "m/s");
  auto& aref = m.add<TimeTable>("a_ref", std::vector<double>{0.0, 20.0, 20.001, 40.0, 40.001, 60.0, 60.001, 70.0},
                                std::vector<double>{1.0, 1.0, 0.0, 0.0, -1.0, -1.0, 0.0, 0.0}, "m/s2");
  auto& drv = m.add<Driver>("driver");
  auto& vcu = m.add<VehicleControlUnit>("vcu");
  auto& em = m.add<EMachine>("em");
  auto& rotor = m.add<Inertia>("rotor", 0.072);  // erad2450.md: 0.072 kg m2
  auto& gear = m.add<IdealGear>("gear", 8.895);
  auto& wheel = m.add<RigidWheel>("wheel", 0.336, 4.0 * 1.8);  // the four wheels lumped
  auto& body = m.add<VehicleBody>("body");
  auto& slope = m.add<Constant>("slope", 0.0, "%");
  auto& sensor = m.add<SpeedSensor>("w_m");
  m.connect(vref.y, drv.v_ref);
  m.connect(aref.y, drv.a_ref);
  m.connect(body.v_out, drv.v);
  m.connect(drv.accelerate, vcu.accelerate);
  m.connect(drv.brake, vcu.brake);
  m.connect(sensor.w, vcu.w_m);
  m.connect(vcu.tau_request, em.tau_ref);
  m.connect(em.flange, rotor.flange_a);
  m.connect(rotor.flange_b, gear.flange_a);
  m.connect(rotor.flange_b, sensor.flange);
  m.connect(gear.flange_b, wheel.hub);
  m.connect(wheel.road, body.road);
  m.connect(slope.y, body.slope);
  for (int k = 0; k < 4; ++k) {  // two front, two rear brakes on the lumped wheel
    auto& br = m.add<WheelBrake>("brake" + std::to_string(k));
    m.connect(k < 2 ? vcu.T_brake_front : vcu.T_brake_rear, br.T_cmd);
    m.connect(br.flange, wheel.hub);
  }
  m.assemble();
  TransientOptions opt;
  opt.rtol = 1e-6;
  opt.atol = 1e-8;
  TransientSolver solver(m, opt);
  const Result r = solver.simulate(0.0, TransientSolver::grid(0.0, 70.0, 0.5));
  double sq = 0.0;
  for (std::size_t k = 0; k < r.num_samples(); ++k) {
    const double t = r.times()[k];
    const double target = t < 20.0 ? t : (t < 40.0 ? 20.0 : (t < 60.0 ? 60.0 - t : 0.0));
    const double e = r.value(k, r.column_index("car.body.v")) - target;
    sq += e * e;
  }
  const double rms = std::sqrt(sq / static_cast<double>(r.num_samples()));
  EXPECT_LT(rms, 0.1);  // m/s (0.36 km/h; the cycle requirement is 1 km/h RMS)
  EXPECT_NEAR(test::at(r, "car.body.v", 30.0), 20.0, 0.05);
  // Decelerating at 1 m/s2 from ~10 m/s: 2614 * 1 - 244 = 2370 N at the wheels, 796 N m; 30 % of it
  // (239 N m) regenerative: machine ~ -239 / 8.895 = -26.9 N m.
  EXPECT_LT(test::at(r, "car.em.tau", 50.0), -20.0);
  EXPECT_GT(test::at(r, "car.em.tau", 50.0), -35.0);
  EXPECT_GT(test::at(r, "car.vcu.T_brake_front", 50.0), 0.0);
  // Standstill at the end, held.
  EXPECT_LT(std::abs(r.final_value("car.body.v")), 0.02);
}

}  // namespace
}  // namespace edrive
