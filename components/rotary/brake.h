// Brake based on Coulomb friction (Modelica.Mechanics.Rotational.Components.Brake), with the stick/slip mode
// machine of components/rotary/friction_mode.h. flange_a and flange_b are one rigid shaft (speed w); the
// friction acts against the housing (w_support = 0) or, if built with a support flange, against it.
//   w_rel = w - w_support,  fn = fn_max * f_normalized                          [rad/s], [N]
//   Forward  (+1): tau =  cgeo * fn * mu(w_rel)
//   Backward (-1): tau = -cgeo * fn * mu(-w_rel)
//   Stuck     (0): T_lock * d(w_rel)/dt + w_rel = 0, tau is the holding torque (an algebraic unknown)
//   Free      (2): tau = 0 (fn <= 0)
//   flange_a.tau + flange_b.tau = tau (the brake absorbs tau at its shaft), support.tau = -tau;
//   break-away when |tau| > tau0_max = peak * cgeo * mu(0) * fn; loss tau * w_rel [W] to the heat port.
// See docs/components/clutch.md.
#pragma once

#include <utility>
#include <vector>

#include "components/rotary/friction_mode.h"
#include "lib/component.h"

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

class Brake final : public Element<Brake> {
 public:
  Brake(const ComponentContext& ctx, const BrakeSpec& spec = {});
  std::string type_name() const override;

  RotaryPort flange_a, flange_b;
  RotaryPort support;  // only if spec.use_support
  SignalInput f_normalized;
  ThermalPort heat_port;
  SignalOutput mode_out;  // "mode": the friction mode as a signal (-1, 0, 1, 2)
  VarRef tau;

  template <class S>
  void residual(const LocalView<S>& v, LocalResidual<S>& r) const {
    const S w_rel = use_support_ ? S(v(flange_a) - v(support)) : S(v(flange_a));
    const S fn = v(fn_max_) * v(f_normalized);
    const int m = v.mode(mode_);
    switch (static_cast<FrictionMode>(m)) {
      case FrictionMode::Forward:
        r[law_] = v(tau) - v(cgeo_) * fn * mu_(w_rel);
        break;
      case FrictionMode::Backward:
        r[law_] = v(tau) + v(cgeo_) * fn * mu_(S(-w_rel));
        break;
      case FrictionMode::Stuck: {
        const S a_rel = use_support_ ? S(v.der(flange_a) - v.der(support)) : S(v.der(flange_a));
        r[law_] = v(T_lock_) * a_rel + w_rel;
        break;
      }
      default:
        r[law_] = S(v(tau));
        break;
    }
    r.flow(flange_a) += v(tau);
    if (use_support_) r.flow(support) -= v(tau);
    r.flow(heat_port) -= v(tau) * w_rel;
    r.output(mode_out, S(static_cast<double>(m)));
  }

  void zero_crossings(const LocalView<double>& v, double* g) const override;
  bool update_modes(const LocalView<double>& v, const int* direction, int* modes) const override;
  bool recheck_modes(const LocalView<double>& v, const int* direction, int* modes) const override;
  double mu0() const { return mu0_; }

 private:
  FrictionState state(const LocalView<double>& v) const;

  bool use_support_;
  ParamRef fn_max_, peak_, cgeo_, T_lock_;
  EqRef law_;
  ModeRef mode_;
  Table1D mu_;
  double mu0_ = 0.0;
};

}  // namespace edrive
