// Forward parameter sensitivities of the transient solver (IDAS): analytic values for a heated capacity,
// central finite differences of full simulations for a nonlinear model with algebraic unknowns and for
// models with events, named errors for invalid parameters.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "components/rotary/damper.h"
#include "components/rotary/fixed.h"
#include "components/rotary/inertia.h"
#include "components/rotary/speed_sensor.h"
#include "components/rotary/torque_source.h"
#include "components/signal/constant.h"
#include "components/signal/hysteresis.h"
#include "components/signal/step.h"
#include "components/signal/sum.h"
#include "components/thermal/convection.h"
#include "components/thermal/fixed_temperature.h"
#include "components/thermal/heat_flow_source.h"
#include "components/thermal/thermal_capacity.h"
#include "lib/error.h"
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

// Model (a): a capacity C = 1000 J/K heated by P = 100 W, cooled through G = alpha A = 10 * 0.5 = 5 W/K to a
// fixed ambient T_a = 293.15 K, T(0) = T_a:
//   T(t) = T_a + P/G (1 - e^{-t/tau}),  tau = C/G = 200 s.
struct HeatedCapacity {
  explicit HeatedCapacity(double T0 = 293.15) : m("heat") {
    auto& P = m.add<Constant>("P", 100.0, "W");
    auto& heater = m.add<HeatFlowSource>("heater");
    auto& cap = m.add<ThermalCapacity>("mass", 1000.0, T0);
    auto& conv = m.add<Convection>("conv", 10.0, 0.5);
    auto& amb = m.add<FixedTemperature>("ambient", 293.15);
    m.connect(P.y, heater.Q_flow);
    m.connect(heater.port, cap.port);
    m.connect(cap.port, conv.solid);
    m.connect(conv.fluid, amb.port);
    m.assemble();
  }
  Model m;
};

TEST(ForwardSensitivity, HeatedCapacityMatchesAnalyticDerivatives) {
  HeatedCapacity h;
  TransientSolver solver(h.m, tight());
  solver.enable_sensitivities(std::vector<std::string>{"heat.conv.alpha", "heat.mass.C", "heat.P.k"});
  const Result r = solver.simulate(0.0, TransientSolver::grid(0.0, 600.0, 25.0));
  const SensitivityResult& s = solver.sensitivities();
  ASSERT_EQ(s.num_samples(), r.num_samples());
  ASSERT_EQ(s.num_parameters(), 3);
  EXPECT_EQ(s.parameter_names()[1], "heat.mass.C");
  const int iT = h.m.index_of("heat.mass.port.T");
  const int iQ = h.m.index_of("heat.ambient.Q_flow");
  const double P = 100.0, G = 5.0, C = 1000.0, A = 0.5;
  // At t0: T(0) = T_a is a fixed start and Q_amb(0) = G (T - T_a) = 0, so their sensitivities are zero; the
  // algebraic signal P.y = P.k has d(P.y)/d(P.k) = 1 (made consistent by IDACalcIC from the start value 0).
  const int iP = h.m.index_of("heat.P.y");
  for (int j = 0; j < 3; ++j) {
    EXPECT_NEAR(s.value(0, j, iT), 0.0, 1e-12);
    EXPECT_NEAR(s.value(0, j, iQ), 0.0, 1e-9);
    EXPECT_NEAR(s.value(0, j, iP), j == 2 ? 1.0 : 0.0, 1e-9);
  }
  // Hand values at t = tau = 200 s (e = e^{-1} = 0.3678794):
  //   dT/dP     = (1 - e)/G                                  = 0.6321206 / 5             =  0.1264241 K/W
  //   dT/dG     = -P/G^2 (1 - e) + P/G (t/C) e               = -2.5284822 + 1.4715178    = -1.0569644
  //   dT/dalpha = A dT/dG                                                                = -0.5284822 K/(W/(m2 K))
  //   dT/dC     = -(P t / C^2) e                             = -0.02 * 0.3678794         = -0.0073576 K/(J/K)
  //   dQ_amb/dP = G dT/dP = 1 - e                                                       =  0.6321206
  const std::size_t k200 = test::sample_at(r, 200.0);
  EXPECT_NEAR(s.value(k200, 2, iT), 0.1264241, 1e-6);
  EXPECT_NEAR(s.value(k200, 0, iT), -0.5284822, 1e-6);
  EXPECT_NEAR(s.value(k200, 1, iT), -0.0073576, 1e-7);
  EXPECT_NEAR(s.value(k200, 2, iQ), 0.6321206, 1e-6);
  // The closed forms at several times, to 1e-5 relative.
  for (double t : {25.0, 100.0, 200.0, 400.0, 600.0}) {
    const double e = std::exp(-t * G / C);
    const double dT_dP = (1.0 - e) / G;
    const double dT_dG = -P / (G * G) * (1.0 - e) + P / G * (t / C) * e;
    const double dT_dalpha = A * dT_dG;
    const double dT_dC = -(P * t / (C * C)) * e;
    const std::size_t k = test::sample_at(r, t);
    ASSERT_NEAR(r.times()[k], t, 1e-12);
    EXPECT_NEAR(s.value(k, 0, iT) / dT_dalpha, 1.0, 1e-5) << "t = " << t;
    EXPECT_NEAR(s.value(k, 1, iT) / dT_dC, 1.0, 1e-5) << "t = " << t;
    EXPECT_NEAR(s.value(k, 2, iT) / dT_dP, 1.0, 1e-5) << "t = " << t;
    // Algebraic unknown: Q_amb = G (T - T_a) -> dQ/dalpha = A (T - T_a) + G dT/dalpha.
    const double dQ_dalpha = A * P / G * (1.0 - e) + G * dT_dalpha;
    EXPECT_NEAR(s.value(k, 0, iQ) / dQ_dalpha, 1.0, 1e-5) << "t = " << t;
  }
  // The series helper by names gives the same numbers.
  const auto series = s.series("heat.mass.port.T", "heat.P.k");
  ASSERT_EQ(series.size(), s.num_samples());
  EXPECT_DOUBLE_EQ(series[k200], s.value(k200, 2, iT));
  EXPECT_GT(s.stats.residual_calls, 0);
  EXPECT_GT(s.stats.jacobian_evaluations, 0);
  EXPECT_LE(s.stats.jacobian_evaluations, s.stats.residual_calls);
}

