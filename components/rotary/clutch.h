// Clutch based on Coulomb friction (Modelica.Mechanics.Rotational.Components.Clutch) on the friction base
// (components/rotary/partial_friction.h: modes, friction law, events).
//   w_rel = w_b - w_a,  d(phi_rel)/dt = w_rel,  fn = fn_max * f_normalized      [rad/s], [rad], [N]
//   sliding torque cgeo * fn * mu(w_rel); break-away when |tau| > tau0_max = peak * cgeo * mu(0) * fn;
//   free when fn <= 0; flange_b.tau = tau, flange_a.tau = -tau.
// See docs/components/clutch.md.
#pragma once

#include <utility>
#include <vector>

#include "components/rotary/partial_friction.h"

namespace edrive {

struct ClutchSpec {
  double fn_max_N = 1.0;  // maximum normal force (Modelica: no default, start = 1)
  double peak = 1.0;      // break-away factor mu0_max = peak * mu(0), >= 1 (Modelica default 1)
  double cgeo_m = 1.0;    // geometry constant, e.g. N (r_o + r_i) / 2 for N faces (Modelica default 1)
  // Sliding friction coefficient mu(w_rel) for w_rel >= 0 as rows (w_rel [rad/s], mu [1]); Modelica default [0, 0.5].
  std::vector<std::pair<double, double>> mu_pos = {{0.0, 0.5}};
  // Mode at the start (Modelica's initial rule: Free if fn <= 0, else the sign of w_rel, Stuck if w_rel = 0).
  FrictionMode initial_mode = FrictionMode::Stuck;
  double phi_rel_start_rad = 0.0;
  double T_lock_s = 1e-3;  // drift stabilisation of w_rel when stuck
};

class Clutch final : public PartialFriction<Clutch> {
 public:
  Clutch(const ComponentContext& ctx, const ClutchSpec& spec = {});
  std::string type_name() const override;

  RotaryPort flange_a, flange_b;
  SignalInput f_normalized;  // normalised normal force 0..1 [1]
  VarRef phi_rel;            // relative angle (Modelica's relative state)

  // Friction coefficient at w_rel = 0 (mu_pos interpolated at 0).
  double mu0() const { return mu0_; }

 private:
  friend class PartialFriction<Clutch>;

  template <class S>
  S relative_speed(const LocalView<S>& v) const { return v(flange_b) - v(flange_a); }
  template <class S>
  S relative_acceleration(const LocalView<S>& v) const { return v.der(flange_b) - v.der(flange_a); }
  template <class S>
  S normal_force(const LocalView<S>& v) const { return v(fn_max_) * v(f_normalized); }
  template <class S>
  S sliding_torque(const LocalView<S>& v, const S& w) const { return v(cgeo_) * normal_force(v) * mu_(w); }
  double break_away_torque(const LocalView<double>& v, double fn) const { return v(peak_) * mu0_ * v(cgeo_) * fn; }

  template <class S>
  void flange_equations(const LocalView<S>& v, LocalResidual<S>& r, const S& w_rel) const {
    r[kinematics_] = v.der(phi_rel) - w_rel;
    r.flow(flange_b) += v(tau);
    r.flow(flange_a) -= v(tau);
  }

  ParamRef fn_max_, peak_, cgeo_;
  EqRef kinematics_;
  Table1D mu_;
  double mu0_ = 0.0;
};

}  // namespace edrive
