#include "components/rotary/bearing_friction.h"

#include <fmt/format.h>

#include "lib/error.h"
#include "lib/model.h"
#include "lib/registry.h"

namespace edrive {

BearingFriction::BearingFriction(const ComponentContext& ctx, const BearingFrictionSpec& spec)
    : PartialFriction(ctx), use_support_(spec.use_support) {
  if (spec.initial_mode == FrictionMode::Free)
    throw ModelError(fmt::format("component '{}': a bearing friction is never free (initial_mode = 2)", name()));
  // Defaults and ranges: Modelica.Mechanics.Rotational.Components.BearingFriction (peak >= 1).
  peak_ = parameter("peak", "1", spec.peak, Range::at_least(1.0), "break-away factor: tau0_max = peak * tau_pos(0)");
  declare_lock_drift(spec.T_lock_s);
  tau_pos_ = friction_table(name() + ".tau_pos", spec.tau_pos);
  tau0_ = tau_pos_(0.0);
  flange_a = rotary_port("flange_a");
  flange_b = rotary_port("flange_b");
  rigid(flange_a, flange_b);
  if (use_support_) support = rotary_port("support");
  declare_heat_port();
  declare_friction_law(spec.initial_mode, FrictionMode::Forward, std::max(1.0, std::abs(tau0_)));
}

std::string BearingFriction::type_name() const { return "BearingFriction"; }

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
