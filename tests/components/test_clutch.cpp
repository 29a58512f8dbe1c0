// Clutch, Brake and BearingFriction (Coulomb friction on the friction base components/rotary/partial_friction.h
// with the stick/slip mode machine of components/rotary/friction_mode.h): lock-up and break-away against hand calculations, the power balance in
// sliding, the free <-> engaged transitions, and the exact Jacobian in every mode.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "components/rotary/bearing_friction.h"
#include "components/rotary/brake.h"
#include "components/rotary/clutch.h"
#include "components/rotary/fixed.h"
#include "components/rotary/inertia.h"
#include "components/rotary/speed_source.h"
#include "components/rotary/torque_source.h"
#include "components/signal/constant.h"
#include "components/signal/integrator.h"
#include "components/signal/sine.h"
#include "components/signal/step.h"
#include "lib/error.h"
#include "lib/model.h"
#include "solver/transient_solver.h"
#include "tests/test_support.h"

namespace edrive {
namespace {

TransientOptions tight() {
  TransientOptions o;
  o.rtol = 1e-10;
  o.atol = 1e-12;
  return o;
}

double across(const Model& m, const Result& r, const std::string& port, double t) {
  const auto [index, factor] = m.across(port);
  return factor * r.value(test::sample_at(r, t), index);
}

// Times of the events at which `component` changed its mode.
std::vector<double> mode_changes(const Result& r, const std::string& component) {
  std::vector<double> out;
  for (const auto& ev : r.events)
    for (const auto& c : ev.components)
      if (c == component) out.push_back(ev.time);
  return out;
}

TEST(Clutch, TwoInertiasLockAtTheAnalyticTime) {
  // J1 = 1 kg m2 at 10 rad/s, J2 = 2 kg m2 at rest, clutch pressed with fn = fn_max * 1 = 10 N, mu = 0.5,
  // cgeo = 1 m: sliding torque tau = 0.5 * 10 = 5 N m. w_rel = w2 - w1 = -10 < 0: backward sliding.
  //   J1 dw1/dt = -5  -> w1 = 10 - 5 t;   J2 dw2/dt = +5 -> w2 = 2.5 t;   w_rel = -10 + 7.5 t
  // Lock-up at w_rel = 0: t_lock = 10 / 7.5 = 4/3 s, common speed (momentum 10 / (1 + 2)) = 10/3 rad/s.
  Model m("lock");
  auto& one = m.add<Constant>("press", 1.0);
  auto& J1 = m.add<Inertia>("J1", 1.0, 10.0);
  ClutchSpec spec;
  spec.fn_max_N = 10.0;
  spec.initial_mode = FrictionMode::Backward;
  auto& clutch = m.add<Clutch>("clutch", spec);
  auto& J2 = m.add<Inertia>("J2", 2.0, 0.0);
  m.connect(J1.flange_b, clutch.flange_a);
  m.connect(clutch.flange_b, J2.flange_a);
  m.connect(one.y, clutch.f_normalized);
  m.assemble();
  TransientSolver solver(m, tight());
  const Result r = solver.simulate(0.0, TransientSolver::grid(0.0, 2.0, 0.05));
  const auto t_lock = mode_changes(r, "lock.clutch");
  ASSERT_EQ(t_lock.size(), 1u);
  EXPECT_NEAR(t_lock[0], 4.0 / 3.0, 1e-8);
  EXPECT_NEAR(across(m, r, "lock.J1.flange_a.w", 1.0), 5.0, 1e-8);   // 10 - 5 * 1
  EXPECT_NEAR(across(m, r, "lock.J2.flange_a.w", 1.0), 2.5, 1e-8);   // 2.5 * 1
  EXPECT_NEAR(test::at(r, "lock.clutch.tau", 1.0), -5.0, 1e-9);      // backward: tau = -mu fn
  EXPECT_NEAR(across(m, r, "lock.J1.flange_a.w", 2.0), 10.0 / 3.0, 1e-8);
  EXPECT_NEAR(across(m, r, "lock.J2.flange_a.w", 2.0), 10.0 / 3.0, 1e-8);
  EXPECT_EQ(test::at(r, "lock.clutch.mode", 1.0), -1.0);
  EXPECT_EQ(test::at(r, "lock.clutch.mode", 2.0), 0.0);
  EXPECT_NEAR(test::at(r, "lock.clutch.tau", 2.0), 0.0, 1e-9);       // nothing to transmit once locked
}

// A torque ramp T = 2 t N m on J = 1 kg m2, held by a friction element against the housing that breaks away
// at tau0_max = peak * tau0 = 1.5 * 5 = 7.5 N m, i.e. at t = 3.75 s. Afterwards it slides forward with
// tau0 = 5 N m: J dw/dt = 2 t - 5 -> w(t) = (t^2 - 5 t) - (3.75^2 - 5 * 3.75) = t^2 - 5 t + 4.6875,
// w(5 s) = 4.6875 rad/s.
struct Ramp {
  explicit Ramp(const std::string& name) : m(name) {
    auto& slope = m.add<Constant>("slope", 2.0, "N.m/s");
    auto& ramp = m.add<Integrator>("ramp", 1.0, 0.0, 10.0);
    auto& src = m.add<TorqueSource>("src");
    J = &m.add<Inertia>("J", 1.0, 0.0);
    m.connect(slope.y, ramp.u);
    m.connect(ramp.y, src.tau);
    m.connect(src.flange, J->flange_a);
  }
  Result run() {
    m.assemble();
    TransientSolver solver(m, tight());
    return solver.simulate(0.0, TransientSolver::grid(0.0, 5.0, 0.05));
  }
  Model m;
  Inertia* J = nullptr;
};

void expect_break_away_at_peak(Ramp& rig, const Result& r, const std::string& element) {
  const auto t = mode_changes(r, element);
  ASSERT_EQ(t.size(), 1u) << element;
  EXPECT_NEAR(t[0], 3.75, 1e-7) << element;
  EXPECT_NEAR(across(rig.m, r, rig.m.name() + ".J.flange_a.w", 3.7), 0.0, 1e-9) << element;
  EXPECT_NEAR(test::at(r, element + ".tau", 3.7), 7.4, 1e-7) << element;  // holding torque = applied torque
  EXPECT_EQ(test::at(r, element + ".mode", 3.7), 0.0) << element;
  EXPECT_EQ(test::at(r, element + ".mode", 4.0), 1.0) << element;
  EXPECT_NEAR(test::at(r, element + ".tau", 4.0), 5.0, 1e-9) << element;  // sliding: tau0, not the peak
  EXPECT_NEAR(across(rig.m, r, rig.m.name() + ".J.flange_a.w", 5.0), 4.6875, 1e-6) << element;
}

TEST(Clutch, BreaksAwayAtThePeakTorque) {
  Ramp rig("ramp_clutch");
  ClutchSpec spec;
  spec.fn_max_N = 10.0;
  spec.peak = 1.5;
  auto& clutch = rig.m.add<Clutch>("clutch", spec);
  auto& ground = rig.m.add<Fixed>("ground");
  auto& one = rig.m.add<Constant>("press", 1.0);
  rig.m.connect(ground.flange, clutch.flange_a);
  rig.m.connect(clutch.flange_b, rig.J->flange_b);
  rig.m.connect(one.y, clutch.f_normalized);
  const Result r = rig.run();
  expect_break_away_at_peak(rig, r, "ramp_clutch.clutch");
}

TEST(Brake, BreaksAwayAtThePeakTorqueAgainstTheHousing) {
  Ramp rig("ramp_brake");
  BrakeSpec spec;
  spec.fn_max_N = 10.0;
  spec.peak = 1.5;
  auto& brake = rig.m.add<Brake>("brake", spec);
  auto& one = rig.m.add<Constant>("press", 1.0);
  rig.m.connect(brake.flange_a, rig.J->flange_b);
  rig.m.connect(one.y, brake.f_normalized);
  const Result r = rig.run();
  expect_break_away_at_peak(rig, r, "ramp_brake.brake");
}

TEST(BearingFriction, BreaksAwayAtThePeakTorqueAgainstASupport) {
  Ramp rig("ramp_bearing");
  BearingFrictionSpec spec;
  spec.tau_pos = {{0.0, 5.0}};
  spec.peak = 1.5;
  spec.use_support = true;
  auto& bearing = rig.m.add<BearingFriction>("bearing", spec);
  auto& ground = rig.m.add<Fixed>("ground");
  rig.m.connect(bearing.flange_b, rig.J->flange_b);
  rig.m.connect(bearing.support, ground.flange);
  const Result r = rig.run();
  expect_break_away_at_peak(rig, r, "ramp_bearing.bearing");
}

TEST(Clutch, EngagesWhenTheNormalForceStepsUp) {
  // J1 = 1 kg m2 at 10 rad/s, J2 = 1 kg m2 at rest, clutch free until a unit step of f_normalized at 0.5 s
  // (fn = 4 N, tau = 0.5 * 4 = 2 N m). Free: no torque, w1 stays 10. Then backward sliding:
  // w1 = 10 - 2 (t - 0.5), w2 = 2 (t - 0.5); at 1 s: w1 = 9, w2 = 1 (lock only at t = 0.5 + 10/4 = 3 s).
  // The step's jump shows no sign change in any root of the clutch: the free -> engaged switch comes from the
  // consistency root, event_iteration_delay() = 1e-9 s after the step's own event.
  Model m("engage");
  auto& on = m.add<Step>("on", 1.0, 0.0, 0.5);
  auto& J1 = m.add<Inertia>("J1", 1.0, 10.0);
  ClutchSpec spec;
  spec.fn_max_N = 4.0;
  spec.initial_mode = FrictionMode::Free;
  auto& clutch = m.add<Clutch>("clutch", spec);
  auto& J2 = m.add<Inertia>("J2", 1.0, 0.0);
  m.connect(J1.flange_b, clutch.flange_a);
  m.connect(clutch.flange_b, J2.flange_a);
  m.connect(on.y, clutch.f_normalized);
  m.assemble();
  TransientSolver solver(m, tight());
  const Result r = solver.simulate(0.0, TransientSolver::grid(0.0, 1.0, 0.05));
  const auto t = mode_changes(r, "engage.clutch");
  ASSERT_EQ(t.size(), 1u);
  EXPECT_NEAR(t[0], 0.5, 1e-8);
  EXPECT_EQ(test::at(r, "engage.clutch.mode", 0.45), 2.0);
  EXPECT_NEAR(across(m, r, "engage.J1.flange_a.w", 0.45), 10.0, 1e-9);
  EXPECT_EQ(test::at(r, "engage.clutch.mode", 1.0), -1.0);
  EXPECT_NEAR(across(m, r, "engage.J1.flange_a.w", 1.0), 9.0, 1e-7);
  EXPECT_NEAR(across(m, r, "engage.J2.flange_a.w", 1.0), 1.0, 1e-7);
}

TEST(Clutch, FreesWhenTheNormalForceFallsToZero) {
  // As above but pressed by f_normalized = cos(pi t / 2) (Sine: amplitude 1, f = 0.25 Hz, phase pi/2), which
  // falls through zero at t = 1 s: backward sliding with tau = -0.5 * 4 cos(pi t / 2) until then, so
  //   w1(t) = 10 - (4 / pi) sin(pi t / 2),  w1(1 s) = 10 - 4/pi = 8.72676 rad/s,
  // then free (mode 2): w1 stays at that value.
  Model m("release");
  auto& press = m.add<Sine>("press", SineSpec{1.0, 0.25, std::numbers::pi / 2.0, 0.0, 0.0});
  auto& J1 = m.add<Inertia>("J1", 1.0, 10.0);
  ClutchSpec spec;
  spec.fn_max_N = 4.0;
  spec.initial_mode = FrictionMode::Backward;
  auto& clutch = m.add<Clutch>("clutch", spec);
  auto& J2 = m.add<Inertia>("J2", 1.0, 0.0);
  m.connect(J1.flange_b, clutch.flange_a);
  m.connect(clutch.flange_b, J2.flange_a);
  m.connect(press.y, clutch.f_normalized);
  m.assemble();
  TransientSolver solver(m, tight());
  const Result r = solver.simulate(0.0, TransientSolver::grid(0.0, 1.5, 0.05));
  const auto t = mode_changes(r, "release.clutch");
  ASSERT_EQ(t.size(), 1u);
  EXPECT_NEAR(t[0], 1.0, 1e-8);
  EXPECT_NEAR(across(m, r, "release.J1.flange_a.w", 0.5), 10.0 - 4.0 / std::numbers::pi * std::sin(std::numbers::pi / 4.0), 1e-7);
  EXPECT_EQ(test::at(r, "release.clutch.mode", 1.5), 2.0);
  EXPECT_NEAR(across(m, r, "release.J1.flange_a.w", 1.5), 10.0 - 4.0 / std::numbers::pi, 1e-7);
  EXPECT_NEAR(test::at(r, "release.clutch.tau", 1.5), 0.0, 1e-12);
}

// Power balance in sliding: flange_a driven at w_a by a speed source, flange_b held by the housing, so the
// clutch slides with w_rel = -w_a. With mu_pos = [0, 0.5; 20, 0.3], mu(10 rad/s) = 0.4 and fn = 20 N:
// |tau| = 8 N m and the clutch absorbs P = tau w_rel = 80 W, all of which must leave through the
// (unconnected, implicit-sink) heat port. Sliding has no steady state (phi_rel keeps growing), so the check
// is made on a transient once the speed source has settled (T_track = 1 ms, sampled at 0.2 s), on the
// instantaneous algebraic quantities. Both rotation directions.
void check_power_balance(double w_a, FrictionMode mode) {
  Model m("pb");
  auto& w_ref = m.add<Constant>("w_ref", w_a, "rad/s");
  auto& src = m.add<SpeedSource>("src");
  ClutchSpec spec;
  spec.fn_max_N = 20.0;
  spec.mu_pos = {{0.0, 0.5}, {20.0, 0.3}};
  spec.initial_mode = mode;
  auto& clutch = m.add<Clutch>("clutch", spec);
  auto& ground = m.add<Fixed>("ground");
  auto& one = m.add<Constant>("press", 1.0);
  m.connect(w_ref.y, src.w_ref);
  m.connect(src.flange, clutch.flange_a);
  m.connect(clutch.flange_b, ground.flange);
  m.connect(one.y, clutch.f_normalized);
  m.assemble();
  // The source's flange starts at w_a (its node's start value) so the clutch slides from t = 0 on.
  std::vector<double> y0 = m.start_values();
  y0[static_cast<std::size_t>(m.across("pb.clutch.flange_a.w").first)] = w_a / m.across("pb.clutch.flange_a.w").second;
  TransientSolver solver(m, tight());
  const Result r = solver.simulate(0.0, TransientSolver::grid(0.0, 0.2, 0.1), y0,
                                   std::vector<double>(static_cast<std::size_t>(m.size()), 0.0));
  EXPECT_TRUE(mode_changes(r, "pb.clutch").empty());
  const double t = 0.2;
  const double tau = test::at(r, "pb.clutch.tau", t);
  const double wa = across(m, r, "pb.clutch.flange_a.w", t), wb = across(m, r, "pb.clutch.flange_b.w", t);
  EXPECT_NEAR(wa, w_a, 1e-9);
  EXPECT_NEAR(std::abs(tau), 8.0, 1e-8);                           // mu(10) fn = 0.4 * 20
  const double p_mech = -tau * wa + tau * wb;                       // flows into the clutch times speeds
  const double p_in = test::at(r, "pb.src.tau", t) * wa;            // what the source delivers
  const double q_out = test::at(r, "pb.clutch.heat_port_sink.Q_flow", t);  // heat into the implicit sink
  EXPECT_NEAR(p_mech, 80.0, 1e-6);
  EXPECT_NEAR(q_out / p_mech, 1.0, 1e-9);
  EXPECT_NEAR(p_in / p_mech, 1.0, 1e-9);
}

TEST(Clutch, PowerBalanceInBackwardSliding) { check_power_balance(10.0, FrictionMode::Backward); }
TEST(Clutch, PowerBalanceInForwardSliding) { check_power_balance(-10.0, FrictionMode::Forward); }

// The exact Jacobian in every mode: AD (dF/dy + cj dF/dy') against central differences at random states,
// like the registry test (which sees only the registered initial mode), looping over all declared modes.
void check_jacobian_all_modes(Model& m) {
  m.assemble_unchecked();
  Workspace ws = m.make_workspace();
  const int n = m.size();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.2, 1.5);
  const SparsePattern& pat = m.jacobian_pattern();
  int checked_modes = 0;
  for (int mode = -1; mode <= 2; ++mode) {
    bool valid = true;
    for (const auto& c : m.components())
      for (std::size_t k = 0; k < c->modes().size(); ++k)
        if (c->modes()[k].name == "mode" && (mode < c->modes()[k].min || mode > c->modes()[k].max)) valid = false;
    if (!valid) continue;
    ++checked_modes;
    for (const auto& c : m.components()) {
      if (c->modes().empty() || c->modes()[0].name != "mode") continue;
      ws.modes()[static_cast<std::size_t>(c->layout().mode_base)] = mode;
    }
    for (int trial = 0; trial < 2; ++trial) {
      std::vector<double> y(static_cast<std::size_t>(n)), yp(static_cast<std::size_t>(n));
      for (int i = 0; i < n; ++i) {
        const auto& uk = m.unknowns()[static_cast<std::size_t>(i)];
        const double sign = (trial == 1 && i % 2 == 0) ? -1.0 : 1.0;
        y[static_cast<std::size_t>(i)] = uk.start + sign * uk.nominal * u(rng);
        yp[static_cast<std::size_t>(i)] = sign * uk.nominal * u(rng);
      }
      const double cj = 3.0 + 7.0 * trial;
      std::vector<double> J(static_cast<std::size_t>(pat.nnz()));
      m.jacobian(ws, 0.4, y.data(), yp.data(), cj, J.data());
      std::vector<double> Fp(static_cast<std::size_t>(n)), Fm(static_cast<std::size_t>(n));
      for (int col = 0; col < n; ++col) {
        const double h = 1e-6 * std::max(1.0, std::abs(y[static_cast<std::size_t>(col)]));
        auto yy = y, yyp = yp;
        yy[static_cast<std::size_t>(col)] += h;
        yyp[static_cast<std::size_t>(col)] += cj * h;
        m.residual(ws, 0.4, yy.data(), yyp.data(), Fp.data());
        yy[static_cast<std::size_t>(col)] -= 2.0 * h;
        yyp[static_cast<std::size_t>(col)] -= 2.0 * cj * h;
        m.residual(ws, 0.4, yy.data(), yyp.data(), Fm.data());
        for (int row = 0; row < n; ++row) {
          const double fd = (Fp[static_cast<std::size_t>(row)] - Fm[static_cast<std::size_t>(row)]) / (2.0 * h);
          const auto k = pat.find(row, col);
          const double ad = k >= 0 ? J[static_cast<std::size_t>(k)] : 0.0;
          EXPECT_NEAR(ad, fd, 1e-6 * std::max(1.0, std::abs(fd)))
              << "mode " << mode << ": dF(" << m.equations()[static_cast<std::size_t>(row)].name << ")/d("
              << m.unknowns()[static_cast<std::size_t>(col)].name << ")";
        }
      }
    }
  }
  EXPECT_GE(checked_modes, 3);
}

TEST(Clutch, JacobianMatchesCentralDifferencesInEveryMode) {
  Model m("jac_clutch");
  ClutchSpec spec;
  spec.fn_max_N = 20.0;
  spec.peak = 1.1;
  spec.mu_pos = {{0.0, 0.5}, {10.0, 0.4}, {50.0, 0.3}};
  auto& clutch = m.add<Clutch>("clutch", spec);
  auto& press = m.add<Constant>("press", 0.8);
  m.connect(press.y, clutch.f_normalized);
  check_jacobian_all_modes(m);
}

TEST(Brake, JacobianMatchesCentralDifferencesInEveryMode) {
  Model m("jac_brake");
  BrakeSpec spec;
  spec.fn_max_N = 1600.0;
  spec.use_support = true;
  spec.mu_pos = {{0.0, 0.5}, {100.0, 0.35}};
  auto& brake = m.add<Brake>("brake", spec);
  auto& press = m.add<Constant>("press", 0.6);
  m.connect(press.y, brake.f_normalized);
  check_jacobian_all_modes(m);
}

TEST(BearingFriction, JacobianMatchesCentralDifferencesInEveryMode) {
  Model m("jac_bearing");
  BearingFrictionSpec spec;
  spec.tau_pos = {{0.0, 0.8}, {1.0, 1.0}, {10.0, 2.0}};
  spec.peak = 1.2;
  m.add<BearingFriction>("bearing", spec);
  check_jacobian_all_modes(m);
}

TEST(Sine, StartsAtItsStartTimeWithItsPhase) {
  // y = offset + (t < t0 ? 0 : A sin(2 pi f (t - t0) + phase)), A = 2, f = 1 Hz, phase = pi/2, offset = 0.5,
  // t0 = 0.5 s: y = 0.5 before, 0.5 + 2 cos(2 pi (t - 0.5)) after (a jump to 2.5 at t0, located as an event).
  // Check values: y(0.25) = 0.5, y(0.75) = 0.5 + 2 cos(pi/2) = 0.5, y(1.0) = 0.5 + 2 cos(pi) = -1.5.
  Model m("sine");
  auto& s = m.add<Sine>("s", SineSpec{2.0, 1.0, std::numbers::pi / 2.0, 0.5, 0.5});
  auto& sink = m.add<Integrator>("sink");  // gives the model a state to integrate
  m.connect(s.y, sink.u);
  m.assemble();
  TransientSolver solver(m, tight());
  const Result r = solver.simulate(0.0, TransientSolver::grid(0.0, 1.0, 0.25));
  ASSERT_EQ(mode_changes(r, "sine.s").size(), 1u);
  EXPECT_NEAR(mode_changes(r, "sine.s")[0], 0.5, 1e-9);
  EXPECT_NEAR(test::at(r, "sine.s.y", 0.25), 0.5, 1e-12);
  EXPECT_NEAR(test::at(r, "sine.s.y", 0.75), 0.5, 1e-9);
  EXPECT_NEAR(test::at(r, "sine.s.y", 1.0), -1.5, 1e-9);
  // Integral: 0.25 s at 0.5, then 0.5 * 0.5 + 2 * integral_0^0.5 cos(2 pi u) du = 0.25 + 0 -> 0.5 at t = 1.
  EXPECT_NEAR(test::at(r, "sine.sink.y", 1.0), 0.5, 1e-7);
}

TEST(Clutch, RejectsInvalidParameters) {
  Model m("bad");
  ClutchSpec spec;
  spec.peak = 0.9;  // Modelica: peak >= 1
  EXPECT_THROW(m.add<Clutch>("c1", spec), ModelError);
  spec.peak = 1.0;
  spec.mu_pos = {};
  EXPECT_THROW(m.add<Clutch>("c2", spec), InputError);
}

}  // namespace
}  // namespace edrive