TEST(ForwardSensitivity, InitialSensitivityOfAParameterStartValue) {
  // d/dT_a with T(0) = 333.15 K fixed (not a parameter): T = T_a + (T0 - T_a) e^{-t/tau} + P/G (1 - e^{-t/tau})
  // -> dT/dT_a = 1 - e^{-t/tau}; at t = 200 s: 0.6321206. The ambient's own temperature starts at T_a, so its
  // initial sensitivity is 1 (passed by the caller) and stays 1.
  // (Not started at the equilibrium T0 = T_a + P/G = 313.15 K: with an exactly stationary state IDAS keeps
  // order 1, and the sensitivity error test then forces ~1e5 tiny steps; see SensitivityOptions.)
  HeatedCapacity h(333.15);
  TransientSolver solver(h.m, tight());
  const int ia = h.m.index_of("heat.ambient.port.T");
  SensitivityOptions so;
  so.initial.assign(1, std::vector<double>(static_cast<std::size_t>(h.m.size()), 0.0));
  so.initial[0][static_cast<std::size_t>(ia)] = 1.0;
  solver.enable_sensitivities(std::vector<std::string>{"heat.ambient.T"}, so);
  const Result r = solver.simulate(0.0, TransientSolver::grid(0.0, 400.0, 50.0));
  const SensitivityResult& s = solver.sensitivities();
  const int iT = h.m.index_of("heat.mass.port.T");
  EXPECT_NEAR(s.value(0, 0, ia), 1.0, 1e-12);
  EXPECT_NEAR(s.value(0, 0, iT), 0.0, 1e-12);
  for (double t : {50.0, 200.0, 400.0}) {
    const std::size_t k = test::sample_at(r, t);
    EXPECT_NEAR(s.value(k, 0, iT), 1.0 - std::exp(-t / 200.0), 1e-6) << "t = " << t;
    EXPECT_NEAR(s.value(k, 0, ia), 1.0, 1e-8) << "t = " << t;
  }
}

