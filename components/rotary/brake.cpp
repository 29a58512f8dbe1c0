#include "components/rotary/brake.h"

#include "lib/model.h"
#include "lib/registry.h"

namespace edrive {

Brake::Brake(const ComponentContext& ctx, const BrakeSpec& spec) : PartialFriction(ctx), use_support_(spec.use_support) {
  // Defaults and ranges: Modelica.Mechanics.Rotational.Components.Brake (peak >= 1, cgeo >= 0, fn_max >= 0).
  fn_max_ = parameter("fn_max", "N", spec.fn_max_N, Range::non_negative(), "maximum normal force");
  peak_ = parameter("peak", "1", spec.peak, Range::at_least(1.0), "break-away factor: tau0_max = peak * tau0");
  cgeo_ = parameter("cgeo", "m", spec.cgeo_m, Range::non_negative(), "geometry constant of the friction faces");
  declare_lock_drift(spec.T_lock_s);
  mu_ = friction_table(name() + ".mu_pos", spec.mu_pos);
  mu0_ = mu_(0.0);
  flange_a = rotary_port("flange_a");
  flange_b = rotary_port("flange_b");
  rigid(flange_a, flange_b);
  if (use_support_) support = rotary_port("support");
  f_normalized = signal_input("f_normalized", "1");
  declare_heat_port();
  declare_friction_law(spec.initial_mode, FrictionMode::Free,
                       std::max(1.0, spec.fn_max_N * spec.cgeo_m * std::abs(mu0_)));
}

std::string Brake::type_name() const { return "Brake"; }

}  // namespace edrive

namespace {
// Representative instance for the registry's generic Jacobian test.
edrive::Component& make_registered_brake(edrive::System& s) {
  edrive::BrakeSpec spec;
  spec.fn_max_N = 1600.0;
  spec.use_support = true;
  spec.initial_mode = edrive::FrictionMode::Backward;
  return s.add<edrive::Brake>("brake", spec);
}
}  // namespace

EDRIVE_REGISTER_COMPONENT(Brake, make_registered_brake)
