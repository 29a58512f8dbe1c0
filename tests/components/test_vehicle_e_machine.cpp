// EMachine: the torque-speed envelope corners (erad2450.md "Full vehicle": 245 kW, 626 N m, 16 500 rpm),
// the first-order torque lag, the efficiency map's electrical power and the loss through the heat port.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "components/rotary/speed_source.h"
#include "components/signal/constant.h"
#include "components/vehicle/e_machine.h"
#include "solver/steady_state_solver.h"
#include "solver/transient_solver.h"
#include "tests/test_support.h"

namespace edrive {
namespace {

struct Bench {
  // The machine held at speed w by a speed source, with a constant torque request.
  Bench(double w, double tau_ref, const EMachineSpec& spec = {}) : m("bench") {
    auto& ws = m.add<Constant>("w", w, "rad/s");
    auto& src = m.add<SpeedSource>("src");
    machine = &m.add<EMachine>("em", spec);
    auto& req = m.add<Constant>("req", tau_ref, "N.m");
    m.connect(ws.y, src.w_ref);
    m.connect(src.flange, machine->flange);
    m.connect(req.y, machine->tau_ref);
    m.assemble();
  }
  double steady(const std::string& out) {
    SteadyStateSolver solver(m);
    const auto res = solver.solve(0.0);
    return res.y[static_cast<std::size_t>(m.index_of("bench.em." + out))];
  }
  Model m;
  EMachine* machine = nullptr;
};

TEST(VehicleEMachine, EnvelopeCorners) {
  // Base speed 245e3 / 626 = 391.374 rad/s = 3737.3 rpm; below it 626 N m, above it P / w.
  EXPECT_NEAR(Bench(200.0, 1e4).steady("tau"), 626.0, 1e-9);
  EXPECT_NEAR(Bench(245e3 / 626.0, 1e4).steady("tau"), 626.0, 1e-9);
  // 10 000 rpm = 1047.198 rad/s: 245e3 / 1047.198 = 233.958 N m; P_el = 245 kW (efficiency 1).
  const double w10k = 10000.0 * std::numbers::pi / 30.0;
  EXPECT_NEAR(Bench(w10k, 1e4).steady("tau"), 245e3 / w10k, 1e-9);
  EXPECT_NEAR(Bench(w10k, 1e4).steady("P_el"), 245e3, 1e-6);
  // Regeneration at 1000 rad/s: -245 N m, P_el = -245 kW.
  EXPECT_NEAR(Bench(1000.0, -1e4).steady("tau"), -245.0, 1e-9);
  EXPECT_NEAR(Bench(1000.0, -1e4).steady("P_el"), -245e3, 1e-6);
  // Reverse rotation, motoring backwards (tau < 0, w < 0): the same 626 N m limit.
  EXPECT_NEAR(Bench(-200.0, -1e4).steady("tau"), -626.0, 1e-9);
  // Speed limit 16 500 rpm = 1727.876 rad/s, fade over the last 1 % (17.279 rad/s): halfway down,
  // w = 1719.237 rad/s: 0.5 * 245e3 / 1719.237 = 71.2526 N m; above w_max: 0.
  const double w_max = 16500.0 * std::numbers::pi / 30.0;
  const double w_half = w_max - 0.005 * w_max;
  EXPECT_NEAR(Bench(w_half, 1e4).steady("tau"), 0.5 * 245e3 / w_half, 1e-9);
  EXPECT_NEAR(Bench(w_half, 1e4).steady("tau"), 71.25255560989376, 1e-9);
  EXPECT_NEAR(Bench(1800.0, 1e4).steady("tau"), 0.0, 1e-12);
  // Inside the envelope the request passes unchanged.
  EXPECT_NEAR(Bench(500.0, 123.0).steady("tau"), 123.0, 1e-9);
}

TEST(VehicleEMachine, FirstOrderTorqueLag) {
  // Step request 300 N m at t = 0 from 0: tau = 300 (1 - exp(-t / 0.01)); at 20 ms: 300 (1 - e^-2) = 259.399.
  Bench b(100.0, 300.0);
  TransientOptions opt;
  opt.rtol = 1e-10;
  opt.atol = 1e-10;
  TransientSolver solver(b.m, opt);
  const Result r = solver.simulate(0.0, TransientSolver::grid(0.0, 0.04, 0.01));
  EXPECT_NEAR(test::at(r, "bench.em.tau", 0.02), 259.3994150290162, 1e-5);
  EXPECT_NEAR(test::at(r, "bench.em.tau", 0.04), 300.0 * (1.0 - std::exp(-4.0)), 1e-5);
}

TEST(VehicleEMachine, EfficiencyMapPowerBalance) {
  // Constant map eta = 0.9. Motoring 200 N m at 300 rad/s: P_mech = 60 kW, P_el = 60e3 / 0.9 = 66 666.67 W,
  // loss 6666.67 W. Generating -200 N m at 300 rad/s: P_el = -60e3 * 0.9 = -54 kW, loss 6 kW.
  EMachineSpec spec;
  spec.eta_w_rad_s = {0.0, 2000.0};
  spec.eta_tau_N_m = {0.0, 700.0};
  spec.eta_values = {0.9, 0.9, 0.9, 0.9};
  Bench mot(300.0, 200.0, spec);
  EXPECT_NEAR(mot.steady("P_el"), 60e3 / 0.9, 1e-6);
  EXPECT_NEAR(mot.steady("P_loss"), 60e3 / 0.9 - 60e3, 1e-6);
  Bench gen(300.0, -200.0, spec);
  EXPECT_NEAR(gen.steady("P_el"), -54e3, 1e-6);
  EXPECT_NEAR(gen.steady("P_loss"), 6e3, 1e-6);
  // Power balance P_el = P_mech + P_loss and the heat port carries the loss (1e-9 relative).
  SteadyStateSolver solver(mot.m);
  const auto res = solver.solve(0.0);
  auto val = [&](const std::string& n) { return mot.m.value_of(n, res.y.data()); };
  EXPECT_NEAR(val("bench.em.P_el") / (val("bench.em.tau") * 300.0 + val("bench.em.P_loss")), 1.0, 1e-9);
  EXPECT_NEAR(val("bench.em.heat_port_sink.Q_flow") / val("bench.em.P_loss"), 1.0, 1e-9);
  // Without a map: efficiency 1, no loss.
  EXPECT_NEAR(Bench(300.0, 200.0).steady("P_loss"), 0.0, 1e-12);
}

TEST(VehicleEMachine, InvalidEfficiencyThrows) {
  EMachineSpec spec;
  spec.eta_w_rad_s = {0.0, 2000.0};
  spec.eta_tau_N_m = {0.0, 700.0};
  spec.eta_values = {0.9, 1.2, 0.9, 0.9};
  EXPECT_ANY_THROW(Bench(300.0, 200.0, spec));
  EMachineSpec neg;
  neg.T_max_N_m = -1.0;
  EXPECT_ANY_THROW(Bench(300.0, 200.0, neg));
}

}  // namespace
}  // namespace edrive
