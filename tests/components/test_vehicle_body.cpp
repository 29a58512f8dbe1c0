// VehicleBody and RigidWheel: road load against hand calculations, a coast-down from 100 km/h against an
// RK4 integration in the test, the power balance. Data: erad2450.md, "Full vehicle" (copied into the
// component defaults: m 2500 kg, c_d 0.35, A 2.65 m2, rho 1.18 kg/m3, f_R0 0.007, f_R1 0.002, r 0.336 m,
// J_wheel 1.8 kg m2).
#include <gtest/gtest.h>

#include <cmath>

#include "components/rotary/torque_source.h"
#include "components/signal/constant.h"
#include "components/signal/integrator.h"
#include "components/vehicle/rigid_wheel.h"
#include "components/vehicle/vehicle_body.h"
#include "solver/transient_solver.h"
#include "tests/test_support.h"

namespace edrive {
namespace {

constexpr double kV100 = 100.0 / 3.6;  // 27.777... m/s

TEST(VehicleBody, RoadLoadAt100KmhMatchesHandCalculation) {
  Model m("car");
  VehicleBodySpec spec;
  spec.v_start_m_s = kV100;
  auto& body = m.add<VehicleBody>("body", spec);
  auto& slope = m.add<Constant>("slope", 0.0, "%");
  m.connect(slope.y, body.slope);
  m.assemble();
  TransientOptions opt;
  opt.rtol = 1e-10;
  opt.atol = 1e-10;
  TransientSolver solver(m, opt);
  const Result r = solver.simulate(0.0, {1e-3});
  // F_roll = 2500 * 9.81 * (0.007 + 0.002 * 1) = 220.725 N (tanh(27.78 / 0.01) = 1 exactly in double)
  EXPECT_NEAR(test::at(r, "car.body.F_roll", 0.0), 220.725, 1e-9);
  // F_aero = 0.5 * 1.18 * 0.35 * 2.65 * 27.7778^2 = 0.547225 * 771.6049 = 422.24151 N
  EXPECT_NEAR(test::at(r, "car.body.F_aero", 0.0), 422.2415123456790, 1e-9);
  EXPECT_NEAR(test::at(r, "car.body.F_slope", 0.0), 0.0, 1e-12);
  // F_z = 2500 * 9.81 / 4 = 6131.25 N per wheel
  EXPECT_NEAR(test::at(r, "car.body.F_z", 0.0), 6131.25, 1e-9);
  // P_loss = (220.725 + 422.2415) * 27.7778 = 17 860.18 W: the body's power balance (all resistance
  // power is dissipated), to 1e-9 relative.
  const double P = test::at(r, "car.body.P_loss", 0.0);
  EXPECT_NEAR(P / ((220.725 + 422.2415123456790) * kV100), 1.0, 1e-9);
  EXPECT_NEAR(P, 17860.180898491, 1e-6);
}

TEST(VehicleBody, SlopeForceAndNormalLoadOnTenPercent) {
  Model m("car");
  VehicleBodySpec spec;
  spec.v_start_m_s = kV100;
  auto& body = m.add<VehicleBody>("body", spec);
  auto& slope = m.add<Constant>("slope", 10.0, "%");
  m.connect(slope.y, body.slope);
  m.assemble();
  TransientSolver solver(m);
  const Result r = solver.simulate(0.0, {1e-3});
  // alpha = atan(0.1): sin = 0.1 / sqrt(1.01), cos = 1 / sqrt(1.01).
  // F_slope = 24 525 * 0.0995037 = 2440.3287 N; F_z = 24 525 * 0.995037 / 4 = 6100.8218 N;
  // F_roll = 220.725 * 0.995037 = 219.6296 N.
  EXPECT_NEAR(test::at(r, "car.body.F_slope", 0.0), 2440.328708990, 1e-6);
  EXPECT_NEAR(test::at(r, "car.body.F_z", 0.0), 6100.821772475, 1e-6);
  EXPECT_NEAR(test::at(r, "car.body.F_roll", 0.0), 219.629583809, 1e-6);
}

// m_eff dv/dt = -(F_roll(v) + F_aero(v)), integrated by classical RK4 with dt = 1 ms.
double coast_rk4(double v0, double m_eff, double t_end) {
  auto f = [m_eff](double v) {
    const double fr = 2500.0 * 9.81 * (0.007 + 0.002 * v / kV100) * std::tanh(v / 0.01);
    const double fa = 0.5 * 1.18 * 0.35 * 2.65 * v * v * std::tanh(v / 0.01);
    return -(fr + fa) / m_eff;
  };
  const double dt = 1e-3;
  double v = v0;
  const int n = static_cast<int>(std::lround(t_end / dt));
  for (int k = 0; k < n; ++k) {
    const double k1 = f(v), k2 = f(v + 0.5 * dt * k1), k3 = f(v + 0.5 * dt * k2), k4 = f(v + dt * k3);
    v += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return v;
}

TEST(VehicleBody, CoastDownFrom100KmhWithFourRigidWheelsMatchesRk4) {
  // Body + 4 rigid wheels (r 0.336 m, J 1.8 kg m2): m_eff = 2500 + 4 * 1.8 / 0.336^2 = 2563.7755 kg.
  Model m("car");
  VehicleBodySpec spec;
  spec.v_start_m_s = kV100;
  auto& body = m.add<VehicleBody>("body", spec);
  auto& slope = m.add<Constant>("slope", 0.0, "%");
  m.connect(slope.y, body.slope);
  for (int k = 0; k < 4; ++k) {
    auto& w = m.add<RigidWheel>("wheel" + std::to_string(k), 0.336, 1.8);
    m.connect(w.road, body.road);
  }
  m.assemble();
  TransientOptions opt;
  opt.rtol = 1e-10;
  opt.atol = 1e-10;
  TransientSolver solver(m, opt);
  const Result r = solver.simulate(0.0, TransientSolver::grid(0.0, 60.0, 10.0));
  const double m_eff = 2500.0 + 4.0 * 1.8 / (0.336 * 0.336);
  for (double t : {10.0, 30.0, 60.0}) {
    const double v_ref = coast_rk4(kV100, m_eff, t);
    EXPECT_NEAR(test::at(r, "car.body.v", t), v_ref, 1e-6 * kV100) << "t = " << t;
    // Rolling without slip: w = v / r.
    const auto [iw, fw] = m.across("car.wheel0.hub.w");
    EXPECT_NEAR(fw * test::at(r, m.unknowns()[static_cast<std::size_t>(iw)].name, t), v_ref / 0.336, 1e-5) << "t = " << t;
  }
  // Plausibility of the RK4 reference: the initial deceleration is 643.0 N / 2563.8 kg = 0.2508 m/s2.
  EXPECT_NEAR((kV100 - coast_rk4(kV100, m_eff, 0.01)) / 0.01, 642.9665 / m_eff, 1e-4);
}

TEST(VehicleBody, RigidWheelDriveEnergyBalanceCloses) {
  // A constant 300 N m at one rigid wheel's hub (r 0.336 m, J 1.8 kg m2) from standstill on the flat for 20 s.
  // Work in = T * angle = T x / r (rolling without slip); it goes to kinetic energy 0.5 m v^2 + 0.5 J (v/r)^2
  // and to the dissipated road load, the integral of the body's P_loss (an Integrator block).
  Model m("car");
  VehicleBodySpec spec;
  spec.track_distance = true;  // the distance state x
  auto& body = m.add<VehicleBody>("body", spec);
  auto& slope = m.add<Constant>("slope", 0.0, "%");
  m.connect(slope.y, body.slope);
  auto& wheel = m.add<RigidWheel>("wheel", 0.336, 1.8);
  m.connect(wheel.road, body.road);
  auto& T = m.add<Constant>("T", 300.0, "N.m");
  auto& src = m.add<TorqueSource>("src");
  m.connect(T.y, src.tau);
  m.connect(src.flange, wheel.hub);
  auto& loss = m.add<Integrator>("E_loss", 1.0, 0.0, 1e4);
  m.connect(body.P_loss, loss.u);
  m.assemble();
  TransientOptions opt;
  opt.rtol = 1e-10;
  opt.atol = 1e-10;
  TransientSolver solver(m, opt);
  const Result r = solver.simulate(0.0, TransientSolver::grid(0.0, 20.0, 5.0));
  const double v = r.final_value("car.body.v"), x = r.final_value("car.body.x");
  const double work = 300.0 * x / 0.336;
  const double kinetic = 0.5 * 2500.0 * v * v + 0.5 * 1.8 * (v / 0.336) * (v / 0.336);
  const double dissipated = r.final_value("car.E_loss.y");
  EXPECT_GT(v, 5.0);  // ~ (892.857 - 171.7 - aero) / 2516 m/s2 * 20 s = 5.6 m/s
  EXPECT_NEAR((kinetic + dissipated) / work, 1.0, 1e-7);
  // The contact force: F = -(T - J dw/dt) / r; at t = 0 the wheel accelerates with the body:
  // (T / r - 0) = (m + J / r^2) a  ->  F = -(m a) = -892.857 * 2500 / 2515.94 (no road load at v = 0).
  EXPECT_NEAR(test::at(r, "car.wheel.F", 0.0), -892.857142857 * 2500.0 / (2500.0 + 1.8 / (0.336 * 0.336)), 1e-4);
}

}  // namespace
}  // namespace edrive