// Model (b), nonlinear with algebraic unknowns: a torque T = 2 N m drives J = 0.05 kg m2 against a viscous
// bearing loss d = 0.01 N m s/rad to the housing; its heat d w^2 warms an oil capacity C = 500 J/K
// (T0 = 313.15 K) that convects (alpha = 20 W/(m2 K), A = 0.1 m2, G = 2 W/K) to a fixed 293.15 K ambient:
//   J w' = T - d w,   C T_oil' = d w^2 - G (T_oil - T_a).
// Algebraic unknowns: the housing's reaction torque, the ambient's heat flow, the signal T.
struct HeatedDrive {
  HeatedDrive() : m("drive") {
    auto& T = m.add<Constant>("T", 2.0, "N.m");
    auto& src = m.add<TorqueSource>("src");
    auto& J = m.add<Inertia>("J", 0.05, 0.0);
    auto& loss = m.add<Damper>("loss", 0.01);
    auto& housing = m.add<Fixed>("housing");
    auto& oil = m.add<ThermalCapacity>("oil", 500.0, 313.15);
    auto& conv = m.add<Convection>("conv", 20.0, 0.1);
    auto& amb = m.add<FixedTemperature>("ambient", 293.15);
    m.connect(T.y, src.tau);
    m.connect(src.flange, J.flange_a);
    m.connect(J.flange_b, loss.flange_a);
    m.connect(loss.flange_b, housing.flange);
    m.connect(loss.heat_port, oil.port);
    m.connect(oil.port, conv.solid);
    m.connect(conv.fluid, amb.port);
    m.assemble();
  }
  Model m;
};

// Central difference of a whole simulation: (y(p (1 + h)) - y(p (1 - h))) / (2 h p), for every sample and unknown.
std::vector<double> finite_difference(Model& m, const std::string& param, double rel_step,
                                      const std::function<Result(Model&)>& run) {
  const double p0 = m.parameters().value(param);
  const double dp = rel_step * std::abs(p0);
  m.parameters().set(param, p0 + dp);
  const Result rp = run(m);
  m.parameters().set(param, p0 - dp);
  const Result rm = run(m);
  m.parameters().set(param, p0);
  std::vector<double> fd(rp.num_samples() * static_cast<std::size_t>(m.size()));
  for (std::size_t k = 0; k < rp.num_samples(); ++k)
    for (int i = 0; i < m.size(); ++i)
      fd[k * static_cast<std::size_t>(m.size()) + static_cast<std::size_t>(i)] = (rp.value(k, i) - rm.value(k, i)) / (2.0 * dp);
  return fd;
}

// |s - fd| at the samples for which `use(k)`, relative to the largest |fd| of that unknown, with a floor
// 1e-5 (max |y_i| + 1) / |p_j|: the noise of the difference quotient, solver error ~1e-9 |y| over 2 h p = 2e-4 p.
void expect_matches_fd(const Model& m, const Result& r, const SensitivityResult& s, int j, const std::vector<double>& fd,
                       double rel_tol, const std::function<bool(std::size_t)>& use = [](std::size_t) { return true; }) {
  const double p_abs = std::max(std::abs(m.parameters().value(s.parameter_indices()[static_cast<std::size_t>(j)])), 1e-300);
  const auto n = static_cast<std::size_t>(m.size());
  for (std::size_t i = 0; i < n; ++i) {
    double scale = 0.0, y_scale = 0.0;
    for (std::size_t k = 0; k < r.num_samples(); ++k) {
      if (!use(k)) continue;
      scale = std::max(scale, std::abs(fd[k * n + i]));
      y_scale = std::max(y_scale, std::abs(r.value(k, static_cast<int>(i))));
    }
    const double floor = 1e-5 * (y_scale + 1.0) / p_abs;
    for (std::size_t k = 0; k < r.num_samples(); ++k) {
      if (!use(k)) continue;
      EXPECT_NEAR(s.value(k, j, static_cast<int>(i)), fd[k * n + i], rel_tol * scale + floor)
          << "d " << s.unknown_names()[i] << " / d " << s.parameter_names()[static_cast<std::size_t>(j)] << " at t = " << r.times()[k];
    }
  }
}

