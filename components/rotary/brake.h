// Brake based on Coulomb friction (Modelica.Mechanics.Rotational.Components.Brake) on the friction base
// (components/rotary/partial_friction.h: modes, friction law, events). flange_a and flange_b are one rigid shaft
// (speed w); the friction acts against the housing (w_support = 0) or, if built with one, a support flange.
//   w_rel = w - w_support,  fn = fn_max * f_normalized                          [rad/s], [N]
//   sliding torque cgeo * fn * mu(w_rel); break-away when |tau| > tau0_max = peak * cgeo * mu(0) * fn;
//   free when fn <= 0; flange_a.tau + flange_b.tau = tau (the brake absorbs tau at its shaft), support.tau = -tau.
// See docs/components/clutch.md.
#pragma once

#include <utility>
#include <vector>

#include "components/rotary/partial_friction.h"

namespace edrive {

struct BrakeSpec {
  double fn_max_N = 1.0;  // maximum normal force (Modelica: no default, start = 1)
  double peak = 1.0;      // break-away factor, >= 1
  double cgeo_m = 1.0;    // geometry constant
  std::vector<std::pair<double, double>> mu_pos = {{0.0, 0.5}};  // (w [rad/s], mu [1]) for w >= 0
  FrictionMode initial_mode = FrictionMode::Stuck;
  bool use_support = false;  // false: against the housing (w_support = 0)
  double T_lock_s = 1e-3;    // drift stabilisation of w_rel when stuck
};

class Brake final : public PartialFriction<Brake> {
 public:
  Brake(const ComponentContext& ctx, const BrakeSpec& spec = {});
  std::string type_name() const override;

  RotaryPort flange_a, flange_b;
  RotaryPort support;  // only if spec.use_support
  SignalInput f_normalized;

  double mu0() const { return mu0_; }

 private:
  friend class PartialFriction<Brake>;

  template <class S>
  S relative_speed(const LocalView<S>& v) const { return use_support_ ? S(v(flange_a) - v(support)) : S(v(flange_a)); }
  template <class S>
  S relative_acceleration(const LocalView<S>& v) const {
    return use_support_ ? S(v.der(flange_a) - v.der(support)) : S(v.der(flange_a));
  }
  template <class S>
  S normal_force(const LocalView<S>& v) const { return v(fn_max_) * v(f_normalized); }
  template <class S>
  S sliding_torque(const LocalView<S>& v, const S& w) const { return v(cgeo_) * normal_force(v) * mu_(w); }
  double break_away_torque(const LocalView<double>& v, double fn) const { return v(peak_) * mu0_ * v(cgeo_) * fn; }

  template <class S>
  void flange_equations(const LocalView<S>& v, LocalResidual<S>& r, const S& /*w_rel*/) const {
    r.flow(flange_a) += v(tau);
    if (use_support_) r.flow(support) -= v(tau);
  }

  bool use_support_;
  ParamRef fn_max_, peak_, cgeo_;
  Table1D mu_;
  double mu0_ = 0.0;
};

}  // namespace edrive
