// Clutch based on Coulomb friction (Modelica.Mechanics.Rotational.Components.Clutch), with the stick/slip
// mode machine of components/rotary/friction_mode.h.
//   w_rel = w_b - w_a,  d(phi_rel)/dt = w_rel,  fn = fn_max * f_normalized      [rad/s], [rad], [N]
//   Forward  (+1): tau =  cgeo * fn * mu(w_rel)
//   Backward (-1): tau = -cgeo * fn * mu(-w_rel)
//   Stuck     (0): T_lock * d(w_rel)/dt + w_rel = 0, tau is the holding torque (an algebraic unknown)
//   Free      (2): tau = 0 (fn <= 0)
//   flange_b.tau = tau, flange_a.tau = -tau; break-away when |tau| > tau0_max = peak * cgeo * mu(0) * fn;
//   loss tau * w_rel [W] leaves through the optional heat port.
// Stuck is written at acceleration level because the framework cannot merge a mode-dependent rigid coupling
// into one kinematic cluster; T_lock is the drift stabilisation of w_rel (w_rel decays as exp(-t / T_lock)
// from the ~1e-12 rad/s left by the root location; Modelica keeps that residue constant instead).
// See docs/components/clutch.md.
#pragma once

#include <utility>
#include <vector>

#include "components/rotary/friction_mode.h"
#include "lib/component.h"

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

class Clutch final : public Element<Clutch> {
 public:
  Clutch(const ComponentContext& ctx, const ClutchSpec& spec = {});
  std::string type_name() const override;

  RotaryPort flange_a, flange_b;
  SignalInput f_normalized;  // normalised normal force 0..1 [1]
  ThermalPort heat_port;
  SignalOutput mode_out;     // "mode": the friction mode as a signal (-1, 0, 1, 2)
  VarRef phi_rel, tau;

  template <class S>
  void residual(const LocalView<S>& v, LocalResidual<S>& r) const {
    const S w_rel = v(flange_b) - v(flange_a);
    const S fn = v(fn_max_) * v(f_normalized);
    const int m = v.mode(mode_);
    r[kinematics_] = v.der(phi_rel) - w_rel;
    switch (static_cast<FrictionMode>(m)) {
      case FrictionMode::Forward:
        r[law_] = v(tau) - v(cgeo_) * fn * mu_(w_rel);
        break;
      case FrictionMode::Backward:
        r[law_] = v(tau) + v(cgeo_) * fn * mu_(S(-w_rel));
        break;
      case FrictionMode::Stuck:
        r[law_] = v(T_lock_) * (v.der(flange_b) - v.der(flange_a)) + w_rel;
        break;
      default:
        r[law_] = S(v(tau));
        break;
    }
    r.flow(flange_b) += v(tau);
    r.flow(flange_a) -= v(tau);
    r.flow(heat_port) -= v(tau) * w_rel;
    r.output(mode_out, S(static_cast<double>(m)));
  }

  void zero_crossings(const LocalView<double>& v, double* g) const override;
  bool update_modes(const LocalView<double>& v, const int* direction, int* modes) const override;
  bool recheck_modes(const LocalView<double>& v, const int* direction, int* modes) const override;

  // Friction coefficient at w_rel = 0 (mu_pos interpolated at 0).
  double mu0() const { return mu0_; }

 private:
  FrictionState state(const LocalView<double>& v) const;

  ParamRef fn_max_, peak_, cgeo_, T_lock_;
  EqRef kinematics_, law_;
  ModeRef mode_;
  Table1D mu_;
  double mu0_ = 0.0;
};

}  // namespace edrive
