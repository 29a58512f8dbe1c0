// Steady state of a gear train with viscous losses against the hand-calculated operating point; the solver's
// reuse of its factorisation across solves and sensitivities.
#include <gtest/gtest.h>

#include "components/rotary/damper.h"
#include "components/rotary/fixed.h"
#include "components/rotary/ideal_gear.h"
#include "components/rotary/inertia.h"
#include "components/rotary/torque_source.h"
#include "components/signal/constant.h"
#include "lib/error.h"
#include "solver/steady_state_solver.h"

namespace edrive {
namespace {

struct GearTrain {
  // T = 10 N m into shaft a (J_a = 0.1, viscous loss d1 = 0.02 N m s/rad), ratio w_a/w_b = 4,
  // shaft b (J_b = 1.2, d2 = 0.5 N m s/rad). Balance at a: T = d1 w_a + tau_a; at b: 4 tau_a = d2 w_b.
  // With w_a = 4 w_b: w_b = T / (4 d1 + d2 / 4) = 10 / 0.205 = 48.780488 rad/s, w_a = 195.121951 rad/s.
  GearTrain() : m("train") {
    auto& T = m.add<Constant>("T", 10.0, "N.m");
    auto& src = m.add<TorqueSource>("src");
    auto& Ja = m.add<Inertia>("Ja", 0.1, 0.0);
    auto& d1 = m.add<Damper>("loss_a", 0.02);
    auto& g1 = m.add<Fixed>("housing_a");
    auto& gear = m.add<IdealGear>("gear", 4.0);
    auto& Jb = m.add<Inertia>("Jb", 1.2);
    auto& d2 = m.add<Damper>("loss_b", 0.5);
    auto& g2 = m.add<Fixed>("housing_b");
    m.connect(T.y, src.tau);
    m.connect(src.flange, Ja.flange_a);
    m.connect(Ja.flange_b, d1.flange_a);
    m.connect(d1.flange_b, g1.flange);
    m.connect(Ja.flange_b, gear.flange_a);
    m.connect(gear.flange_b, Jb.flange_a);
    m.connect(Jb.flange_b, d2.flange_a);
    m.connect(d2.flange_b, g2.flange);
    m.assemble();
  }
  Model m;
};

TEST(SteadyState, GearTrainWithViscousLosses) {
  GearTrain g;
  SteadyStateSolver solver(g.m);
  const SteadyStateResult res = solver.solve(0.0);
  EXPECT_FALSE(res.used_transient_fallback);
  const auto [ia, fa] = g.m.across("train.Ja.flange_a.w");
  const auto [ib, fb] = g.m.across("train.Jb.flange_a.w");
  const double wa = fa * res.y[static_cast<std::size_t>(ia)];
  const double wb = fb * res.y[static_cast<std::size_t>(ib)];
  EXPECT_NEAR(wb, 10.0 / 0.205, 1e-9);
  EXPECT_NEAR(wa, 40.0 / 0.205, 1e-8);
  // Power balance: T w_a = d1 w_a^2 + d2 w_b^2, and it all leaves through the dampers' heat ports
  // (implicit heat sinks, since the ports are left unconnected).
  const double q = g.m.value_of("train.loss_a.heat_port_sink.Q_flow", res.y.data()) +
                   g.m.value_of("train.loss_b.heat_port_sink.Q_flow", res.y.data());
  EXPECT_NEAR(q / (10.0 * wa), 1.0, 1e-9);
  EXPECT_NEAR(0.02 * wa * wa + 0.5 * wb * wb, 10.0 * wa, 1e-7);
}

TEST(SteadyState, ImplicitFunctionSensitivityMatchesFiniteDifference) {
  // dw_b/dT = 1 / (4 d1 + d2/4) = 4.8780488 (rad/s)/(N m); dw_b/dd2 = -T/(4 (4 d1 + d2/4)^2).
  GearTrain g;
  SteadyStateSolver solver(g.m);
  const SteadyStateResult res = solver.solve(0.0);
  const auto [ib, fb] = g.m.across("train.Jb.flange_a.w");
  const int pT = g.m.parameters().index_of("train.T.k");
  const int pd2 = g.m.parameters().index_of("train.loss_b.d");
  const auto sT = solver.sensitivity(0.0, res.y, pT);
  const auto sd = solver.sensitivity(0.0, res.y, pd2);
  EXPECT_NEAR(fb * sT[static_cast<std::size_t>(ib)], 1.0 / 0.205, 1e-9);
  EXPECT_NEAR(fb * sd[static_cast<std::size_t>(ib)], -10.0 / (4.0 * 0.205 * 0.205), 1e-8);
  // Finite-difference check through a re-solve.
  const double h = 1e-5;
  g.m.parameters().set(pd2, 0.5 + h);
  const double wp = fb * solver.solve(0.0, res.y).y[static_cast<std::size_t>(ib)];
  g.m.parameters().set(pd2, 0.5 - h);
  const double wm = fb * solver.solve(0.0, res.y).y[static_cast<std::size_t>(ib)];
  EXPECT_NEAR((wp - wm) / (2.0 * h), fb * sd[static_cast<std::size_t>(ib)], 1e-5);
}

TEST(SteadyState, FactorisationKeptAcrossSolvesStillConvergesToTheNewPoint) {
  // The solver keeps its factorised dF/dy for the next solve; after a tenfold d2 and a new torque the old matrix
  // is far off, and the solver must still reach the hand-calculated point.
  GearTrain g;
  SteadyStateSolver solver(g.m);
  const SteadyStateResult first = solver.solve(0.0);
  g.m.parameters().set("train.loss_b.d", 5.0);
  g.m.parameters().set("train.T.k", 3.0);
  const SteadyStateResult res = solver.solve(0.0, first.y);
  EXPECT_FALSE(res.used_transient_fallback);
  const auto [ib, fb] = g.m.across("train.Jb.flange_a.w");
  EXPECT_NEAR(fb * res.y[static_cast<std::size_t>(ib)], 3.0 / (4.0 * 0.02 + 5.0 / 4.0), 1e-9);
}

TEST(SteadyState, SensitivityFollowsAParameterChangeAtTheSameState) {
  // The factorisation of dF/dy is reused per parameter at one state, but not after a parameter moved dF/dy:
  // dw_b/dT = 1 / (4 d1 + d2/4) at any state (the train is linear), 1 / 0.33 with d2 = 1.
  GearTrain g;
  SteadyStateSolver solver(g.m);
  const SteadyStateResult res = solver.solve(0.0);
  const auto [ib, fb] = g.m.across("train.Jb.flange_a.w");
  const int pT = g.m.parameters().index_of("train.T.k");
  EXPECT_NEAR(fb * solver.sensitivity(0.0, res.y, pT)[static_cast<std::size_t>(ib)], 1.0 / 0.205, 1e-9);
  g.m.parameters().set("train.loss_b.d", 1.0);
  EXPECT_NEAR(fb * solver.sensitivity(0.0, res.y, pT)[static_cast<std::size_t>(ib)], 1.0 / 0.33, 1e-9);
}

TEST(SteadyState, SingularModelFallsBackAndReportsWhy) {
  // A free inertia under zero torque has no unique steady speed: Newton's Jacobian is singular.
  Model m("free");
  auto& T = m.add<Constant>("T", 0.0, "N.m");
  auto& src = m.add<TorqueSource>("src");
  auto& J = m.add<Inertia>("J", 1.0, 3.0);
  m.connect(T.y, src.tau);
  m.connect(src.flange, J.flange_a);
  m.assemble();
  SteadyStateSolver solver(m);
  try {
    const auto res = solver.solve(0.0);
    FAIL() << "expected a SolverError";
  } catch (const SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("singular"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("free.J.flange_a.w"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace edrive
