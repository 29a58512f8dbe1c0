// WheelBrake: holding a 2500 kg car on a 10 % slope without drift, Coulomb sliding deceleration, the
// power balance (mechanical power = heat) and the heat through the heat port.
#include <gtest/gtest.h>

#include <cmath>

#include "components/rotary/inertia.h"
#include "components/signal/constant.h"
#include "components/signal/integrator.h"
#include "components/vehicle/rigid_wheel.h"
#include "components/vehicle/vehicle_body.h"
#include "components/vehicle/wheel_brake.h"
#include "solver/transient_solver.h"
#include "tests/test_support.h"

namespace edrive {
namespace {

TEST(VehicleWheelBrake, HoldsOnTenPercentSlopeWithoutDrift) {
  // Body (2500 kg) on a 10 % slope, one rigid wheel (r 0.336 m, J 7.2 kg m2 = 4 wheels) with a brake
  // commanded to 2000 N m, released at standstill. Slope force 2500 * 9.81 * 0.1 / sqrt(1.01) = 2440.3287 N,
  // holding torque 2440.3287 * 0.336 = 819.9504 N m (rolling resistance is 0 at v = 0: tanh(0) = 0).
  // The bristle settles at z = 819.95 / 2000 = 0.41 (rotation 0.41 * phi_c = 0.41 mrad, 0.14 mm of travel),
  // damped (spring 2e6 N m/rad, damper 2000 * 0.02 / 1e-3 = 4e4 N m s/rad near standstill, J_eq = 2500 * 0.336^2 + 7.2 =
  // 289.4 kg m2: damping ratio 4e4 / (2 sqrt(2e6 * 289.4)) = 0.83), then stays: no creep.
  Model m("hill");
  VehicleBodySpec spec;
  spec.track_distance = true;  // the distance state x
  auto& body = m.add<VehicleBody>("body", spec);
  auto& slope = m.add<Constant>("slope", 10.0, "%");
  m.connect(slope.y, body.slope);
  auto& wheel = m.add<RigidWheel>("wheel", 0.336, 7.2);
  m.connect(wheel.road, body.road);
  auto& brake = m.add<WheelBrake>("brake");
  auto& cmd = m.add<Constant>("T_cmd", 2000.0, "N.m");
  m.connect(cmd.y, brake.T_cmd);
  m.connect(brake.flange, wheel.hub);
  m.assemble();
  TransientOptions opt;
  opt.rtol = 1e-9;
  opt.atol = 1e-11;
  TransientSolver solver(m, opt);
  const Result r = solver.simulate(0.0, TransientSolver::grid(0.0, 11.0, 0.5));
  const double x1 = test::at(r, "hill.body.x", 1.0), x11 = test::at(r, "hill.body.x", 11.0);
  EXPECT_LT(std::abs(x1), 2e-4);              // the settling deflection, ~ -0.14 mm
  EXPECT_LT(std::abs(x11 - x1), 1e-9);        // zero drift over 10 s
  EXPECT_LT(std::abs(r.final_value("hill.body.v")), 1e-9);
  EXPECT_NEAR(r.final_value("hill.brake.tau"), -819.9504462206, 1e-5);  // holds against rolling back (w < 0)
  EXPECT_NEAR(r.final_value("hill.brake.z"), -819.9504462206 / 2000.0, 1e-8);
}

TEST(VehicleWheelBrake, SlidingDecelerationPowerBalanceAndHeatPort) {
  // A 2 kg m2 flywheel at 50 rad/s braked with 20 N m: Coulomb deceleration 10 rad/s2 once the bristle has
  // built up (within ~ phi_c / w = 2e-5 s), w(1 s) = 40 rad/s; heat J (50^2 - 40^2) / 2 = 900 J.
  Model m("fly");
  auto& J = m.add<Inertia>("J", 2.0, 50.0);
  auto& brake = m.add<WheelBrake>("brake");
  auto& cmd = m.add<Constant>("T_cmd", 20.0, "N.m");
  m.connect(cmd.y, brake.T_cmd);
  m.connect(J.flange_a, brake.flange);
  auto& heat = m.add<Integrator>("heat", 1.0, 0.0, 100.0);
  m.connect(brake.P_loss, heat.u);
  m.assemble();
  TransientOptions opt;
  opt.rtol = 1e-10;
  opt.atol = 1e-10;
  TransientSolver solver(m, opt);
  const Result r = solver.simulate(0.0, TransientSolver::grid(0.0, 1.0, 0.25));
  const double w1 = r.final_value("fly.J.flange_a.w");
  EXPECT_NEAR(w1, 40.0, 1e-3);
  EXPECT_NEAR(r.final_value("fly.brake.tau"), 20.0, 1e-6);
  // Energy: kinetic energy lost = integral of the brake power, to the integrator's accuracy.
  EXPECT_NEAR(r.final_value("fly.heat.y") / (0.5 * 2.0 * (50.0 * 50.0 - w1 * w1)), 1.0, 1e-7);
  // Power balance at every sample: P_loss = tau w (1e-9 relative) and the heat port carries it.
  for (std::size_t k = 1; k < r.num_samples(); ++k) {
    const double t = r.times()[k];
    const double p = test::at(r, "fly.brake.P_loss", t);
    EXPECT_NEAR(p / (test::at(r, "fly.brake.tau", t) * test::at(r, "fly.J.flange_a.w", t)), 1.0, 1e-9);
    EXPECT_NEAR(test::at(r, "fly.brake.heat_port_sink.Q_flow", t) / p, 1.0, 1e-9);
  }
}

TEST(VehicleWheelBrake, ZeroCommandIsFree) {
  // T_cmd <= 0: no torque, the flywheel keeps its speed.
  Model m("free");
  auto& J = m.add<Inertia>("J", 2.0, 50.0);
  auto& brake = m.add<WheelBrake>("brake");
  auto& cmd = m.add<Constant>("T_cmd", -5.0, "N.m");
  m.connect(cmd.y, brake.T_cmd);
  m.connect(J.flange_a, brake.flange);
  m.assemble();
  TransientSolver solver(m);
  const Result r = solver.simulate(0.0, {1.0});
  EXPECT_NEAR(r.final_value("free.J.flange_a.w"), 50.0, 1e-9);
  EXPECT_NEAR(r.final_value("free.brake.tau"), 0.0, 1e-12);
}

}  // namespace
}  // namespace edrive