TEST(ForwardSensitivity, NonlinearDriveWithAlgebraicUnknownsMatchesFiniteDifferences) {
  HeatedDrive d;
  const auto grid = TransientSolver::grid(0.0, 20.0, 0.5);
  const std::vector<std::string> params = {"drive.loss.d", "drive.J.J", "drive.conv.alpha", "drive.oil.C"};
  TransientSolver solver(d.m, tight());
  solver.enable_sensitivities(params);
  const Result r = solver.simulate(0.0, grid);
  const SensitivityResult s = solver.sensitivities();
  // Consistent initial sensitivity of an algebraic unknown (made by IDACalcIC): Q_amb = G (T_oil - T_a), so
  // at t0 dQ_amb/dalpha = A (T0 - T_a) = 0.1 * 20 = 2 W per W/(m2 K) (dT_oil/dalpha(0) = 0, a fixed start).
  const int iQ = d.m.index_of("drive.ambient.Q_flow");
  EXPECT_NEAR(s.value(0, 2, iQ), 2.0, 1e-9);
  // Speed, analytic: w = T/d (1 - e^{-t d/J}), so dw/dd = -T/d^2 (1 - e^{-t/5}) + (T/d)(t/J) e^{-t/5};
  // at t = 5 s: -20000 * 0.6321206 + 200 * 100 * 0.3678794 = -12642.41 + 7357.59 = -5284.82 (rad/s)/(N m s/rad).
  const auto [iw, fw] = d.m.across("drive.J.flange_a.w");
  const std::size_t k5 = test::sample_at(r, 5.0);
  EXPECT_NEAR(fw * s.value(k5, 0, iw) / -5284.822, 1.0, 1e-5);
  // Every unknown at every sample against central differences of two full simulations (relative step 1e-4:
  // truncation ~1e-8, solver noise ~rtol / 1e-4 = 1e-6 relative).
  auto run = [&](Model& m) { TransientSolver plain(m, tight()); return plain.simulate(0.0, grid); };
  for (std::size_t j = 0; j < params.size(); ++j) {
    const auto fd = finite_difference(d.m, params[j], 1e-4, run);
    expect_matches_fd(d.m, r, s, static_cast<int>(j), fd, 2e-5);
  }
  // The oil temperature really depends on all four (non-trivial sensitivities at t = 20 s).
  const int iT = d.m.index_of("drive.oil.port.T");
  for (int j = 0; j < 4; ++j) EXPECT_GT(std::abs(s.value(s.num_samples() - 1, j, iT)), 1e-6) << params[static_cast<std::size_t>(j)];
}

TEST(ForwardSensitivity, SimultaneousAndUncontrolledVariantsAgree) {
  HeatedDrive d;
  const auto grid = TransientSolver::grid(0.0, 10.0, 1.0);
  const std::vector<std::string> params = {"drive.loss.d", "drive.conv.alpha"};
  TransientSolver ref(d.m, tight());
  ref.enable_sensitivities(params);
  ref.simulate(0.0, grid);
  const SensitivityResult s_ref = ref.sensitivities();
  SensitivityOptions sim;
  sim.staggered = false;
  SensitivityOptions loose;
  loose.error_control = false;
  for (const SensitivityOptions& o : {sim, loose}) {
    TransientSolver solver(d.m, tight());
    solver.enable_sensitivities(params, o);
    solver.simulate(0.0, grid);
    const SensitivityResult& s = solver.sensitivities();
    ASSERT_EQ(s.num_samples(), s_ref.num_samples());
    for (std::size_t k = 0; k < s.num_samples(); ++k)
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < d.m.size(); ++i) {
          const double a = s.value(k, j, i), b = s_ref.value(k, j, i);
          EXPECT_NEAR(a, b, 1e-4 * std::abs(b) + 1e-6) << s.unknown_names()[static_cast<std::size_t>(i)] << " staggered " << o.staggered;
        }
  }
}

