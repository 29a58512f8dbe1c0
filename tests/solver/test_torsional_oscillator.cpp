// Damped torsional oscillator (inertia + spring-damper + fixed) against its closed-form solution.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "components/rotary/fixed.h"
#include "components/rotary/inertia.h"
#include "components/rotary/spring_damper.h"
#include "lib/error.h"
#include "solver/transient_solver.h"
#include "tests/test_support.h"

namespace edrive {
namespace {

// J = 1 kg m2 on a spring-damper c = 100 N m/rad, d = 2 N m s/rad to the housing, released at phi_rel = 0.1 rad.
Result run_oscillator(const TransientOptions& opt, const std::vector<double>& times) {
  Model m("osc");
  auto& J = m.add<Inertia>("J", 1.0, 0.0);
  auto& sd = m.add<SpringDamper>("spring", 100.0, 2.0, 0.0, 0.1);
  auto& ground = m.add<Fixed>("ground");
  m.connect(J.flange_b, sd.flange_a);
  m.connect(sd.flange_b, ground.flange);
  m.assemble();
  TransientSolver solver(m, opt);
  return solver.simulate(0.0, times);
}

TEST(DampedOscillator, MatchesClosedFormSolution) {
  // J = 1 kg m2, c = 100 N m/rad, d = 2 N m s/rad: w_n = 10 rad/s, zeta = d / (2 sqrt(c J)) = 0.1,
  // w_d = w_n sqrt(1 - zeta^2) = 9.9498744 rad/s. The spring runs from the inertia (a) to the housing (b),
  // so phi_rel = -phi. Start: phi_rel = 0.1 rad (phi = -0.1), w = 0.
  // phi(t) = exp(-zeta w_n t) (A cos w_d t + B sin w_d t), A = -0.1, B = zeta w_n A / w_d.
  TransientOptions opt;
  opt.rtol = 1e-8;
  opt.atol = 1e-12;
  const Result r = run_oscillator(opt, TransientSolver::grid(0.0, 3.0, 0.01));

  const double wn = 10.0, zeta = 0.1, wd = wn * std::sqrt(1.0 - zeta * zeta);
  const double A = -0.1, B = zeta * wn * A / wd;
  double max_err_w = 0.0, max_err_phi = 0.0;
  for (std::size_t k = 0; k < r.num_samples(); ++k) {
    const double t = r.times()[k];
    const double e = std::exp(-zeta * wn * t);
    const double phi = e * (A * std::cos(wd * t) + B * std::sin(wd * t));
    const double w = e * ((B * wd - zeta * wn * A) * std::cos(wd * t) - (A * wd + zeta * wn * B) * std::sin(wd * t));
    max_err_w = std::max(max_err_w, std::abs(r.value(k, r.column_index("osc.J.flange_a.w")) - w));
    max_err_phi = std::max(max_err_phi, std::abs(r.value(k, r.column_index("osc.spring.phi_rel")) + phi));
  }
  // Relative to the amplitudes: w_max ~ |A| w_n = 1 rad/s, phi_max = 0.1 rad.
  EXPECT_LT(max_err_w / 1.0, 1e-6);
  EXPECT_LT(max_err_phi / 0.1, 1e-6);
}

// Per-unknown absolute tolerances and the order cap are honoured (a looser twist tolerance takes fewer steps, and
// the answer stays within it), and a name the model does not have is an error naming it.
TEST(DampedOscillator, PerUnknownAbsoluteToleranceAndOrderCap) {
  auto run = [](const TransientOptions& opt, long* steps) {
    const Result r = run_oscillator(opt, {10.0});
    *steps = r.stats.steps;
    return r.final_value("osc.spring.phi_rel");
  };
  // phi_rel(10 s) = -phi(10) with the closed form of MatchesClosedFormSolution (decayed to ~5e-6 rad: there the
  // absolute tolerances, not rtol, set the step size).
  const double wn = 10.0, zeta = 0.1, wd = wn * std::sqrt(1.0 - zeta * zeta), A = -0.1, B = zeta * wn * A / wd;
  const double exact = -std::exp(-zeta * wn * 10.0) * (A * std::cos(wd * 10.0) + B * std::sin(wd * 10.0));
  TransientOptions tight;
  tight.rtol = 1e-6;
  tight.atol = 1e-10;
  long n_tight = 0, n_loose = 0, n_order2 = 0;
  const double phi_tight = run(tight, &n_tight);
  TransientOptions loose = tight;
  loose.absolute_tolerances["osc.spring.phi_rel"] = 1e-4;
  loose.absolute_tolerances["osc.J.flange_a.w"] = 1e-3;
  const double phi_loose = run(loose, &n_loose);
  TransientOptions order2 = tight;
  order2.max_order = 2;
  const double phi_order2 = run(order2, &n_order2);
  std::printf("[ tolerances ] exact %.6e, tight %.6e, loose %.6e, order2 %.6e\n", exact, phi_tight, phi_loose, phi_order2);
  // exp(-10) (0.1 cos(9.94987 * 10) + 0.01005 sin(9.94987 * 10)) = 1.93693e-6 rad; the tolerances are relative to
  // that value (an absolute 1e-3 rad would pass 0). Seen: tight -9.6e-5, loose -5.8e-4, order2 -4.2e-3 relative.
  EXPECT_NEAR(exact, 1.93693e-6, 1e-11);
  EXPECT_NEAR(phi_tight, exact, 5e-4 * std::abs(exact));
  EXPECT_NEAR(phi_loose, exact, 3e-3 * std::abs(exact));  // atol 1e-4 rad on a 2e-6 rad value: the error stays ~1e-9 rad
  EXPECT_NEAR(phi_order2, exact, 6e-3 * std::abs(exact));
  EXPECT_LT(n_loose, n_tight);
  EXPECT_GT(n_order2, n_tight);  // BDF2 needs more steps than up to BDF5 for the same tolerance
  TransientOptions bad = tight;
  bad.absolute_tolerances["osc.spring.no_such"] = 1e-4;
  test::expect_error<ModelError>([&] { run(bad, &n_loose); }, {"osc.spring.no_such", "no such unknown"});
}

TEST(DampedOscillator, AbsoluteTolerancesByUnit) {
  // The oscillator's unknowns in rad and rad/s are the twist osc.spring.phi_rel and the speeds osc.J.flange_a.w and
  // osc.ground.flange.w (the housing node, held at rest); the fourth is the mount's torque in N.m (the spring's heat
  // goes to the implicit sink the assembly eliminates). Tolerances by unit that give those three the values named
  // below give the same tolerance vector, so the same steps and the same result.
  auto run = [](const TransientOptions& opt, long* steps) {
    const Result r = run_oscillator(opt, {10.0});
    *steps = r.stats.steps;
    return r.final_value("osc.spring.phi_rel");
  };
  TransientOptions tight;
  tight.rtol = 1e-6;
  tight.atol = 1e-10;
  TransientOptions named = tight;
  named.absolute_tolerances["osc.spring.phi_rel"] = 1e-4;
  named.absolute_tolerances["osc.J.flange_a.w"] = 1e-3;
  named.absolute_tolerances["osc.ground.flange.w"] = 1e-3;
  TransientOptions by_unit = tight;
  by_unit.unit_absolute_tolerances["rad"] = 1e-4;
  by_unit.unit_absolute_tolerances["rad/s"] = 1e-3;
  by_unit.unit_absolute_tolerances["kg"] = 1.0;  // no unknown has this unit: ignored
  long n_named = 0, n_unit = 0, n_tight = 0, n_override = 0;
  const double phi_named = run(named, &n_named);
  const double phi_unit = run(by_unit, &n_unit);
  run(tight, &n_tight);
  EXPECT_EQ(n_unit, n_named);
  EXPECT_EQ(phi_unit, phi_named);
  EXPECT_LT(n_unit, n_tight);
  // A name wins over its unit: rad at 1 rad, but the twist named at 1e-4 rad, is again the named setting.
  TransientOptions override_unit = by_unit;
  override_unit.unit_absolute_tolerances["rad"] = 1.0;
  override_unit.absolute_tolerances["osc.spring.phi_rel"] = 1e-4;
  EXPECT_EQ(run(override_unit, &n_override), phi_named);
  EXPECT_EQ(n_override, n_named);
  TransientOptions bad = tight;
  bad.unit_absolute_tolerances["rad"] = -1.0;
  test::expect_error<ModelError>([&] { run(bad, &n_unit); }, {"unit 'rad'", "positive and finite"});
}

}  // namespace
}  // namespace edrive
