// The friction base (components/rotary/partial_friction.h): the declarations Clutch, Brake and BearingFriction
// make through it (names and order of slots, rows, parameters and modes, which fix the model's unknown and
// equation numbering and so its numbers), and two elements written on it in a few lines: one with the default
// mode machine (break-away on a torque ramp against a hand calculation), one with a mode machine of its own.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "components/rotary/bearing_friction.h"
#include "components/rotary/brake.h"
#include "components/rotary/clutch.h"
#include "components/rotary/inertia.h"
#include "components/rotary/partial_friction.h"
#include "components/rotary/torque_source.h"
#include "components/signal/constant.h"
#include "components/signal/integrator.h"
#include "lib/model.h"
#include "solver/transient_solver.h"
#include "tests/test_support.h"

namespace edrive {
namespace {

std::vector<std::string> slot_names(const Component& c) {
  std::vector<std::string> out;
  for (const SlotInfo& s : c.slots())
    out.push_back(s.kind == SlotKind::OwnVariable ? c.variables()[static_cast<std::size_t>(s.index)].name
                                                   : c.port(s.index).name);
  return out;
}

std::vector<std::string> row_names(const Component& c) {
  std::vector<std::string> out;
  for (const RowInfo& r : c.rows()) out.push_back(r.name);
  return out;
}

std::vector<std::string> parameter_names(const Model& m, const Component& c) {
  std::vector<std::string> out;
  for (int j = 0; j < c.num_parameters(); ++j) out.push_back(m.parameters().info(c.param_base() + j).name);
  return out;
}

// Times of the events at which `component` changed its mode.
std::vector<double> mode_changes(const Result& r, const std::string& component) {
  std::vector<double> out;
  for (const auto& ev : r.events)
    for (const auto& c : ev.components)
      if (c == component) out.push_back(ev.time);
  return out;
}

void expect_one_friction_mode(const Component& c, int max_mode) {
  ASSERT_EQ(c.modes().size(), 1u);
  EXPECT_EQ(c.modes()[0].name, "mode");
  EXPECT_EQ(c.modes()[0].min, -1);
  EXPECT_EQ(c.modes()[0].max, max_mode);
  EXPECT_EQ(c.num_zero_crossings(), 2);
}

TEST(PartialFriction, ClutchDeclaresWhatItDeclaredBeforeTheBase) {
  Model m("decl");
  ClutchSpec spec;
  spec.fn_max_N = 20.0;
  auto& c = m.add<Clutch>("clutch", spec);
  using V = std::vector<std::string>;
  EXPECT_EQ(slot_names(c), (V{"flange_a", "flange_b", "f_normalized", "heat_port", "phi_rel", "tau", "mode"}));
  EXPECT_EQ(row_names(c), (V{"flange_a", "flange_b", "heat_port", "relative angle rate", "friction law", "mode output"}));
  EXPECT_EQ(parameter_names(m, c), (V{"decl.clutch.fn_max", "decl.clutch.peak", "decl.clutch.cgeo", "decl.clutch.T_lock"}));
  expect_one_friction_mode(c, 2);
  EXPECT_EQ(c.variables()[1].nominal, 10.0);  // tau: fn_max cgeo mu(0) = 20 * 1 * 0.5
}

TEST(PartialFriction, BrakeAndBearingFrictionDeclareWhatTheyDeclaredBeforeTheBase) {
  Model m("decl");
  BrakeSpec b;
  b.use_support = true;
  auto& brake = m.add<Brake>("brake", b);
  BearingFrictionSpec f;
  f.use_support = true;
  f.tau_pos = {{0.0, 0.8}, {10.0, 2.0}};
  auto& bearing = m.add<BearingFriction>("bearing", f);
  using V = std::vector<std::string>;
  EXPECT_EQ(slot_names(brake), (V{"flange_a", "flange_b", "support", "f_normalized", "heat_port", "tau", "mode"}));
  EXPECT_EQ(row_names(brake), (V{"flange_a", "flange_b", "support", "heat_port", "friction law", "mode output"}));
  EXPECT_EQ(parameter_names(m, brake), (V{"decl.brake.fn_max", "decl.brake.peak", "decl.brake.cgeo", "decl.brake.T_lock"}));
  expect_one_friction_mode(brake, 2);
  EXPECT_EQ(slot_names(bearing), (V{"flange_a", "flange_b", "support", "heat_port", "tau", "mode"}));
  EXPECT_EQ(row_names(bearing), (V{"flange_a", "flange_b", "support", "heat_port", "friction law", "mode output"}));
  EXPECT_EQ(parameter_names(m, bearing), (V{"decl.bearing.peak", "decl.bearing.T_lock"}));
  expect_one_friction_mode(bearing, 1);
  EXPECT_EQ(bearing.variables()[0].nominal, 1.0);  // tau: max(1, tau_pos(0) = 0.8)
}

// A friction element on the base in a few lines: a constant sliding torque against the housing with break-away
// at peak times it (a detent). `Machine` is the base's mode machine.
template <class Machine = FrictionModeMachine>
class Detent final : public PartialFriction<Detent<Machine>, Machine> {
  using Base = PartialFriction<Detent<Machine>, Machine>;

