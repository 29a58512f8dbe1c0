// OpenDifferential (torque split, speed constraint, lossless) and SideShaft (stiffness conversion from
// N m/deg, damper power to the heat port, energy conservation of a twisted shaft ringing out).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "components/rotary/damper.h"
#include "components/rotary/fixed.h"
#include "components/rotary/inertia.h"
#include "components/rotary/torque_source.h"
#include "components/signal/constant.h"
#include "components/signal/integrator.h"
#include "components/vehicle/open_differential.h"
#include "components/vehicle/side_shaft.h"
#include "solver/steady_state_solver.h"
#include "solver/transient_solver.h"

namespace edrive {
namespace {

double across(const Model& m, const std::vector<double>& y, const std::string& name) {
  const auto [i, f] = m.across(name);
  return f * y[static_cast<std::size_t>(i)];
}

TEST(VehicleOpenDifferential, HalfTorqueEachSideAndMeanSpeed) {
  // 100 N m into the carrier (inertia 0.1 kg m2); left side loaded by a 2 N m s/rad damper, right by 4.
  // Steady state: each side 50 N m; w_l = 50 / 2 = 25 rad/s, w_r = 50 / 4 = 12.5 rad/s,
  // w_c = (25 + 12.5) / 2 = 18.75 rad/s. Power: 100 * 18.75 = 1875 W = 2 * 25^2 + 4 * 12.5^2 = 1250 + 625 W.
  Model m("diff");
  auto& T = m.add<Constant>("T", 100.0, "N.m");
  auto& src = m.add<TorqueSource>("src");
  auto& J = m.add<Inertia>("J", 0.1, 0.0);
  auto& d = m.add<OpenDifferential>("diff");
  auto& dl = m.add<Damper>("load_l", 2.0);
  auto& dr = m.add<Damper>("load_r", 4.0);
  auto& gl = m.add<Fixed>("ground_l");
  auto& gr = m.add<Fixed>("ground_r");
  m.connect(T.y, src.tau);
  m.connect(src.flange, J.flange_a);
  m.connect(J.flange_b, d.carrier);
  m.connect(d.left, dl.flange_a);
  m.connect(dl.flange_b, gl.flange);
  m.connect(d.right, dr.flange_a);
  m.connect(dr.flange_b, gr.flange);
  m.assemble();
  SteadyStateSolver solver(m);
  const auto res = solver.solve(0.0);
  EXPECT_NEAR(res.y[static_cast<std::size_t>(m.index_of("diff.diff.tau"))], 50.0, 1e-9);
  EXPECT_NEAR(across(m, res.y, "diff.diff.left.w"), 25.0, 1e-9);
  EXPECT_NEAR(across(m, res.y, "diff.diff.right.w"), 12.5, 1e-9);
  EXPECT_NEAR(across(m, res.y, "diff.diff.carrier.w"), 18.75, 1e-9);
  const double q = m.value_of("diff.load_l.heat_port_sink.Q_flow", res.y.data()) +
                   m.value_of("diff.load_r.heat_port_sink.Q_flow", res.y.data());
  EXPECT_NEAR(q / (100.0 * 18.75), 1.0, 1e-9);  // lossless differential: all input power reaches the loads
}

TEST(VehicleSideShaft, StiffnessConvertedFromNmPerDegree) {
  // c = 200 N m/deg * 180 / pi = 11 459.156 N m/rad (erad2450.md). 500 N m twists it by 500 / 200 = 2.5 deg
  // = 0.0436332 rad.
  Model m("shaft");
  auto& shaft = m.add<SideShaft>("shaft");
  auto& g = m.add<Fixed>("ground");
  auto& T = m.add<Constant>("T", 500.0, "N.m");
  auto& src = m.add<TorqueSource>("src");
  m.connect(shaft.flange_a, g.flange);
  m.connect(T.y, src.tau);
  m.connect(src.flange, shaft.flange_b);
  m.assemble();
  EXPECT_NEAR(m.parameters().value("shaft.shaft.c"), 11459.155902616465, 1e-9);
  SteadyStateSolver solver(m);
  const auto res = solver.solve(0.0);
  EXPECT_NEAR(res.y[static_cast<std::size_t>(m.index_of("shaft.shaft.phi"))], 2.5 * std::numbers::pi / 180.0, 1e-12);
  EXPECT_NEAR(res.y[static_cast<std::size_t>(m.index_of("shaft.shaft.tau"))], 500.0, 1e-9);
}

TEST(VehicleSideShaft, RingDownConservesEnergyAndDamperPowerLeavesAsHeat) {
  // A 1 kg m2 wheel on the side shaft (other end fixed), twisted by 0.01 rad and released: stored energy
  // 0.5 * 11 459.156 * 0.01^2 = 0.5729578 J. At any time: spring + kinetic + damper heat = 0.5729578 J.
  Model m("ring");
  SideShaftSpec spec;
  spec.phi_start_rad = 0.01;
  auto& shaft = m.add<SideShaft>("shaft", spec);
  auto& g = m.add<Fixed>("ground");
  auto& J = m.add<Inertia>("J", 1.0, 0.0);
  m.connect(shaft.flange_a, g.flange);
  m.connect(shaft.flange_b, J.flange_a);
  auto& heat = m.add<Integrator>("heat", 1.0, 0.0, 1e-3);
  m.connect(shaft.P_loss, heat.u);
  m.assemble();
  TransientOptions opt;
  opt.rtol = 1e-10;
  opt.atol = 1e-12;
  opt.max_step = 1e-3;
  TransientSolver solver(m, opt);
  const Result r = solver.simulate(0.0, TransientSolver::grid(0.0, 2.0, 0.1));
  const double c = 200.0 * 180.0 / std::numbers::pi;
  const double e0 = 0.5 * c * 0.01 * 0.01;
  for (std::size_t k = 1; k < r.num_samples(); ++k) {
    const double phi = r.value(k, r.column_index("ring.shaft.phi"));
    const double w = r.value(k, r.column_index("ring.J.flange_a.w"));
    const double q = r.value(k, r.column_index("ring.heat.y"));
    EXPECT_NEAR((0.5 * c * phi * phi + 0.5 * w * w + q) / e0, 1.0, 1e-6) << "t = " << r.times()[k];
    // Instantaneous: P_loss = d w_rel^2 and the heat port carries it (1e-9 relative).
    const double p = r.value(k, r.column_index("ring.shaft.P_loss"));
    if (std::abs(w) > 1e-3) {
      EXPECT_NEAR(p / (0.03 * w * w), 1.0, 1e-9);
      EXPECT_NEAR(r.value(k, r.column_index("ring.shaft.heat_port_sink.Q_flow")) / p, 1.0, 1e-9);
    }
  }
  EXPECT_GT(r.final_value("ring.heat.y"), 0.0);
}

}  // namespace
}  // namespace edrive