TEST(ForwardSensitivity, DisabledByDefaultAndAfterDisable) {
  HeatedCapacity h;
  TransientSolver solver(h.m, tight());
  EXPECT_FALSE(solver.sensitivities_enabled());
  solver.simulate(0.0, {50.0});
  EXPECT_TRUE(solver.sensitivities().empty());
  solver.enable_sensitivities(std::vector<int>{h.m.parameters().index_of("heat.P.k")});
  EXPECT_TRUE(solver.sensitivities_enabled());
  solver.simulate(0.0, {50.0});
  EXPECT_EQ(solver.sensitivities().num_samples(), 2u);
  solver.disable_sensitivities();
  solver.simulate(0.0, {50.0});
  EXPECT_TRUE(solver.sensitivities().empty());
}

// Model (c1): a 3 N m step at t = 0.37 s into J = 1.5 kg m2 (a located time event with re-initialisation):
//   w = height/J (t - 0.37) after the step -> dw/dJ = -height/J^2 (t - 0.37), dw/dheight = (t - 0.37)/J.
// At t = 1 s: dw/dJ = -3/2.25 * 0.63 = -0.84, dw/dheight = 0.63/1.5 = 0.42. The event time does not depend on
// J or the height, so the sensitivities are exact after the event too.
TEST(ForwardSensitivity, TimeEventReinitialisesSensitivities) {
  Model m("st");
  auto& step = m.add<Step>("step", 3.0, 0.0, 0.37, "N.m");
  auto& src = m.add<TorqueSource>("src");
  auto& J = m.add<Inertia>("J", 1.5, 0.0);
  m.connect(step.y, src.tau);
  m.connect(src.flange, J.flange_a);
  m.assemble();
  const auto grid = TransientSolver::grid(0.0, 1.0, 0.1);
  const std::vector<std::string> params = {"st.J.J", "st.step.height"};
  TransientSolver solver(m, tight());
  solver.enable_sensitivities(params);
  const Result r = solver.simulate(0.0, grid);
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_NEAR(r.events[0].time, 0.37, 1e-8);
  EXPECT_EQ(r.stats.reinitialisations, 1);
  const SensitivityResult& s = solver.sensitivities();
  const auto [iw, fw] = m.across("st.J.flange_a.w");
  const std::size_t k1 = test::sample_at(r, 1.0), k03 = test::sample_at(r, 0.3);
  EXPECT_NEAR(fw * s.value(k1, 0, iw), -0.84, 1e-7);
  EXPECT_NEAR(fw * s.value(k1, 1, iw), 0.42, 1e-7);
  EXPECT_NEAR(fw * s.value(k03, 0, iw), 0.0, 1e-12);
  EXPECT_NEAR(fw * s.value(k03, 1, iw), 0.0, 1e-12);
  // The torque signal (algebraic) jumps at the step: d tau / d height = 1 after it, 0 before.
  const int itau = m.index_of("st.step.y");
  EXPECT_NEAR(s.value(k1, 1, itau), 1.0, 1e-9);
  EXPECT_NEAR(s.value(k03, 1, itau), 0.0, 1e-12);
  auto run = [&](Model& mm) { TransientSolver plain(mm, tight()); return plain.simulate(0.0, grid); };
  for (std::size_t j = 0; j < params.size(); ++j) expect_matches_fd(m, r, s, static_cast<int>(j), finite_difference(m, params[j], 1e-4, run), 2e-5);
}

