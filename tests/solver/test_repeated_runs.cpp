// The run state of a transient solve: every simulate() starts from the model's declared initial modes (a fresh
// workspace), so a repeated run after one that ended switched is the same run; an event on an output time is
// recorded at that time.
#include <gtest/gtest.h>

#include "components/rotary/inertia.h"
#include "components/rotary/speed_sensor.h"
#include "components/rotary/torque_source.h"
#include "components/signal/constant.h"
#include "components/signal/hysteresis.h"
#include "components/signal/step.h"
#include "components/signal/sum.h"
#include "solver/transient_solver.h"
#include "tests/test_support.h"

namespace edrive {
namespace {

// J = 2 kg m2 driven by 4 N m until a hysteresis switch (on above 10 rad/s, off below 9) cuts the torque at
// t = 5 s; the switch then stays on (w holds 10 rad/s). Started in the "on" mode, w would stay at 0.
void build_cut_off_drive(Model& m) {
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
}

TEST(RepeatedRuns, SecondRunStartsFromTheInitialModes) {
  Model m("rr");
  build_cut_off_drive(m);
  TransientOptions opt;
  opt.rtol = 1e-10;
  opt.atol = 1e-12;
  TransientSolver solver(m, opt);
  const std::vector<int> initial_modes = m.make_workspace().modes();
  const auto grid = TransientSolver::grid(0.0, 8.0, 0.5);
  const Result first = solver.simulate(0.0, grid);
  ASSERT_NE(solver.final_modes(), initial_modes);  // the first run ended with the switch on
  const Result second = solver.simulate(0.0, grid);

  ASSERT_EQ(second.events.size(), 1u);
  ASSERT_EQ(first.events.size(), 1u);
  EXPECT_EQ(second.events[0].time, first.events[0].time);
  EXPECT_NEAR(second.events[0].time, 5.0, 1e-8);
  EXPECT_EQ(second.stats.steps, first.stats.steps);
  EXPECT_EQ(second.stats.residual_evals, first.stats.residual_evals);
  EXPECT_EQ(second.stats.reinitialisations, first.stats.reinitialisations);
  ASSERT_EQ(second.num_samples(), first.num_samples());
  const int w = first.column_index("rr.J.flange_a.w");
  for (std::size_t k = 0; k < first.num_samples(); ++k) EXPECT_EQ(second.value(k, w), first.value(k, w)) << "sample " << k;
  EXPECT_NEAR(test::at(second, "rr.J.flange_a.w", 8.0), 10.0, 1e-7);
}

TEST(RepeatedRuns, EventOnAnOutputTimeIsRecordedThere) {
  // A 3 N m step at t = 0.5 s, itself an output time, into J = 1.5 kg m2: w = 2 (t - 0.5) after it.
  Model m("eo");
  auto& step = m.add<Step>("step", 3.0, 0.0, 0.5, "N.m");
  auto& src = m.add<TorqueSource>("src");
  auto& J = m.add<Inertia>("J", 1.5, 0.0);
  m.connect(step.y, src.tau);
  m.connect(src.flange, J.flange_a);
  m.assemble();
  TransientOptions opt;
  opt.rtol = 1e-10;
  opt.atol = 1e-12;
  TransientSolver solver(m, opt);
  const Result r = solver.simulate(0.0, TransientSolver::grid(0.0, 1.0, 0.25));
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_NEAR(r.events[0].time, 0.5, 1e-9);
  ASSERT_EQ(r.num_samples(), 5u);
  EXPECT_EQ(r.times()[2], 0.5);
  EXPECT_NEAR(test::at(r, "eo.J.flange_a.w", 0.5), 0.0, 1e-9);
  EXPECT_NEAR(test::at(r, "eo.J.flange_a.w", 0.75), 0.5, 1e-8);
  EXPECT_NEAR(test::at(r, "eo.J.flange_a.w", 1.0), 1.0, 1e-8);
}

}  // namespace
}  // namespace edrive
