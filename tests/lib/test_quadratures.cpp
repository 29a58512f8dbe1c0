// Integral outputs that nothing reads leave the DAE and are integrated by IDAS as quadratures
// (Component::integral_output, Model::quadratures, lib/model.cpp): the values, the bookkeeping and the errors.
#include <gtest/gtest.h>

#include <cmath>

#include "components/signal/gain.h"
#include "components/signal/integrator.h"
#include "components/signal/sine.h"
#include "lib/error.h"
#include "lib/model.h"
#include "solver/transient_solver.h"
#include "tests/test_support.h"

namespace edrive {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A differential unknown beside the meter (an integrator that a gain reads): the meters of real models sit in a
// DAE with states; a model without any is tested on its own below.
void add_state(Model& m, const SignalOutput& u) {
  auto& state = m.add<Integrator>("state", 1.0, 0.0, 1.0);
  auto& gain = m.add<Gain>("gain", 1.0);
  m.connect(u, state.u);
  m.connect(state.y, gain.u);
}

// u = sin(2 pi f t) with f = 0.5 Hz: integral_0^t u = (1 - cos(pi t)) / pi, so 2 / pi = 0.63662 at t = 1 s and
// 0 again at t = 2 s.
TEST(Quadratures, UnreadIntegratorIsAQuadratureWithTheAnalyticIntegral) {
  Model m("q");
  SineSpec spec;
  spec.f_Hz = 0.5;
  auto& u = m.add<Sine>("u", spec);
  auto& work = m.add<Integrator>("work", 1.0, 0.0, 1.0);
  m.connect(u.y, work.u);
  add_state(m, u.y);
  m.assemble();
  ASSERT_EQ(m.num_quadratures(), 1);
  EXPECT_EQ(m.quadratures()[0].name, "q.work.y");
  EXPECT_EQ(m.size(), 3);  // the sine's output, the state and the gain's output; the meter is not an unknown
  TransientOptions opt;
  opt.rtol = 1e-9;
  opt.atol = 1e-12;
  TransientSolver solver(m, opt);
  const Result r = solver.simulate(0.0, TransientSolver::grid(0.0, 2.0, 0.25));
  for (std::size_t k = 0; k < r.num_samples(); ++k) {
    const double t = r.times()[k];
    EXPECT_NEAR(r.value(k, r.column_index("q.work.y")), (1.0 - std::cos(kPi * t)) / kPi, 1e-7) << "t = " << t;
  }
  EXPECT_NEAR(r.final_value("q.work.y"), 0.0, 1e-7);
  test::expect_error<ModelError>([&] { m.value_of("q.work.y", m.start_values().data()); }, {"q.work.y", "quadrature"});
}

// An integrator whose output feeds another component stays a differential unknown: y' = u, z = 2 y.
TEST(Quadratures, IntegratorThatIsReadStaysAnUnknown) {
  Model m("q");
  SineSpec spec;
  spec.f_Hz = 0.5;
  auto& u = m.add<Sine>("u", spec);
  auto& y = m.add<Integrator>("y", 1.0, 0.0, 1.0);
  auto& z = m.add<Gain>("z", 2.0);
  m.connect(u.y, y.u);
  m.connect(y.y, z.u);
  m.assemble();
  EXPECT_EQ(m.num_quadratures(), 0);
  EXPECT_EQ(m.size(), 3);
  TransientSolver solver(m, TransientOptions{});
  const Result r = solver.simulate(0.0, {1.0});
  EXPECT_NEAR(r.final_value("q.y.y"), 2.0 / kPi, 1e-5);
  EXPECT_NEAR(r.final_value("q.z.y"), 4.0 / kPi, 1e-5);
}

// A quadrature continues through the restarts of an event: a sine starting at t = 0.5 s (a located event) with
// amplitude 3 integrates to 3 (1 - cos(pi (t - 0.5))) / pi: 3 / pi = 0.95493 at t = 1 s.
TEST(Quadratures, ContinueThroughAnEvent) {
  Model m("q");
  SineSpec spec;
  spec.amplitude = 3.0;
  spec.f_Hz = 0.5;
  spec.start_time_s = 0.5;
  auto& u = m.add<Sine>("u", spec);
  auto& work = m.add<Integrator>("work", 1.0, 0.0, 1.0);
  m.connect(u.y, work.u);
  add_state(m, u.y);
  m.assemble();
  TransientOptions opt;
  opt.rtol = 1e-9;
  opt.atol = 1e-12;
  TransientSolver solver(m, opt);
  const Result r = solver.simulate(0.0, TransientSolver::grid(0.0, 1.5, 0.1));
  EXPECT_GE(r.stats.events, 1);
  EXPECT_NEAR(r.value(10, r.column_index("q.work.y")), 3.0 / kPi, 1e-7);                                // t = 1 s
  EXPECT_NEAR(r.final_value("q.work.y"), 3.0 * (1.0 - std::cos(kPi * 1.0)) / kPi, 1e-7);               // t = 1.5 s
}

// Tolerances by name reach the quadratures too; a name that is neither an unknown nor a quadrature is an error.
TEST(Quadratures, AbsoluteToleranceByName) {
  Model m("q");
  auto& u = m.add<Sine>("u", SineSpec{});
  auto& work = m.add<Integrator>("work", 1.0, 0.0, 1.0);
  m.connect(u.y, work.u);
  add_state(m, u.y);
  m.assemble();
  TransientOptions loose;
  loose.suppress_algebraic_error_test = true;  // the step then answers to the quadrature alone
  loose.absolute_tolerances["q.work.y"] = 1e-3;
  TransientOptions tight = loose;
  tight.absolute_tolerances["q.work.y"] = 1e-12;
  const Result r_loose = TransientSolver(m, loose).simulate(0.0, {1.0});
  const Result r_tight = TransientSolver(m, tight).simulate(0.0, {1.0});
  EXPECT_LT(r_loose.stats.steps, r_tight.stats.steps);
  TransientOptions bad;
  bad.absolute_tolerances["q.work.z"] = 1e-3;
  test::expect_error<ModelError>([&] { TransientSolver(m, bad).simulate(0.0, {1.0}); }, {"q.work.z", "no such unknown"});
}

// Without any differential unknown IDAS's quadrature error control misjudges the meter (errors 1e3 x the
// tolerance, measured): such a model keeps its meters as unknowns, and the integral is right.
TEST(Quadratures, ModelWithoutStatesKeepsItsMetersAsUnknowns) {
  Model m("q");
  SineSpec spec;
  spec.f_Hz = 0.5;
  auto& u = m.add<Sine>("u", spec);
  auto& work = m.add<Integrator>("work", 1.0, 0.0, 1.0);
  m.connect(u.y, work.u);
  m.assemble();
  EXPECT_EQ(m.num_quadratures(), 0);
  EXPECT_EQ(m.size(), 2);
  TransientOptions opt;
  opt.rtol = 1e-9;
  opt.atol = 1e-12;
  const Result r = TransientSolver(m, opt).simulate(0.0, {0.25, 1.0});
  EXPECT_NEAR(r.final_value("q.work.y"), 2.0 / kPi, 1e-8);
}

}  // namespace
}  // namespace edrive