// Model (c2), a state event whose time depends on the parameter: J = 2 kg m2 driven by 4 N m, w = 2 t, until a
// hysteresis switch at w = 10 rad/s (t_e = 10 J / 4 = 5 s) cuts the torque. Before the event dw/dJ = -4 t/J^2
// = -t (at t = 4 s: -4). After it the true dw/dJ is 0 (w stays at the threshold 10): the jump
// s(t_e+) - s(t_e-) = (w'(t_e-) - w'(t_e+)) dt_e/dJ = (2 - 0) * 10/4 = 5 brings -5 to 0. That event-time term
// is not included: the solver carries s continuously, s = -t_e = -5 for t > 5 (w' = 0 after the cut, so s' = 0).
TEST(ForwardSensitivity, StateEventRunsAndMatchesFiniteDifferencesBeforeTheEvent) {
  Model m("ev");
  auto& one = m.add<Constant>("one", 1.0);
  auto& cut = m.add<Sum>("torque", 4.0, -4.0);
  auto& src = m.add<TorqueSource>("src");
  auto& J = m.add<Inertia>("J", 2.0, 0.0);
  auto& sensor = m.add<SpeedSensor>("w");
  auto& sw = m.add<Hysteresis>("switch", 9.0, 10.0);
  m.connect(one.y, cut.u1);
  m.connect(sw.y, cut.u2);
  m.connect(cut.y, src.tau);
  m.connect(src.flange, J.flange_a);
  m.connect(J.flange_b, sensor.flange);
  m.connect(sensor.w, sw.u);
  m.assemble();
  const auto grid = TransientSolver::grid(0.0, 8.0, 0.5);
  const std::vector<std::string> params = {"ev.J.J", "ev.one.k"};
  TransientSolver solver(m, tight());
  solver.enable_sensitivities(params);
  const Result r = solver.simulate(0.0, grid);
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_NEAR(r.events[0].time, 5.0, 1e-8);  // the state is unchanged by the sensitivities
  const SensitivityResult& s = solver.sensitivities();
  const auto [iw, fw] = m.across("ev.J.flange_a.w");
  EXPECT_NEAR(fw * s.value(test::sample_at(r, 4.0), 0, iw), -4.0, 1e-7);
  // dw/d(one.k) = 4 t / J = 2 t before the event (at t = 4 s: 8).
  EXPECT_NEAR(fw * s.value(test::sample_at(r, 4.0), 1, iw), 8.0, 1e-7);
  // Away from (before) the event: central differences of full simulations.
  auto run = [&](Model& mm) { TransientSolver plain(mm, tight()); return plain.simulate(0.0, grid); };
  auto before = [&](std::size_t k) { return r.times()[k] < 4.9; };
  for (std::size_t j = 0; j < params.size(); ++j)
    expect_matches_fd(m, r, s, static_cast<int>(j), finite_difference(m, params[j], 1e-4, run), 2e-5, before);
  // Documented limitation: after the event the sensitivity is carried continuously (-t_e = -5), the event-time
  // jump (which would give the true 0) is not included.
  EXPECT_NEAR(fw * s.value(test::sample_at(r, 6.0), 0, iw), -5.0, 1e-6);
  EXPECT_NEAR(fw * s.value(test::sample_at(r, 8.0), 0, iw), -5.0, 1e-6);
}

TEST(ForwardSensitivity, InvalidParametersAreNamedErrors) {
  HeatedCapacity h;
  TransientSolver solver(h.m, tight());
  auto message = [](const std::function<void()>& f) {
    try {
      f();
    } catch (const ModelError& e) {
      return std::string(e.what());
    }
    return std::string("no ModelError");
  };
  const std::string unknown = message([&] { solver.enable_sensitivities(std::vector<std::string>{"heat.conv.alfa"}); });
  EXPECT_NE(unknown.find("'heat.conv.alfa'"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("heat.conv.alpha"), std::string::npos) << unknown;  // the component's parameters are listed
  const std::string range = message([&] { solver.enable_sensitivities(std::vector<int>{0, 999}); });
  EXPECT_NE(range.find("999"), std::string::npos) << range;
  const int ia = h.m.parameters().index_of("heat.conv.alpha");
  const std::string twice = message([&] { solver.enable_sensitivities(std::vector<int>{ia, ia}); });
  EXPECT_NE(twice.find("'heat.conv.alpha'"), std::string::npos) << twice;
  SensitivityOptions bad;
  bad.initial.assign(1, std::vector<double>(2, 0.0));
  const std::string sized = message([&] { solver.enable_sensitivities(std::vector<int>{ia}, bad); });
  EXPECT_NE(sized.find("'heat.conv.alpha'"), std::string::npos) << sized;
  EXPECT_FALSE(solver.sensitivities_enabled());  // a failed call leaves nothing enabled
  // Asking the result for a parameter that was not enabled names it.
  solver.enable_sensitivities(std::vector<std::string>{"heat.P.k"});
  solver.simulate(0.0, {50.0});
  const std::string absent = message([&] { solver.sensitivities().parameter_position("heat.mass.C"); });
  EXPECT_NE(absent.find("'heat.mass.C'"), std::string::npos) << absent;
}

}  // namespace
}  // namespace edrive
