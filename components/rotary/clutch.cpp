#include "components/rotary/clutch.h"

#include "lib/model.h"
#include "lib/registry.h"

namespace edrive {

Clutch::Clutch(const ComponentContext& ctx, const ClutchSpec& spec) : PartialFriction(ctx) {
  // Defaults and ranges: Modelica.Mechanics.Rotational.Components.Clutch (peak >= 1, cgeo >= 0, fn_max >= 0).
  fn_max_ = parameter("fn_max", "N", spec.fn_max_N, Range::non_negative(), "maximum normal force");
  peak_ = parameter("peak", "1", spec.peak, Range::at_least(1.0), "break-away factor: tau0_max = peak * tau0");
  cgeo_ = parameter("cgeo", "m", spec.cgeo_m, Range::non_negative(), "geometry constant of the friction faces");
  declare_lock_drift(spec.T_lock_s);
  mu_ = friction_table(name() + ".mu_pos", spec.mu_pos);
  mu0_ = mu_(0.0);
  flange_a = rotary_port("flange_a");
  flange_b = rotary_port("flange_b");
  f_normalized = signal_input("f_normalized", "1");
  declare_heat_port();
  phi_rel = variable("phi_rel", "rad", VarKind::Differential, 1.0, spec.phi_rel_start_rad);
  kinematics_ = equation("relative angle rate");
  declare_friction_law(spec.initial_mode, FrictionMode::Free,
                       std::max(1.0, spec.fn_max_N * spec.cgeo_m * std::abs(mu0_)));
}

std::string Clutch::type_name() const { return "Clutch"; }

}  // namespace edrive

namespace {
// Representative instance for the registry's generic Jacobian test.
edrive::Component& make_registered_clutch(edrive::System& s) {
  edrive::ClutchSpec spec;
  spec.fn_max_N = 20.0;
  spec.peak = 1.1;
  spec.mu_pos = {{0.0, 0.5}, {10.0, 0.4}, {50.0, 0.3}};
  spec.initial_mode = edrive::FrictionMode::Forward;
  return s.add<edrive::Clutch>("clutch", spec);
}
}  // namespace

EDRIVE_REGISTER_COMPONENT(Clutch, make_registered_clutch)
