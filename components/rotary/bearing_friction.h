// Coulomb friction in a bearing (Modelica.Mechanics.Rotational.Components.BearingFriction) on the friction base
// (components/rotary/partial_friction.h: modes, friction law, events). flange_a and flange_b are one rigid shaft
// (speed w); the friction acts against the housing (w_support = 0) or, if built with one, a support flange.
//   w_rel = w - w_support                                                      [rad/s]
//   sliding torque tau_pos(w_rel); break-away when |tau| > peak * tau_pos(0); never free (modes -1, 0, 1);
//   flange_a.tau + flange_b.tau = tau, support.tau = -tau.
// See docs/components/clutch.md.
#pragma once

#include <utility>
#include <vector>

#include "components/rotary/partial_friction.h"

namespace edrive {

struct BearingFrictionSpec {
  // Sliding friction torque tau(w) for w >= 0 as rows (w [rad/s], tau [N m]); Modelica default [0, 1].
  std::vector<std::pair<double, double>> tau_pos = {{0.0, 1.0}};
  double peak = 1.0;  // break-away factor: tau0_max = peak * tau_pos(0), >= 1
  FrictionMode initial_mode = FrictionMode::Stuck;  // Backward, Stuck or Forward
  bool use_support = false;
  double T_lock_s = 1e-3;  // drift stabilisation of w_rel when stuck
};

class BearingFriction final : public PartialFriction<BearingFriction> {
 public:
  BearingFriction(const ComponentContext& ctx, const BearingFrictionSpec& spec = {});
  std::string type_name() const override;

  RotaryPort flange_a, flange_b;
  RotaryPort support;  // only if spec.use_support

  double tau0() const { return tau0_; }

 private:
  friend class PartialFriction<BearingFriction>;

  template <class S>
  S relative_speed(const LocalView<S>& v) const { return use_support_ ? S(v(flange_a) - v(support)) : S(v(flange_a)); }
  template <class S>
  S relative_acceleration(const LocalView<S>& v) const {
    return use_support_ ? S(v.der(flange_a) - v.der(support)) : S(v.der(flange_a));
  }
  double normal_force(const LocalView<double>& /*v*/) const { return 1.0; }  // never free
  template <class S>
  S sliding_torque(const LocalView<S>& /*v*/, const S& w) const { return tau_pos_(w); }
  double break_away_torque(const LocalView<double>& v, double /*fn*/) const { return v(peak_) * tau0_; }

  template <class S>
  void flange_equations(const LocalView<S>& v, LocalResidual<S>& r, const S& /*w_rel*/) const {
    r.flow(flange_a) += v(tau);
    if (use_support_) r.flow(support) -= v(tau);
  }

  bool use_support_;
  ParamRef peak_;
  Table1D tau_pos_;
  double tau0_ = 0.0;
};

}  // namespace edrive
