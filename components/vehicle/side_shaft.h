// Side shaft: linear torsion spring and damper in parallel (as components/rotary/spring_damper.h), with the
// stiffness given in the data's unit N m/deg and converted at the boundary, c [N m/rad] = c [N m/deg] * 180/pi
// (erad2450.md "Full vehicle": 200 N m/deg -> 11 459.156 N m/rad; damper 0.03 N m/(rad/s)).
//   d(phi)/dt = w_rel = w_b - w_a,   tau = c phi + d w_rel,   flange_b.tau = tau, flange_a.tau = -tau
//   damper loss P_loss = d w_rel^2 [W] -> heat port (optional) and signal P_loss
// flange_a: differential side, flange_b: wheel side. See docs/components/vehicle.md.
#pragma once

#include <numbers>

#include "lib/component.h"

namespace edrive {

struct SideShaftSpec {
  double c_N_m_per_deg = 200.0;  // erad2450.md
  double d_N_m_s_per_rad = 0.03;  // erad2450.md
  double phi_start_rad = 0.0;
};

class SideShaft final : public Element<SideShaft> {
 public:
  static constexpr double kRadPerDeg = std::numbers::pi / 180.0;

  explicit SideShaft(const ComponentContext& ctx, const SideShaftSpec& spec = {});
  std::string type_name() const override;
  // The spring: stored energy 1/2 c phi^2 (the shaft itself is massless: no kinetic energy).
  ParamRef stiffness() const { return c_; }

  RotaryPort flange_a, flange_b;
  ThermalPort heat_port;
  SignalOutput tau;     // shaft torque [N m]
  SignalOutput P_loss;  // damper power [W]
  VarRef phi;           // twist [rad]

  template <class S>
  void residual(const LocalView<S>& v, LocalResidual<S>& r) const {
    const S w_rel = v(flange_b) - v(flange_a);
    r[kinematics_] = v.der(phi) - w_rel;
    const S t = v(c_) * v(phi) + v(d_) * w_rel;
    r.flow(flange_b) += t;
    r.flow(flange_a) -= t;
    r.flow(heat_port) -= v(d_) * w_rel * w_rel;
    r.output(tau, t);
    r.output(P_loss, v(d_) * w_rel * w_rel);
  }

 private:
  ParamRef c_, d_;
  EqRef kinematics_;
};

}  // namespace edrive
