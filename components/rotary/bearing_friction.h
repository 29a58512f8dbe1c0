// Coulomb friction in a bearing (Modelica.Mechanics.Rotational.Components.BearingFriction), with the
// stick/slip mode machine of components/rotary/friction_mode.h. flange_a and flange_b are one rigid shaft
// (speed w); the friction acts against the housing (w_support = 0) or, if built with one, a support flange.
//   w_rel = w - w_support                                                      [rad/s]
//   Forward  (+1): tau =  tau_pos(w_rel)
//   Backward (-1): tau = -tau_pos(-w_rel)
//   Stuck     (0): T_lock * d(w_rel)/dt + w_rel = 0, tau is the holding torque (an algebraic unknown)
//   flange_a.tau + flange_b.tau = tau, support.tau = -tau; break-away when |tau| > peak * tau_pos(0);
//   never free; loss tau * w_rel [W] to the optional heat port.
// See docs/components/clutch.md.
#pragma once

#include <utility>
#include <vector>

#include "components/rotary/friction_mode.h"
#include "lib/component.h"

namespace edrive {

struct BearingFrictionSpec {
  // Sliding friction torque tau(w) for w >= 0 as rows (w [rad/s], tau [N m]); Modelica default [0, 1].
  std::vector<std::pair<double, double>> tau_pos = {{0.0, 1.0}};
  double peak = 1.0;  // break-away factor: tau0_max = peak * tau_pos(0), >= 1
  FrictionMode initial_mode = FrictionMode::Stuck;  // Backward, Stuck or Forward
  bool use_support = false;
  double T_lock_s = 1e-3;  // drift stabilisation of w_rel when stuck
};

class BearingFriction final : public Element<BearingFriction> {
 public:
  BearingFriction(const ComponentContext& ctx, const BearingFrictionSpec& spec = {});
  std::string type_name() const override;

  RotaryPort flange_a, flange_b;
  RotaryPort support;  // only if spec.use_support
  ThermalPort heat_port;
  SignalOutput mode_out;  // "mode": the friction mode as a signal (-1, 0, 1)
  VarRef tau;

  template <class S>
  void residual(const LocalView<S>& v, LocalResidual<S>& r) const {
    const S w_rel = use_support_ ? S(v(flange_a) - v(support)) : S(v(flange_a));
    const int m = v.mode(mode_);
    switch (static_cast<FrictionMode>(m)) {
      case FrictionMode::Forward:
        r[law_] = v(tau) - tau_pos_(w_rel);
        break;
      case FrictionMode::Backward:
        r[law_] = v(tau) + tau_pos_(S(-w_rel));
        break;
      default: {  // Stuck
        const S a_rel = use_support_ ? S(v.der(flange_a) - v.der(support)) : S(v.der(flange_a));
        r[law_] = v(T_lock_) * a_rel + w_rel;
        break;
      }
    }
    r.flow(flange_a) += v(tau);
    if (use_support_) r.flow(support) -= v(tau);
    r.flow(heat_port) -= v(tau) * w_rel;
    r.output(mode_out, S(static_cast<double>(m)));
  }

  void zero_crossings(const LocalView<double>& v, double* g) const override;
  bool update_modes(const LocalView<double>& v, const int* direction, int* modes) const override;
  bool recheck_modes(const LocalView<double>& v, const int* direction, int* modes) const override;
  double tau0() const { return tau0_; }

 private:
  FrictionState state(const LocalView<double>& v) const;

  bool use_support_;
  ParamRef peak_, T_lock_;
  EqRef law_;
  ModeRef mode_;
  Table1D tau_pos_;
  double tau0_ = 0.0;
};

}  // namespace edrive
