// The vehicle's energy meters against a hand calculation: a flywheel J = 2 kg m2 spun up from rest by a constant
// 10 N m for 3 s. w(t) = (10 / 2) t, so w(3 s) = 15 rad/s and the kinetic energy J w^2 / 2 = 225 J; the work the
// torque does, integral of 10 w dt = 10 * 5 * 3^2 / 2 = 225 J, is the same. The KineticWorkMeter (J w dw/dt)
// and the ProductIntegrator (torque x speed) both integrate it.
#include <gtest/gtest.h>

#include <vector>

#include "components/rotary/inertia.h"
#include "components/rotary/speed_sensor.h"
#include "components/rotary/torque_source.h"
#include "components/signal/constant.h"
#include "components/vehicle/rigid_wheel.h"
#include "components/vehicle/vehicle_body.h"
#include "models/vehicle/energy_meters.h"
#include "solver/transient_solver.h"

namespace edrive::vehicle {
namespace {

// Tight tolerances: the hand values below are checked to 1e-5 J and better.
Result solve_tightly(Model& m, const std::vector<double>& times) {
  TransientOptions opt;
  opt.rtol = 1e-8;
  opt.atol = 1e-10;
  TransientSolver solver(m, opt);
  return solver.simulate(0.0, times);
}

TEST(VehicleEnergyMeters, KineticWorkOfASpunUpFlywheelByHand) {
  Model m("fw");
  auto& J = m.add<Inertia>("J", 2.0, 0.0);
  auto& torque = m.add<TorqueSource>("drive");
  auto& tau = m.add<Constant>("tau", 10.0, "N.m");
  auto& speed = m.add<SpeedSensor>("speed");
  auto& kinetic = m.add<KineticWorkMeter>("kinetic", KineticWorkMeter::Motion::Rotary, 2.0);
  auto& work = m.add<ProductIntegrator>("work");
  m.connect(tau.y, torque.tau);
  m.connect(torque.flange, J.flange_a);
  m.connect(J.flange_b, speed.flange);
  m.connect(J.flange_b, kinetic.flange);
  m.connect(tau.y, work.u1);
  m.connect(speed.w, work.u2);
  m.assemble();
  const Result r = solve_tightly(m, {1.0, 3.0});
  EXPECT_NEAR(r.final_value("fw.J.flange_a.w"), 15.0, 1e-6);
  EXPECT_NEAR(r.final_value("fw.kinetic.E"), 225.0, 1e-5);
  EXPECT_NEAR(r.final_value("fw.work.y"), 225.0, 1e-5);
  // At 1 s: w = 5 rad/s, E = 25 J.
  EXPECT_NEAR(r.value(1, r.column_index("fw.kinetic.E")), 25.0, 1e-6);
  // The meter takes no torque: the flywheel's speed is that of the torque alone (checked above) and the meter's
  // inertia is only its copy: doubling it doubles the metered work, not the speed.
  m.parameters().set("fw.kinetic.J", 4.0);
  const Result r2 = solve_tightly(m, {3.0});
  EXPECT_NEAR(r2.final_value("fw.J.flange_a.w"), 15.0, 1e-6);
  EXPECT_NEAR(r2.final_value("fw.kinetic.E"), 450.0, 1e-5);
}

TEST(VehicleEnergyMeters, KineticWorkOfAPushedMassByHand) {
  // The translational branch: a body of m = 1000 kg without road loads (f_R = 0, c_d = 0, flat) on a rigid wheel
  // r = 0.5 m, J = 2 kg m2, driven by 500 N m for 3 s. m_eff = 1000 + 2 / 0.5^2 = 1008 kg, a = (500 / 0.5) / 1008
  // = 0.99206349 m/s2, v(3 s) = 2.9761905 m/s: body m v^2 / 2 = 4428.8549 J, wheel J (v / r)^2 / 2 = 35.430839 J;
  // their sum equals the torque's work 500 * theta, theta = (a / r) 3^2 / 2 = 8.9285714 rad: 4464.2857 J.
  Model m("car");
  VehicleBodySpec b;
  b.m_kg = 1000.0;
  b.f_R0 = 0.0;
  b.f_R1 = 0.0;
  b.c_d = 0.0;
  auto& body = m.add<VehicleBody>("body", b);
  auto& wheel = m.add<RigidWheel>("wheel", 0.5, 2.0);
  auto& torque = m.add<TorqueSource>("drive");
  auto& tau = m.add<Constant>("tau", 500.0, "N.m");
  auto& slope = m.add<Constant>("slope", 0.0);
  auto& body_meter = m.add<KineticWorkMeter>("e_body", KineticWorkMeter::Motion::Translational, 1000.0);
  auto& wheel_meter = m.add<KineticWorkMeter>("e_wheel", KineticWorkMeter::Motion::Rotary, 2.0);
  m.connect(tau.y, torque.tau);
  m.connect(slope.y, body.slope);
  m.connect(torque.flange, wheel.hub);
  m.connect(wheel.road, body.road);
  m.connect(body.road, body_meter.road);
  m.connect(wheel.hub, wheel_meter.flange);
  m.assemble();
  const Result r = solve_tightly(m, {3.0});
  EXPECT_NEAR(r.final_value("car.body.v"), 2.9761905, 1e-6);
  EXPECT_NEAR(r.final_value("car.e_body.E"), 4428.8549, 1e-3);
  EXPECT_NEAR(r.final_value("car.e_wheel.E"), 35.430839, 1e-5);
  EXPECT_NEAR(r.final_value("car.e_body.E") + r.final_value("car.e_wheel.E"), 4464.2857, 1e-3);
}

}  // namespace
}  // namespace edrive::vehicle
