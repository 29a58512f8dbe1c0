// The per-run state of an assembled model (lib/workspace.h): workspaces of one model do not share modes,
// scratch or warnings, and a run that switches modes leaves the next run's start untouched.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "components/losses/churning_changenet.h"
#include "components/rotary/inertia.h"
#include "components/rotary/speed_source.h"
#include "components/rotary/torque_source.h"
#include "components/signal/constant.h"
#include "components/signal/step.h"
#include "components/thermal/fixed_temperature.h"
#include "components/vehicle/battery.h"
#include "lib/error.h"
#include "solver/steady_state_solver.h"
#include "solver/transient_solver.h"
#include "tests/test_support.h"

namespace edrive {
namespace {

// A 3 N m torque step at t = 0.5 s (a mode, off at the start) into J = 1.5 kg m2 at rest:
// w = 0 before the step and w = 3 / 1.5 (t - 0.5) = 2 (t - 0.5) rad/s after it.
struct StepDrive {
  StepDrive() : m("sd") {
    auto& step = m.add<Step>("step", 3.0, 0.0, 0.5, "N.m");
    auto& src = m.add<TorqueSource>("src");
    auto& J = m.add<Inertia>("J", 1.5, 0.0);
    m.connect(step.y, src.tau);
    m.connect(src.flange, J.flange_a);
    m.assemble();
    step_row = row_containing("sd.step");
    balance_row = row_containing("torque balance");
  }
  int row_containing(const std::string& fragment) const {
    for (int i = 0; i < m.size(); ++i)
      if (m.equations()[static_cast<std::size_t>(i)].name.find(fragment) != std::string::npos) return i;
    ADD_FAILURE() << "no equation with '" << fragment << "'";
    return 0;
  }
  // step.y = 1 N m, w = 2 rad/s, w' = 4 rad/s2.
  std::vector<double> y() const { return state(1.0, 2.0); }
  std::vector<double> yp() const { return state(0.0, 4.0); }
  std::vector<double> state(double step_y, double w) const {
    std::vector<double> v(static_cast<std::size_t>(m.size()), 0.0);
    v[static_cast<std::size_t>(m.index_of("sd.step.y"))] = step_y;
    v[static_cast<std::size_t>(m.index_of("sd.J.flange_a.w"))] = w;
    return v;
  }
  Model m;
  int step_row = 0, balance_row = 0;
};

void set_step_on(const Model& m, Workspace& ws) {
  ws.modes()[static_cast<std::size_t>(m.find_component("sd.step")->layout().mode_base)] = 1;
}

TEST(Workspace, TwoWorkspacesEvaluatedAlternatelyMatchOneUsedAlone) {
  StepDrive d;
  const auto y = d.y(), yp = d.yp();
  const auto n = static_cast<std::size_t>(d.m.size());
  const auto nnz = static_cast<std::size_t>(d.m.jacobian_pattern().nnz());
  Workspace off = d.m.make_workspace(), on = d.m.make_workspace();
  set_step_on(d.m, on);
  std::vector<double> F_off(n), F_on(n), J_off(nnz), J_on(nnz);
  for (int round = 0; round < 3; ++round) {  // off, on, off, on, ...: each keeps its own modes and scratch
    d.m.residual(off, 0.2, y.data(), yp.data(), F_off.data());
    d.m.jacobian(off, 0.2, y.data(), yp.data(), 10.0, J_off.data());
    d.m.residual(on, 0.2, y.data(), yp.data(), F_on.data());
    d.m.jacobian(on, 0.2, y.data(), yp.data(), 10.0, J_on.data());
  }
  Workspace alone = d.m.make_workspace();
  set_step_on(d.m, alone);
  std::vector<double> F_alone(n), J_alone(nnz);
  d.m.residual(alone, 0.2, y.data(), yp.data(), F_alone.data());
  d.m.jacobian(alone, 0.2, y.data(), yp.data(), 10.0, J_alone.data());
  EXPECT_EQ(F_on, F_alone);
  EXPECT_EQ(J_on, J_alone);
  // By hand: the step's output row is y - (offset + height if on): 1 - 0 = 1 off, 1 - 3 = -2 on; the torque
  // balance J w' - tau = 1.5 * 4 - 1 = 5 in both (it reads the signal's unknown, not the mode).
  EXPECT_DOUBLE_EQ(F_off[static_cast<std::size_t>(d.step_row)], 1.0);
  EXPECT_DOUBLE_EQ(F_on[static_cast<std::size_t>(d.step_row)], -2.0);
  EXPECT_DOUBLE_EQ(F_off[static_cast<std::size_t>(d.balance_row)], 5.0);
  EXPECT_DOUBLE_EQ(F_on[static_cast<std::size_t>(d.balance_row)], 5.0);
  // dF(balance)/dw = cj J = 10 * 1.5 = 15.
  const auto k = d.m.jacobian_pattern().find(d.balance_row, d.m.index_of("sd.J.flange_a.w"));
  ASSERT_GE(k, 0);
  EXPECT_DOUBLE_EQ(J_off[static_cast<std::size_t>(k)], 15.0);
  EXPECT_EQ(J_off, J_on);  // the step's value is no slot of the Jacobian: the modes differ only in F
}

TEST(Workspace, ARunThatSwitchesModesLeavesTheNextRunsStartAtTheInitialModes) {
  StepDrive d;
  TransientOptions opt;
  opt.rtol = 1e-10;
  opt.atol = 1e-12;
  TransientSolver solver(d.m, opt);
  const Result first = solver.simulate(0.0, TransientSolver::grid(0.0, 1.0, 0.25));
  ASSERT_EQ(first.events.size(), 1u);
  EXPECT_EQ(solver.final_modes(), std::vector<int>{1});  // the first run ended with the step on
  EXPECT_NEAR(test::at(first, "sd.J.flange_a.w", 1.0), 1.0, 1e-8);  // 2 (1 - 0.5)
  // A second, shorter run: started in the step's "on" mode, w(0.25) would be 2 * 0.25 = 0.5 rad/s.
  const Result second = solver.simulate(0.0, {0.25});
  EXPECT_TRUE(second.events.empty());
  EXPECT_EQ(solver.final_modes(), std::vector<int>{0});
  EXPECT_NEAR(test::at(second, "sd.J.flange_a.w", 0.25), 0.0, 1e-12);
  EXPECT_EQ(d.m.make_workspace().modes(), std::vector<int>{0});  // the model itself holds no modes
}

TEST(Workspace, ASteadyStateSolverKeepsItsOwnModes) {
  StepDrive d;
  SteadyStateSolver steady(d.m);
  TransientSolver transient(d.m);
  transient.simulate(0.0, {1.0});  // switches the step on, in the run's own workspace
  EXPECT_EQ(transient.final_modes(), std::vector<int>{1});
  EXPECT_EQ(steady.workspace().modes(), std::vector<int>{0});
}

// A battery with R_i = 0.1 Ohm fed a constant power: P_max = U0^2 / (4 R_i) = 340^2 / 0.4 = 289 kW, so it warns
// at 300 kW and not at 100 kW.
struct BatteryRig {
  BatteryRig() : m("hv") {
    BatterySpec spec;
    spec.R_i_ohm = 0.1;
    auto& bat = m.add<Battery>("bat", spec);
    auto& p = m.add<Constant>("P", 100e3, "W");
    m.connect(p.y, bat.P_el);
    m.assemble();
  }
  std::vector<double> state_at(double P_W) const {
    std::vector<double> y = m.start_values();
    y[static_cast<std::size_t>(m.index_of("hv.P.y"))] = P_W;
    return y;
  }
  Model m;
};

TEST(Workspace, WarningsOfOneWorkspaceDoNotAppearInAnother) {
  BatteryRig rig;
  Workspace hot = rig.m.make_workspace(), cool = rig.m.make_workspace();
  const auto y_hot = rig.state_at(300e3), y_cool = rig.state_at(100e3);
  rig.m.count_warning_occasion(hot, Occasion::OperatingPoint, [] { return std::string("300 kW"); }, 0.0, y_hot.data());
  rig.m.count_warning_occasion(cool, Occasion::OperatingPoint, [] { return std::string("100 kW"); }, 0.0, y_cool.data());
  ASSERT_EQ(hot.warning_log().entries().size(), 1u);
  EXPECT_EQ(hot.warning_log().entries()[0].source, "hv.bat");
  EXPECT_EQ(hot.warning_log().entries()[0].first, "300 kW: P_el = 300000 W");
  EXPECT_TRUE(cool.warning_log().entries().empty());
  EXPECT_EQ(cool.warning_log().occasions(Occasion::OperatingPoint), 1);
  EXPECT_EQ(hot.warning_log().occasions(Occasion::OperatingPoint), 1);
}

TEST(Workspace, EachTransientRunReportsOnlyItsOwnWarnings) {
  // The churning wheel of tests/components/test_churning.cpp driven at a constant speed in 40 degC oil. At
  // 94.185 rad/s Re = 37992 > 36000 (physics.md 6.2); at 20 rad/s Re = 8068 is inside the range. The teeth ratio
  // b/h_t0 = 7.84 is outside its range at any speed. Each run records 3 output times (0, 1, 2 s); the flange
  // starts at rest (w = 0) and reaches w_ref within the source's 1 ms lag, so Re holds at 1 and 2 s only.
  Model m("ch");
  auto& churn = m.add<ChurningChangenet>("churn");
  auto& w = m.add<Constant>("w", 94.185, "rad/s");
  auto& drive = m.add<SpeedSource>("drive");
  auto& oil = m.add<FixedTemperature>("oil", 313.15);
  m.connect(w.y, drive.w_ref);
  m.connect(drive.flange, churn.flange);
  m.connect(oil.port, churn.heat_port);
  m.assemble();
  TransientSolver solver(m);
  const Result fast = solver.simulate(0.0, {1.0, 2.0});
  m.parameters().set("ch.w.k", 20.0);
  const Result slow = solver.simulate(0.0, {1.0, 2.0});
  for (const Result* r : {&fast, &slow}) {
    EXPECT_EQ(r->warnings.occasions(Occasion::OutputTime), 3);  // 6 if the second run's log held the first's
    const WarningEntry* bh = test::find_warning(r->warnings, "0.45 < b/h_t0 < 1.8");
    ASSERT_NE(bh, nullptr);
    EXPECT_EQ(bh->count, 3);
  }
  const WarningEntry* re_fast = test::find_warning(fast.warnings, "10 < Re < 36000");
  ASSERT_NE(re_fast, nullptr);
  EXPECT_EQ(re_fast->count, 2);
  EXPECT_EQ(re_fast->first.substr(0, 12), "t = 1 s: Re ");
  EXPECT_EQ(test::find_warning(slow.warnings, "10 < Re < 36000"), nullptr);
}

TEST(Workspace, BelongsToTheModelThatMadeIt) {
  StepDrive a, b;
  Workspace ws = a.m.make_workspace();
  std::vector<double> F(static_cast<std::size_t>(b.m.size()));
  const auto y = b.y(), yp = b.yp();
  test::expect_error<ModelError>([&] { b.m.residual(ws, 0.0, y.data(), yp.data(), F.data()); }, {"'sd'", "workspace"});
  Model unassembled("u");
  test::expect_error<ModelError>([&] { unassembled.make_workspace(); }, {"'u'", "not assembled"});
}

}  // namespace
}  // namespace edrive
