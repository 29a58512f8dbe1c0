#include "components/rotary/bearing_friction.h"

#include <fmt/format.h>

#include "lib/error.h"
#include "lib/model.h"
#include "lib/registry.h"

namespace edrive {

BearingFriction::BearingFriction(const ComponentContext& ctx, const BearingFrictionSpec& spec)
    : Element(ctx), use_support_(spec.use_support) {
  if (spec.initial_mode == FrictionMode::Free)
    throw ModelError(fmt::format("component '{}': a bearing friction is never free (initial_mode = 2)", name()));
  // Defaults and ranges: Modelica.Mechanics.Rotational.Components.BearingFriction (peak >= 1).
  peak_ = parameter("peak", "1", spec.peak, Range::at_least(1.0), "break-away factor: tau0_max = peak * tau_pos(0)");
  T_lock_ = parameter("T_lock", "s", spec.T_lock_s, Range::positive(), "drift stabilisation of w_rel when stuck");
  tau_pos_ = friction_table(name() + ".tau_pos", spec.tau_pos);
  tau0_ = tau_pos_(0.0);
  flange_a = rotary_port("flange_a");
  flange_b = rotary_port("flange_b");
  rigid(flange_a, flange_b);
  if (use_support_) support = rotary_port("support");
  heat_port = optional_heat_port("heat_port", 313.15);
  tau = variable("tau", "N.m", VarKind::Algebraic, std::max(1.0, std::abs(tau0_)), 0.0);
  law_ = equation("friction law");
  const int m0 = static_cast<int>(spec.initial_mode);
  mode_ = mode("mode", m0, static_cast<int>(FrictionMode::Backward), static_cast<int>(FrictionMode::Forward));
  mode_out = signal_output("mode", "1", 1.0, static_cast<double>(m0));
  declare_zero_crossings(FrictionModeMachine::kRoots);
}

std::string BearingFriction::type_name() const { return "BearingFriction"; }

FrictionState BearingFriction::state(const LocalView<double>& v) const {
  FrictionState s;
  s.w_rel = use_support_ ? v(flange_a) - v(support) : v(flange_a);
  s.tau = v(tau);
  s.fn = 1.0;  // never free
  s.tau0_max = v(peak_) * tau0_;
  return s;
}

void BearingFriction::zero_crossings(const LocalView<double>& v, double* g) const {
  FrictionModeMachine::roots(v.mode(mode_), state(v), g);
}

bool BearingFriction::update_modes(const LocalView<double>& v, const int* direction, int* modes) const {
  return FrictionModeMachine::update(modes[mode_.local], state(v), direction);
}

bool BearingFriction::recheck_modes(const LocalView<double>& v, const int* direction, int* modes) const {
  return FrictionModeMachine::recheck(modes[mode_.local], state(v), direction);
}

}  // namespace edrive

namespace {
// Representative instance for the registry's generic Jacobian test.
edrive::Component& make_registered_bearingfriction(edrive::System& s) {
  edrive::BearingFrictionSpec spec;
  spec.tau_pos = {{0.0, 0.8}, {1.0, 1.0}, {10.0, 2.0}};
  spec.peak = 1.2;
  spec.initial_mode = edrive::FrictionMode::Forward;
  return s.add<edrive::BearingFriction>("bearing", spec);
}
}  // namespace

EDRIVE_REGISTER_COMPONENT(BearingFriction, make_registered_bearingfriction)