 public:
  Detent(const ComponentContext& ctx, double tau_slide_N_m, double peak) : Base(ctx), tau_slide_(tau_slide_N_m), peak_(peak) {
    this->declare_lock_drift(1e-3);
    flange = this->rotary_port("flange");
    this->declare_heat_port();
    this->declare_friction_law(FrictionMode::Stuck, FrictionMode::Forward, tau_slide_N_m);
  }
  std::string type_name() const override { return "Detent"; }

  RotaryPort flange;

 private:
  friend Base;

  template <class S>
  S relative_speed(const LocalView<S>& v) const { return v(flange); }
  template <class S>
  S relative_acceleration(const LocalView<S>& v) const { return v.der(flange); }
  double normal_force(const LocalView<double>& /*v*/) const { return 1.0; }
  template <class S>
  S sliding_torque(const LocalView<S>& /*v*/, const S& /*w*/) const { return S(tau_slide_); }
  double break_away_torque(const LocalView<double>& /*v*/, double /*fn*/) const { return peak_ * tau_slide_; }
  template <class S>
  void flange_equations(const LocalView<S>& v, LocalResidual<S>& r, const S& /*w_rel*/) const {
    r.flow(flange) += v(this->tau);
  }

  double tau_slide_, peak_;
};

// A mode machine that never switches (a dog clutch held engaged): no roots, no transitions.
struct HoldingMachine {
  static constexpr int kRoots = 0;
  static void roots(int /*mode*/, const FrictionState& /*s*/, double* /*g*/) {}
  static bool update(int& /*mode*/, const FrictionState& /*s*/, const int* /*direction*/) { return false; }
  static bool recheck(int& /*mode*/, const FrictionState& /*s*/, const int* /*direction*/) { return false; }
};

// J = 1 kg m2 at rest, driven by the torque 2 t [N m], held by the element at its other flange.
template <class Element>
Result run_on_torque_ramp(Model& m, const std::string& name) {
  auto& slope = m.add<Constant>("slope", 2.0, "N.m/s");
  auto& ramp = m.add<Integrator>("ramp", 1.0, 0.0, 10.0);
  auto& src = m.add<TorqueSource>("src");
  auto& J = m.add<Inertia>("J", 1.0, 0.0);
  auto& element = m.add<Element>(name, 5.0, 1.5);
  m.connect(slope.y, ramp.u);
  m.connect(ramp.y, src.tau);
  m.connect(src.flange, J.flange_a);
  m.connect(J.flange_b, element.flange);
  m.assemble();
  TransientOptions o;
  o.rtol = 1e-10;
  o.atol = 1e-12;
  TransientSolver solver(m, o);
  return solver.simulate(0.0, TransientSolver::grid(0.0, 5.0, 0.05));
}

TEST(PartialFriction, AnElementOnTheBaseBreaksAwayAtItsPeak) {
  // Stuck until 2 t = peak tau_slide = 7.5 N m (t = 3.75 s), then forward sliding at 5 N m:
  // J dw/dt = 2 t - 5 -> w(5 s) = (25 - 25) - (3.75^2 - 5 * 3.75) = 4.6875 rad/s. Heat = tau w.
  Model m("detent");
  const Result r = run_on_torque_ramp<Detent<>>(m, "detent");
  const auto t = mode_changes(r, "detent.detent");
  ASSERT_EQ(t.size(), 1u);
  EXPECT_NEAR(t[0], 3.75, 1e-7);
  EXPECT_NEAR(test::at(r, "detent.detent.tau", 3.7), 7.4, 1e-7);  // holding torque = applied torque
  EXPECT_EQ(test::at(r, "detent.detent.mode", 3.7), 0.0);
  EXPECT_EQ(test::at(r, "detent.detent.mode", 4.0), 1.0);
  EXPECT_NEAR(test::at(r, "detent.detent.tau", 4.0), 5.0, 1e-9);
  const auto [w, factor] = m.across("detent.J.flange_a.w");
  EXPECT_NEAR(factor * r.value(test::sample_at(r, 5.0), w), 4.6875, 1e-6);
}

TEST(PartialFriction, AnElementBringsItsOwnModeMachine) {
  // Held stuck by its machine past the peak: w stays at zero and tau follows the drive, 2 t.
  Model m("held");
  const Result r = run_on_torque_ramp<Detent<HoldingMachine>>(m, "held");
  EXPECT_TRUE(mode_changes(r, "held.held").empty());
  EXPECT_EQ(test::at(r, "held.held.mode", 5.0), 0.0);
  EXPECT_NEAR(test::at(r, "held.held.tau", 5.0), 10.0, 1e-7);
  const auto [w, factor] = m.across("held.J.flange_a.w");
  EXPECT_NEAR(factor * r.value(test::sample_at(r, 5.0), w), 0.0, 1e-9);
}

}  // namespace
}  // namespace edrive
