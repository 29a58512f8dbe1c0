#include "components/rotary/clutch.h"

#include "lib/model.h"
#include "lib/registry.h"

namespace edrive {

Clutch::Clutch(const ComponentContext& ctx, const ClutchSpec& spec) : Element(ctx) {
  // Defaults and ranges: Modelica.Mechanics.Rotational.Components.Clutch (peak >= 1, cgeo >= 0, fn_max >= 0).
  fn_max_ = parameter("fn_max", "N", spec.fn_max_N, Range::non_negative(), "maximum normal force");
  peak_ = parameter("peak", "1", spec.peak, Range::at_least(1.0), "break-away factor: tau0_max = peak * tau0");
  cgeo_ = parameter("cgeo", "m", spec.cgeo_m, Range::non_negative(), "geometry constant of the friction faces");
  T_lock_ = parameter("T_lock", "s", spec.T_lock_s, Range::positive(), "drift stabilisation of w_rel when stuck");
  mu_ = friction_table(name() + ".mu_pos", spec.mu_pos);
  mu0_ = mu_(0.0);
  flange_a = rotary_port("flange_a");
  flange_b = rotary_port("flange_b");
  f_normalized = signal_input("f_normalized", "1");
  heat_port = optional_heat_port("heat_port", 313.15);
  phi_rel = variable("phi_rel", "rad", VarKind::Differential, 1.0, spec.phi_rel_start_rad);
  tau = variable("tau", "N.m", VarKind::Algebraic, std::max(1.0, spec.fn_max_N * spec.cgeo_m * std::abs(mu0_)), 0.0);
  kinematics_ = equation("relative angle rate");
  law_ = equation("friction law");
  const int m0 = static_cast<int>(spec.initial_mode);
  mode_ = mode("mode", m0, static_cast<int>(FrictionMode::Backward), static_cast<int>(FrictionMode::Free));
  mode_out = signal_output("mode", "1", 1.0, static_cast<double>(m0));
  declare_zero_crossings(FrictionModeMachine::kRoots);
}

std::string Clutch::type_name() const { return "Clutch"; }

FrictionState Clutch::state(const LocalView<double>& v) const {
  FrictionState s;
  s.w_rel = v(flange_b) - v(flange_a);
  s.tau = v(tau);
  s.fn = v(fn_max_) * v(f_normalized);
  s.tau0_max = v(peak_) * mu0_ * v(cgeo_) * s.fn;
  return s;
}

void Clutch::zero_crossings(const LocalView<double>& v, double* g) const { FrictionModeMachine::roots(v.mode(mode_), state(v), g); }

bool Clutch::update_modes(const LocalView<double>& v, const int* direction, int* modes) const {
  return FrictionModeMachine::update(modes[mode_.local], state(v), direction);
}

bool Clutch::recheck_modes(const LocalView<double>& v, const int* direction, int* modes) const {
  return FrictionModeMachine::recheck(modes[mode_.local], state(v), direction);
}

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
