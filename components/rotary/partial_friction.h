// The friction base: the C++ form of Modelica.Mechanics.Rotational.Interfaces.PartialFriction (Otter, Elmqvist,
// Mattsson 1999). It owns what every stick/slip element shares: the friction torque unknown `tau`, the
// mode-dependent "friction law" equation, the mode and its signal output, the loss tau * w_rel to the optional
// heat port, and the roots and switches of the mode machine (components/rotary/friction_mode.h).
//
// A friction element derives from PartialFriction<Self> (CRTP over Element<Self>) and supplies only its physics,
// the quantities MSL's PartialFriction leaves to the extending model (w_relfric, a_relfric, free, tau0_max, the
// sliding branch of tau):
//
//   template <class S> S relative_speed(const LocalView<S>&) const          w_rel [rad/s]
//   template <class S> S relative_acceleration(const LocalView<S>&) const   d(w_rel)/dt [rad/s2]
//   template <class S> S sliding_torque(const LocalView<S>&, const S& w) const
//                                              tau_slide(w) [N m] for w >= 0 (e.g. cgeo fn mu(w))
//   double normal_force(const LocalView<double>&) const                   fn [N]: free when fn <= 0
//   double break_away_torque(const LocalView<double>&, double fn) const   tau0_max [N m]
//   template <class S> void flange_equations(const LocalView<S>&, LocalResidual<S>&, const S& w_rel) const
//                                              where tau acts (the flanges' balances) and any own equations
//
// Its constructor declares its parameters (with declare_lock_drift() among them), its ports, then
// declare_heat_port(), its own unknowns and equations, and last declare_friction_law(). An element with other
// switching rules (a one-way clutch freed by the sign of w_rel) passes its own ModeMachine, with the interface of
// FrictionModeMachine (kRoots, roots, update, recheck); a wet clutch adds its open-clutch drag in
// flange_equations, next to tau, with its own loss to heat_port.
#pragma once

#include "components/rotary/friction_mode.h"
#include "lib/component.h"

namespace edrive {

template <class Derived, class ModeMachine = FrictionModeMachine>
class PartialFriction : public Element<Derived> {
 public:
  using Element<Derived>::Element;

  ThermalPort heat_port;  // the loss tau * w_rel leaves here; unconnected: implicit sink at 313.15 K
  SignalOutput mode_out;  // "mode": the friction mode as a signal (-1, 0, 1, 2)
  VarRef tau;             // friction torque (MSL tau); the holding torque when stuck

  template <class S>
  void residual(const LocalView<S>& v, LocalResidual<S>& r) const {
    const S w_rel = self().relative_speed(v);
    const int m = v.mode(mode_);
    r[law_] = friction_law(v, m, w_rel);
    self().flange_equations(v, r, w_rel);
    r.flow(heat_port) -= v(tau) * w_rel;
    r.output(mode_out, S(static_cast<double>(m)));
  }

  void zero_crossings(const LocalView<double>& v, double* g) const override {
    ModeMachine::roots(v.mode(mode_), state(v), g);
  }
  bool update_modes(const LocalView<double>& v, const int* direction, int* modes) const override {
    return ModeMachine::update(modes[mode_.local], state(v), direction);
  }
  bool recheck_modes(const LocalView<double>& v, const int* direction, int* modes) const override {
    return ModeMachine::recheck(modes[mode_.local], state(v), direction);
  }

 protected:
  // T_lock: when stuck, the friction law is T_lock d(w_rel)/dt + w_rel = 0 (acceleration level, since a
  // mode-dependent rigid coupling cannot be merged into one kinematic cluster), so the w_rel left by the root
  // location (~1e-12 rad/s) decays as exp(-t / T_lock).
  void declare_lock_drift(double T_lock_s) {
    T_lock_ = this->parameter("T_lock", "s", T_lock_s, Range::positive(), "drift stabilisation of w_rel when stuck");
  }
  void declare_heat_port() { heat_port = this->optional_heat_port("heat_port", 313.15); }
  // tau (its nominal scales the tolerances), the friction law, the mode in [Backward, last_mode] and its signal.
  void declare_friction_law(FrictionMode initial_mode, FrictionMode last_mode, double tau_nominal_N_m) {
    tau = this->variable("tau", "N.m", VarKind::Algebraic, tau_nominal_N_m, 0.0);
    law_ = this->equation("friction law");
    const int m0 = static_cast<int>(initial_mode);
    mode_ = this->mode("mode", m0, static_cast<int>(FrictionMode::Backward), static_cast<int>(last_mode));
    mode_out = this->signal_output("mode", "1", 1.0, static_cast<double>(m0));
    this->declare_zero_crossings(ModeMachine::kRoots);
  }

 private:
  const Derived& self() const { return static_cast<const Derived&>(*this); }

  // MSL PartialFriction's tau equation per mode (friction_mode.h lists the modes).
  template <class S>
  S friction_law(const LocalView<S>& v, int m, const S& w_rel) const {
    switch (static_cast<FrictionMode>(m)) {
      case FrictionMode::Forward:
        return v(tau) - self().sliding_torque(v, w_rel);
      case FrictionMode::Backward:
        return v(tau) + self().sliding_torque(v, S(-w_rel));
      case FrictionMode::Stuck:
        return v(T_lock_) * self().relative_acceleration(v) + w_rel;
      default:  // Free
        return S(v(tau));
    }
  }

  // What the mode machine sees at a root evaluation or an event.
  FrictionState state(const LocalView<double>& v) const {
    FrictionState s;
    s.w_rel = self().relative_speed(v);
    s.tau = v(tau);
    s.fn = self().normal_force(v);
    s.tau0_max = self().break_away_torque(v, s.fn);
    return s;
  }

  ParamRef T_lock_;
  EqRef law_;
  ModeRef mode_;
};

}  // namespace edrive
