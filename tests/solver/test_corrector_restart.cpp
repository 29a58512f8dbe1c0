// TransientOptions::max_corrector_restarts: a corrector failure (IDA_CONV_FAIL) is an error by default; with
// restarts allowed the solver restarts from the last accepted step with consistent algebraic unknowns
// (IDACalcIC, whose Newton iteration has a line search) and goes on.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "lib/error.h"
#include "lib/model.h"
#include "solver/transient_solver.h"

namespace edrive {
namespace {

// An algebraic unknown z tied to 1 through atan(k (z - 1)) = 0, k = 20, and a state x with dx/dt = -x.
// Started from z = 0 without consistent initialisation, IDAS's corrector cannot reach z = 1: its Newton step
// from z = 0 (slope k / (1 + k^2) = 0.05) overshoots to z = 30.5, the next one back to -0.9, at every step
// size (z's equation has no time scale), so IDAS gives up with IDA_CONV_FAIL. A restart's IDACalcIC damps the
// step by its line search (to z ~ 0.95 after 5 halvings) and converges to z = 1.
class AtanTie final : public Element<AtanTie> {
 public:
  explicit AtanTie(const ComponentContext& ctx) : Element(ctx) {
    x_ = variable("x", "1", VarKind::Differential, 1.0, 1.0);
    z_ = variable("z", "1", VarKind::Algebraic, 1.0, 0.0);
    decay_ = equation("decay");
    tie_ = equation("tie");
  }
  std::string type_name() const override { return "AtanTie"; }
  template <class S>
  void residual(const LocalView<S>& v, LocalResidual<S>& r) const {
    using std::atan;
    using edrive::atan;
    r[decay_] = v.der(x_) + v(x_);
    r[tie_] = atan(20.0 * (v(z_) - 1.0));
  }

 private:
  VarRef x_, z_;
  EqRef decay_, tie_;
};

struct TieRun {
  std::string error;
  Result result;
};

TieRun run(int restarts) {
  Model m("tie");
  m.add<AtanTie>("probe");
  m.assemble();
  TransientOptions o;
  o.rtol = 1e-8;
  o.atol = 1e-10;
  o.compute_initial_conditions = false;  // start from the inconsistent z = 0 (x' = -1 is consistent)
  o.max_corrector_restarts = restarts;
  TransientSolver solver(m, o);
  std::vector<double> y0 = m.start_values(), yp0(y0.size(), 0.0);
  yp0[static_cast<std::size_t>(m.index_of("tie.probe.x"))] = -1.0;
  TieRun out;
  try {
    out.result = solver.simulate(0.0, TransientSolver::grid(0.0, 1.0, 0.1), y0, yp0);
  } catch (const SolverError& e) {
    out.error = e.what();
  }
  return out;
}

TEST(CorrectorRestart, FailureIsAnErrorByDefault) {
  const TieRun r = run(0);
  EXPECT_NE(r.error.find("IDA_CONV_FAIL"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("tie.probe"), std::string::npos) << r.error;  // names the equations and variables
}

TEST(CorrectorRestart, RestartMakesTheAlgebraicPartConsistentAndGoesOn) {
  const TieRun r = run(3);
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_EQ(r.result.stats.corrector_restarts, 1);
  ASSERT_EQ(r.result.events.size(), 1u);
  EXPECT_EQ(r.result.events[0].time, 0.0);
  EXPECT_NE(r.result.events[0].root.find("corrector failure"), std::string::npos);
  // z = 1 from then on; x = exp(-t) (the state is untouched by the restart).
  EXPECT_NEAR(r.result.final_value("tie.probe.z"), 1.0, 1e-9);
  EXPECT_NEAR(r.result.final_value("tie.probe.x"), std::exp(-1.0), 1e-6);
}

}  // namespace
}  // namespace edrive
