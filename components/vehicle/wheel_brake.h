// Friction brake of a wheel driven by a torque command [N m], smooth at standstill and holding without
// drift: Dahl's friction model (P. R. Dahl, "A solid friction model", Aerospace Corp. TOR-0158, 1968) in
// normalised form, with a LuGre-type damping of the bristle (Canudas de Wit et al., IEEE TAC 40(3), 1995):
//   phi_c dz/dt = w - |w| z                      z in [-1, 1]: normalised bristle state (own unknown)
//   tau         = T_c (z + t_d g(w) dz/dt),  T_c = max(T_cmd, 0)     brake torque opposing w [N m]
//   g(w)        = exp(-(w / w_d)^2): the bristle damping acts near standstill only (LuGre's velocity-dependent
//                 sigma_1), so engaging the brake at speed gives no extra impulse T_c t_d
// Sliding (|w| >> phi_c / time scale): z -> sign(w), tau -> T_c sign(w) (Coulomb). At standstill the bristle
// acts as a torsion spring T_c / phi_c with the damper T_c t_d / phi_c, so a held wheel settles at a finite
// deflection |phi| <= phi_c and then stays: no creep (a tanh(w / w_eps) brake would creep at
// w = w_eps atanh(T_load / T_c)). The torque is continuous in w; no modes, no events, and any number of
// these brakes may sit on one rigid (kinematic) cluster.
// The flange is one node: flow(flange) += tau. All mechanical power tau w leaves as heat (heat port,
// optional) and as the signal P_loss; the bristle's elastic energy T_c z^2 phi_c / 2 (< 5 J at 8240 N m) is
// counted as heat at once. See docs/components/vehicle.md.
#pragma once

#include "lib/component.h"
#include "lib/scalar_math.h"

namespace edrive {

struct WheelBrakeSpec {
  double phi_c_rad = 1e-3;  // bristle angle: wheel rotation to build up the full torque (assumption)
  double t_d_s = 0.02;      // bristle damping time (critical for 2000 N m on a 2500 kg car's wheel)
  double w_d_rad_s = 0.1;   // speed scale of the damping's fade-out (assumption)
  double z_start = 0.0;
};

class WheelBrake final : public Element<WheelBrake> {
 public:
  explicit WheelBrake(const ComponentContext& ctx, const WheelBrakeSpec& spec = {});
  std::string type_name() const override;

  RotaryPort flange;      // the wheel hub
  SignalInput T_cmd;      // brake torque command [N m] (>= 0; negative values act as 0)
  SignalOutput tau;       // brake torque on the wheel, opposing its rotation [N m]
  SignalOutput P_loss;    // brake power [W] = tau w
  ThermalPort heat_port;  // optional: the brake power leaves here
  VarRef z;

  template <class S>
  void residual(const LocalView<S>& v, LocalResidual<S>& r) const {
    using namespace smath;
    const S& w = v(flange);
    const S Tc = v(T_cmd) > 0.0 ? S(v(T_cmd)) : S(0.0);
    r[bristle_] = v(phi_c_) * v.der(z) - (w - abs(w) * v(z));
    const S g = exp(-square(w / v(w_d_)));
    const S t = Tc * (v(z) + v(t_d_) * g * v.der(z));
    r.flow(flange) += t;
    r.flow(heat_port) -= t * w;
    r.output(tau, t);
    r.output(P_loss, t * w);
  }

 private:
  ParamRef phi_c_, t_d_, w_d_;
  EqRef bristle_;
};

}  // namespace edrive
