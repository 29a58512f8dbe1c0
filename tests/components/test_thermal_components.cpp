// Thermal network library (issue 6): capacities (constant, linear c_p, oil fill), radiation, conduction,
// speed-dependent convection, against hand calculations and closed-form solutions.
// Sources of the data: physics.md 2.2, 2.4, 9; erad2450.md "Thermal model"; diagnosis.md catalogue.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "components/signal/constant.h"
#include "components/thermal/convection.h"
#include "components/thermal/fixed_temperature.h"
#include "components/thermal/heat_flow_source.h"
#include "components/thermal/oil_volume.h"
#include "components/thermal/radiation.h"
#include "components/thermal/speed_dependent_convection.h"
#include "components/thermal/thermal_capacity.h"
#include "components/thermal/thermal_conductance.h"
#include "components/thermal/thermal_conduction.h"
#include "solver/steady_state_solver.h"
#include "solver/transient_solver.h"
#include "tests/test_support.h"

namespace edrive {
namespace {

TransientOptions tight() {
  TransientOptions opt;
  opt.rtol = 1e-10;
  opt.atol = 1e-12;
  return opt;
}

// A constant heat flow P [W] into `port`.
void heat_input(Model& m, const std::string& name, double P_W, const ThermalPort& port) {
  auto& k = m.add<Constant>(name + "_P", P_W, "W");
  auto& src = m.add<HeatFlowSource>(name);
  m.connect(k.y, src.Q_flow);
  m.connect(src.port, port);
}

// An unknown ("<comp>.Q_flow") or a port temperature ("<comp>.<port>.T") at a state.
double value(const Model& m, const std::vector<double>& y, const std::string& name) {
  if (name.ends_with(".T")) {
    const auto [index, factor] = m.across(name);
    return factor * y[static_cast<std::size_t>(index)];
  }
  return y[static_cast<std::size_t>(m.index_of(name))];
}

// (a) One capacity, constant loss P, one convection G to a fixed ambient:
//   C dT/dt = P - G (T - T_amb)  ->  T(t) = T_amb + P/G (1 - exp(-t G/C)) + (T0 - T_amb) exp(-t G/C).
TEST(ThermalComponents, CapacityHeatedThroughConvectionFollowsFirstOrderSolution) {
  // C = 1000 J/K, G = alpha A = 10 * 0.5 = 5 W/K, tau = C/G = 200 s, P = 200 W -> P/G = 40 K,
  // T_amb = 293.15 K, T0 = 313.15 K: T(t) = 293.15 + 40 (1 - e^(-t/200)) + 20 e^(-t/200) = 333.15 - 20 e^(-t/200).
  // E.g. t = 200 s: 333.15 - 20 * 0.3678794 = 325.792411 K.
  Model m("a");
  auto& cap = m.add<ThermalCapacity>("cap", 1000.0, 313.15);
  auto& conv = m.add<Convection>("conv", 10.0, 0.5);
  auto& amb = m.add<FixedTemperature>("amb", 293.15);
  heat_input(m, "loss", 200.0, cap.port);
  m.connect(cap.port, conv.solid);
  m.connect(conv.fluid, amb.port);
  TransientSolver solver(m, tight());
  const Result r = solver.simulate(0.0, TransientSolver::grid(0.0, 2000.0, 50.0));
  for (double t : {50.0, 200.0, 600.0, 2000.0}) {
    const double expected = 293.15 + 40.0 * (1.0 - std::exp(-t / 200.0)) + 20.0 * std::exp(-t / 200.0);
    const double T = test::at(r, "a.cap.port.T", t);
    EXPECT_NEAR((T - 293.15) / (expected - 293.15), 1.0, 1e-6) << "t = " << t;
    EXPECT_NEAR(T / expected, 1.0, 1e-8) << "t = " << t;
  }
  EXPECT_NEAR(test::at(r, "a.cap.port.T", 200.0), 325.792411, 1e-6);
}

// (b) Two capacities in series: loss P into C1, C1 -G12- C2 -G2a- ambient. With x = T - T_amb:
//   x' = A x + b,  A = [[-G12/C1, G12/C1], [G12/C2, -(G12+G2a)/C2]],  b = [P/C1, 0].
// Steady state: x2 = P/G2a, x1 = P/G2a + P/G12. Eigenvalues l = (tr +- sqrt(tr^2 - 4 det))/2, eigenvectors
// v = [A12, l - A11]; x(t) = x_ss + c1 v1 e^(l1 t) + c2 v2 e^(l2 t), c from x(0) - x_ss = c1 v1 + c2 v2.
TEST(ThermalComponents, TwoCapacitiesInSeriesFollowTwoTimeConstantSolution) {
  // C1 = 1000, C2 = 2000 J/K, G12 = 10, G2a = 5 W/K, P = 100 W:
  //   A11 = -0.01, A12 = 0.01, A21 = 0.005, A22 = -0.0075 [1/s]
  //   tr = -0.0175, det = A11 A22 - A12 A21 = 7.5e-5 - 5e-5 = 2.5e-5, tr^2 - 4 det = 2.0625e-4, sqrt = 0.0143614066
  //   l1 = -0.0015692967 (tau1 = 637.23 s), l2 = -0.0159307033 (tau2 = 62.77 s)
  //   x_ss = [30, 20] K; start x(0) = [10, 0] K (T1 = 303.15 K, T2 = 293.15 K).
  const double C1 = 1000.0, C2 = 2000.0, G12 = 10.0, G2a = 5.0, P = 100.0, Ta = 293.15;
  const double A11 = -G12 / C1, A12 = G12 / C1, A21 = G12 / C2, A22 = -(G12 + G2a) / C2;
  const double tr = A11 + A22, det = A11 * A22 - A12 * A21;
  const double sq = std::sqrt(tr * tr - 4.0 * det);
  const double l1 = 0.5 * (tr + sq), l2 = 0.5 * (tr - sq);
  EXPECT_NEAR(l1, -0.0015692967, 1e-10);
  EXPECT_NEAR(l2, -0.0159307033, 1e-10);
  const double x1s = P / G2a + P / G12, x2s = P / G2a;  // 30 K, 20 K
  const double v1a = A12, v1b = l1 - A11, v2a = A12, v2b = l2 - A11;
  const double d1 = 10.0 - x1s, d2 = 0.0 - x2s;  // x(0) - x_ss = [-20, -20]
  const double D = v1a * v2b - v2a * v1b;        // Cramer's rule
  const double c1 = (d1 * v2b - v2a * d2) / D, c2 = (v1a * d2 - d1 * v1b) / D;

  Model m("b");
  auto& cap1 = m.add<ThermalCapacity>("c1", C1, Ta + 10.0);
  auto& cap2 = m.add<ThermalCapacity>("c2", C2, Ta);
  auto& g12 = m.add<ThermalConductance>("g12", G12);
  auto& g2a = m.add<ThermalConductance>("g2a", G2a);
  auto& amb = m.add<FixedTemperature>("amb", Ta);
  heat_input(m, "loss", P, cap1.port);
  m.connect(cap1.port, g12.port_a);
  m.connect(g12.port_b, cap2.port);
  m.connect(cap2.port, g2a.port_a);
  m.connect(g2a.port_b, amb.port);
  // atol 1e-10 per nominal (3e-8 K on T): with 1e-12, IDACalcIC fails (IDA_LINESEARCH_FAIL) on this network of
  // pre-existing components (FixedTemperature ambient, start T1 != T2 with a source); reported to the framework owner.
  TransientOptions opt = tight();
  opt.atol = 1e-10;
  TransientSolver solver(m, opt);
  const Result r = solver.simulate(0.0, TransientSolver::grid(0.0, 5000.0, 10.0));
  for (double t : {20.0, 100.0, 500.0, 2000.0, 5000.0}) {
    const double x1 = x1s + c1 * v1a * std::exp(l1 * t) + c2 * v2a * std::exp(l2 * t);
    const double x2 = x2s + c1 * v1b * std::exp(l1 * t) + c2 * v2b * std::exp(l2 * t);
    EXPECT_NEAR((test::at(r, "b.c1.port.T", t) - Ta) / x1, 1.0, 1e-6) << "t = " << t;
    EXPECT_NEAR((test::at(r, "b.c2.port.T", t) - Ta) / x2, 1.0, 1e-6) << "t = " << t;
  }
  // Long-time limit: x -> [30, 20] K (the slow mode decays as e^(-5000/637) = 3.9e-4).
  EXPECT_NEAR(r.final_value("b.c2.port.T") - Ta, 20.0, 0.02);
}

// (c) Radiation Q = eps sigma A (T_a^4 - T_b^4), physics.md 9.
TEST(ThermalComponents, RadiationMatchesHandCalculation) {
  // eps = 0.9, A = 0.6 m2, sigma = 5.670374419e-8: eps sigma A = 3.06200219e-8 W/K4
  // 350^4 = 1.500625e10, 298.15^4 = 7.90204056e9, difference 7.10420944e9 K4
  // Q = 3.06200219e-8 * 7.10420944e9 = 217.531048 W.
  Model m("c");
  auto& hot = m.add<FixedTemperature>("hot", 350.0);
  auto& rad = m.add<Radiation>("rad", 0.9, 0.6);
  auto& amb = m.add<FixedTemperature>("amb", 298.15);
  m.connect(hot.port, rad.port_a);
  m.connect(rad.port_b, amb.port);
  SteadyStateSolver solver(m);
  const auto res = solver.solve();
  EXPECT_NEAR(value(m, res.y, "c.amb.Q_flow"), 217.531048, 1e-6);
  EXPECT_NEAR(value(m, res.y, "c.hot.Q_flow"), -217.531048, 1e-6);
  EXPECT_NEAR(rad.heat_flow(350.0, 298.15), 217.531048, 1e-6);
  // Diagnosis hook on the nominal radiation: (1 + beta), beta = 0.5 -> 326.296572 W.
  m.parameters().set("c.rad.effect.radiation", 0.5);
  EXPECT_NEAR(value(m, solver.solve().y, "c.amb.Q_flow"), 1.5 * 217.531048, 1e-6);
}

TEST(ThermalComponents, RadiationMissingInTheNominalModelIsZeroUntilTheEffectIsOn) {
  // nominal_on = false: Q = beta eps sigma A (T_a^4 - T_b^4): 0 at beta = 0, 0.25 * 217.531048 = 54.382762 W at 0.25.
  Model m("c0");
  auto& hot = m.add<FixedTemperature>("hot", 350.0);
  auto& rad = m.add<Radiation>("rad", 0.9, 0.6, false);
  auto& amb = m.add<FixedTemperature>("amb", 298.15);
  m.connect(hot.port, rad.port_a);
  m.connect(rad.port_b, amb.port);
  SteadyStateSolver solver(m);
  EXPECT_EQ(value(m, solver.solve().y, "c0.amb.Q_flow"), 0.0);
  EXPECT_EQ(m.parameters().value("c0.rad.scale"), 0.0);
  m.parameters().set("c0.rad.effect.radiation", 0.25);
  EXPECT_NEAR(value(m, solver.solve().y, "c0.amb.Q_flow"), 54.382762, 1e-6);
}

TEST(ThermalComponents, RadiationBalancesAHeatSourceAtSteadyState) {
  // P = 100 W into a capacity that only radiates (eps 0.9, A 0.6 m2) to 298.15 K:
  // T^4 = 298.15^4 + P / (eps sigma A) = 7.90204056e9 + 100 / 3.06200219e-8 = 1.11678775e10 -> T = 325.081804 K.
  Model m("cs");
  auto& cap = m.add<ThermalCapacity>("cap", 1000.0, 300.0);
  auto& rad = m.add<Radiation>("rad", 0.9, 0.6);
  auto& amb = m.add<FixedTemperature>("amb", 298.15);
  heat_input(m, "loss", 100.0, cap.port);
  m.connect(cap.port, rad.port_a);
  m.connect(rad.port_b, amb.port);
  SteadyStateSolver solver(m);
  const auto res = solver.solve();
  EXPECT_FALSE(res.used_transient_fallback) << res.note;
  EXPECT_NEAR(value(m, res.y, "cs.cap.port.T"), 325.081804, 1e-6);
  EXPECT_NEAR(value(m, res.y, "cs.amb.Q_flow"), 100.0, 1e-9);
}

// (d) Temperature-dependent c_p: C(T) dT/dt = Q conserves U(T) = integral C dT, so
//   integral of P dt = [U1(T1(t)) - U1(T1(0))] + heat stored in the sink capacity C2 (T2(t) - T2(0)).
TEST(ThermalComponents, LinearSpecificHeatConservesEnergy) {
  // m = 10 kg, c_p0 = 500 J/(kg K), a_cp = 2e-3 1/K, T_ref = 293.15 K: C(T) = 5000 (1 + 2e-3 (T - 293.15)) J/K.
  // Hand check of the closed form: from 293.15 to 393.15 K, U = 5000 * 100 * (1 + 2e-3 * 50) = 550000 J.
  EXPECT_NEAR(stored_heat_linear_cp(5000.0, 2e-3, 293.15, 293.15, 393.15), 550000.0, 1e-6);
  Model m("d");
  auto& cap = m.add<ThermalCapacity>("cap", LinearSpecificHeat{10.0, 500.0, 2e-3, 293.15}, 293.15);
  auto& conv = m.add<Convection>("conv", 20.0, 0.5);  // G = 10 W/K
  auto& sink = m.add<ThermalCapacity>("sink", 1e5, 293.15);
  heat_input(m, "loss", 1000.0, cap.port);
  m.connect(cap.port, conv.solid);
  m.connect(conv.fluid, sink.port);
  EXPECT_TRUE(cap.temperature_dependent());
  TransientSolver solver(m, tight());
  const Result r = solver.simulate(0.0, TransientSolver::grid(0.0, 3000.0, 100.0));
  EXPECT_NEAR(cap.stored_heat_change(293.15, 393.15), 550000.0, 1e-6);
  EXPECT_NEAR(cap.heat_capacity(393.15), 6000.0, 1e-9);  // 5000 (1 + 2e-3 * 100)
  for (double t : {300.0, 1000.0, 3000.0}) {
    const double T1 = test::at(r, "d.cap.port.T", t), T2 = test::at(r, "d.sink.port.T", t);
    const double stored = cap.stored_heat_change(293.15, T1);
    const double out = sink.stored_heat_change(293.15, T2);
    EXPECT_NEAR((stored + out) / (1000.0 * t), 1.0, 1e-6) << "t = " << t;
    // The c_p slope matters here (T1 rises ~80 K: C up ~16 %), so a constant-C account would fail the balance.
    EXPECT_GT(std::abs(stored - 5000.0 * (T1 - 293.15)) / (1000.0 * t), 1e-3) << "t = " << t;
  }
}

// (e) Oil fill (physics.md 2.2, 2.4; erad2450.md): m = rho(T_fill) V_fill, C = m c_p.
TEST(ThermalComponents, OilVolumeCapacityMatchesHandNumbers) {
  Model m("e");
  auto& oil = m.add<OilVolume>("oil", 313.15);  // 1.2 dm3 at 15 degC, BOT350M3
  OilFill at40;
  at40.T_fill_K = 313.15;
  auto& oil40 = m.add<OilVolume>("oil40", 313.15, at40);
  OilFill at80;
  at80.T_fill_K = 353.15;
  auto& oil80 = m.add<OilVolume>("oil80", 313.15, at80);
  // Fill measured at 15 degC: m = 852 * 1.2e-3 = 1.0224 kg, C = 1.0224 * 1991 = 2035.5984 J/K at any temperature
  // (mass conserved, c_p constant by default), though the oil expands:
  //   rho(40) = 852 (1 - 9.742e-4 * 25) = 831.249540, V(40) = 1.0224 / 831.24954 = 1.22995557e-3 m3
  //   rho(80) = 852 (1 - 9.742e-4 * 65) = 798.048804, V(80) = 1.0224 / 798.048804 = 1.28112466e-3 m3
  EXPECT_NEAR(oil.mass(), 1.0224, 1e-12);
  EXPECT_NEAR(oil.heat_capacity(313.15), 2035.5984, 1e-9);
  EXPECT_NEAR(oil.heat_capacity(353.15), 2035.5984, 1e-9);
  EXPECT_NEAR(oil.density(313.15), 831.249540, 1e-9);
  EXPECT_NEAR(oil.density(353.15), 798.048804, 1e-9);
  EXPECT_NEAR(oil.volume(313.15), 1.22995557e-3, 1e-11);
  EXPECT_NEAR(oil.volume(353.15), 1.28112466e-3, 1e-11);
  EXPECT_NEAR(oil.density(313.15) * oil.volume(313.15) * 1991.0, oil.heat_capacity(313.15), 1e-9);  // rho c_p V = m c_p
  // Fill measured at 40 degC: m = 831.24954 * 1.2e-3 = 0.997499448 kg, C = 1986.021401 J/K.
  EXPECT_NEAR(oil40.mass(), 0.997499448, 1e-12);
  EXPECT_NEAR(oil40.heat_capacity(313.15), 1986.021401, 1e-6);
  // Fill measured at 80 degC: m = 798.048804 * 1.2e-3 = 0.957658565 kg, C = 1906.698203 J/K.
  EXPECT_NEAR(oil80.mass(), 0.957658565, 1e-9);
  EXPECT_NEAR(oil80.heat_capacity(353.15), 1906.698203, 1e-6);
  // With a (hypothetical) c_p slope of 1e-3 1/K about 40 degC: C(40) = 2035.5984, C(80) = 2035.5984 * 1.04 = 2117.022336.
  m.parameters().set("e.oil.a_cp", 1e-3);
  EXPECT_NEAR(oil.heat_capacity(313.15), 2035.5984, 1e-9);
  EXPECT_NEAR(oil.heat_capacity(353.15), 2117.022336, 1e-9);
}

TEST(ThermalComponents, OilVolumeHeatsAtItsCapacity) {
  // Default fill, c_p slope a = 1e-3 1/K about T_ref = T0 = 313.15 K, P = 500 W, adiabatic:
  //   C0 (x + a x^2 / 2) = P t  ->  x = (sqrt(1 + 2 a P t / C0) - 1) / a,  C0 = 2035.5984 J/K.
  //   t = 100 s: 2 a P t / C0 = 0.0491256 -> x = (1.0242683 - 1) / 1e-3 = 24.2683 K (24.5628 K with a = 0).
  Model m("eh");
  OilFill fill;
  fill.a_cp_per_K = 1e-3;
  auto& oil = m.add<OilVolume>("oil", 313.15, fill);
  heat_input(m, "loss", 500.0, oil.port);
  TransientSolver solver(m, tight());
  const Result r = solver.simulate(0.0, TransientSolver::grid(0.0, 200.0, 10.0));
  const double C0 = 2035.5984, a = 1e-3;
  for (double t : {50.0, 100.0, 200.0}) {
    const double x = (std::sqrt(1.0 + 2.0 * a * 500.0 * t / C0) - 1.0) / a;
    EXPECT_NEAR((test::at(r, "eh.oil.port.T", t) - 313.15) / x, 1.0, 1e-6) << "t = " << t;
    EXPECT_NEAR(oil.stored_heat_change(313.15, test::at(r, "eh.oil.port.T", t)) / (500.0 * t), 1.0, 1e-6);
  }
  EXPECT_NEAR(test::at(r, "eh.oil.port.T", 100.0) - 313.15, 24.2683, 1e-4);
}

// (f) alpha = alpha0 (1 + (k_w + beta) sqrt(|w| / w_ref)), diagnosis.md "h_speed".
TEST(ThermalComponents, SpeedDependentConvectionCoefficientMatchesHandNumbers) {
  // alpha0 = 320 W/(m2 K), A = 0.75 m2 (erad2450.md steel -> oil), k_w = 0, beta = 0.3, w_ref = 100 rad/s:
  //   w = 0:        alpha = 320
  //   w = 100:      alpha = 320 (1 + 0.3 * 1) = 416
  //   w = 400:      alpha = 320 (1 + 0.3 * 2) = 512        (also w = -400: only |w| counts)
  // The smooth sqrt(|w|) is low by 0.75 (w_eps/w)^2 = 7.5e-7 at w = 100 (alpha - 7.2e-5), less at 400.
  // Q = alpha A (T_solid - T_fluid) with 350 K / 330 K: 4800 W, 6240 W, 7680 W.
  Model m("f");
  auto& solid = m.add<FixedTemperature>("solid", 350.0);
  auto& conv = m.add<SpeedDependentConvection>("conv", 320.0, 0.75);
  auto& fluid = m.add<FixedTemperature>("fluid", 330.0);
  auto& w = m.add<Constant>("w", 0.0, "rad/s");
  m.connect(solid.port, conv.solid);
  m.connect(conv.fluid, fluid.port);
  m.connect(w.y, conv.w);
  SteadyStateSolver solver(m);
  // Nominal (k_w = 0, beta = 0): plain convection at any speed.
  m.parameters().set("f.w.k", 400.0);
  EXPECT_NEAR(value(m, solver.solve().y, "f.fluid.Q_flow"), 4800.0, 1e-9);
  m.parameters().set("f.conv.effect.h_speed", 0.3);
  const double cases[][3] = {{0.0, 320.0, 4800.0}, {100.0, 416.0, 6240.0}, {400.0, 512.0, 7680.0}, {-400.0, 512.0, 7680.0}};
  for (const auto& c : cases) {
    EXPECT_NEAR(conv.coefficient(c[0]) / c[1], 1.0, 1e-6) << "w = " << c[0];
    m.parameters().set("f.w.k", c[0]);
    EXPECT_NEAR(value(m, solver.solve().y, "f.fluid.Q_flow") / c[2], 1.0, 1e-6) << "w = " << c[0];
  }
  EXPECT_EQ(conv.coefficient(0.0), 320.0);
  // A nominal splash gain k_w = 0.2 adds to beta: w = 400 -> 320 (1 + 0.5 * 2) = 640.
  m.parameters().set("f.conv.k_w", 0.2);
  EXPECT_NEAR(conv.coefficient(400.0) / 640.0, 1.0, 1e-6);
}

// (g) effect.extra_mass: C (1 + beta) doubles the time constant at beta = 1.
TEST(ThermalComponents, ExtraMassEffectDoublesTheTimeConstant) {
  // C = 1000 J/K, G = 5 W/K: tau = 200 s nominal, 400 s at beta = 1; T0 - T_amb = 80 K:
  // T - T_amb = 80 e^(-t/400), e.g. t = 400 s: 29.430355 K (nominal: 80 e^-2 = 10.826822 K).
  // The oil (default fill, C = 2035.5984 J/K) through G = 5 W/K: tau = 407.11968 s -> 814.23936 s at beta = 1.
  Model m("g");
  auto& cap = m.add<ThermalCapacity>("cap", 1000.0, 373.15);
  auto& conv = m.add<Convection>("conv", 10.0, 0.5);
  auto& oil = m.add<OilVolume>("oil", 373.15);
  auto& conv_oil = m.add<Convection>("conv_oil", 10.0, 0.5);
  auto& amb = m.add<FixedTemperature>("amb", 293.15);
  m.connect(cap.port, conv.solid);
  m.connect(oil.port, conv_oil.solid);
  m.connect(conv.fluid, amb.port);
  m.connect(conv_oil.fluid, amb.port);
  m.parameters().set("g.cap.effect.extra_mass", 1.0);
  m.parameters().set("g.oil.effect.extra_mass", 1.0);
  EXPECT_NEAR(cap.heat_capacity(300.0), 2000.0, 1e-12);
  EXPECT_NEAR(oil.heat_capacity(300.0), 4071.1968, 1e-9);
  TransientSolver solver(m, tight());
  const Result r = solver.simulate(0.0, TransientSolver::grid(0.0, 1600.0, 50.0));
  for (double t : {200.0, 400.0, 800.0, 1600.0}) {
    EXPECT_NEAR((test::at(r, "g.cap.port.T", t) - 293.15) / (80.0 * std::exp(-t / 400.0)), 1.0, 1e-6) << "t = " << t;
    EXPECT_NEAR((test::at(r, "g.oil.port.T", t) - 293.15) / (80.0 * std::exp(-t / 814.23936)), 1.0, 1e-6) << "t = " << t;
  }
  EXPECT_NEAR(test::at(r, "g.cap.port.T", 400.0) - 293.15, 29.430355, 1e-6);
}

// Conduction and the housing formula of physics.md 9: k = 1 / (1/alpha_i + s/lambda + 1/alpha_a).
TEST(ThermalComponents, ConvectionConductionConvectionGivesHousingTransferCoefficient) {
  // alpha_i = 300 W/(m2 K) (oil -> housing), lambda = 160 W/(m K) (aluminium, illustrative), s = 6 mm,
  // alpha_a = 20 W/(m2 K) (still air), A = 0.6 m2 (erad2450.md housing), oil 80 degC, ambient 30 degC:
  //   1/k = 1/300 + 0.006/160 + 1/20 = 0.00333333 + 0.0000375 + 0.05 = 0.05337083 -> k = 18.736826 W/(m2 K)
  //   Q = k A dT = 18.736826 * 0.6 * 50 = 562.104770 W.
  // The wall alone: lambda A / s = 160 * 0.6 / 0.006 = 16000 W/K.
  Model m("h");
  auto& oil = m.add<FixedTemperature>("oil", 353.15);
  auto& in = m.add<Convection>("alpha_i", 300.0, 0.6);
  auto& wall = m.add<ThermalConduction>("wall", 160.0, 0.6, 0.006);
  auto& out = m.add<Convection>("alpha_a", 20.0, 0.6);
  auto& amb = m.add<FixedTemperature>("amb", 303.15);
  m.connect(oil.port, in.solid);
  m.connect(in.fluid, wall.port_a);
  m.connect(wall.port_b, out.solid);
  m.connect(out.fluid, amb.port);
  SteadyStateSolver solver(m);
  const auto res = solver.solve();
  const double Q = value(m, res.y, "h.amb.Q_flow");
  EXPECT_NEAR(Q, 562.104770, 1e-6);
  // The wall's temperature drop is Q / 16000 W/K = 0.035131548 K.
  EXPECT_NEAR(value(m, res.y, "h.wall.port_a.T") - value(m, res.y, "h.wall.port_b.T"), Q / 16000.0, 1e-9);
}

}  // namespace
}  // namespace edrive
