// Tyre with longitudinal slip: the wheel hub (own speed w) and the road contact (velocity v) are coupled by
// a slip force, with the wheel's rotational inertia J.
//   slip       s   = (w r - v) / sqrt(v^2 + v_min^2)       (low-speed regularisation: v_min floor)
//   force      F_x = mu F_z sin(C atan(B s - E (B s - atan(B s))))   (Pacejka "magic formula", longitudinal)
//   hub        T_hub = J dw/dt + r F_x                      (torque balance of the wheel)
//   road       F_road = -F_x                                (F_x pushes the body forward when s > 0)
//   slip power P_loss = F_x (w r - v) >= 0 (for C in (0, 2), E <= 1), out as a signal (and heat port)
// Power balance: T_hub w + F_road v = d(J w^2 / 2)/dt + P_loss, exactly.
// Limitation: a slip tyre needs a slip speed to carry a force, so a vehicle held on a slope by a locked
// wheel creeps at (w r - v) = F_x / (mu F_z B C / v_min). Use RigidWheel for standstill holding.
// See docs/components/vehicle.md.
#pragma once

#include "lib/component.h"
#include "lib/scalar_math.h"

namespace edrive {

struct TyreSpec {
  double r_m = 0.336;      // rolling radius (erad2450.md, "Full vehicle": tyre radius 0.336 m)
  double J_kg_m2 = 1.8;    // wheel inertia (erad2450.md: 1.8 kg m2 each)
  double mu = 1.0;         // peak friction coefficient (erad2450.md braking: mu = 1)
  // Magic-formula shape, dry tarmac (MathWorks Simscape "Tire (Magic Formula)" road presets: B 10, C 1.9, E 0.97).
  double B = 10.0;
  double C = 1.9;
  double E = 0.97;
  double v_min_m_s = 0.5;  // low-speed floor of the slip denominator (assumption)
  // Normal load: a parameter (default: 2500 kg * 9.81 / 4 wheels, erad2450.md) or a signal input "F_z".
  double F_z_N = 2500.0 * 9.81 / 4.0;
  bool normal_load_input = false;
  double w_start_rad_s = 0.0;
};

class Tyre final : public Element<Tyre> {
 public:
  explicit Tyre(const ComponentContext& ctx, const TyreSpec& spec = {});
  std::string type_name() const override;
  // The wheel's rotation, J at the hub speed (the slip moves no mass).
  std::optional<KineticEnergyStorage> kinetic_energy_storage() const override;

  RotaryPort hub;
  TranslationalPort road;
  SignalInput F_z_in;     // "F_z" [N], only with spec.normal_load_input
  SignalOutput F_x;       // longitudinal force on the vehicle [N]
  SignalOutput slip;      // s [1]
  SignalOutput P_loss;    // slip power [W]
  ThermalPort heat_port;  // optional: the slip power leaves here too

  template <class S>
  void residual(const LocalView<S>& v, LocalResidual<S>& r) const {
    using namespace smath;
    const S& w = v(hub);
    const S& vel = v(road);
    const S v_slip = w * v(r_) - vel;
    const S s = v_slip / sqrt(vel * vel + v(v_min_) * v(v_min_));
    const S fz = use_fz_input_ ? S(v(F_z_in)) : S(v(F_z_));
    const S bs = v(B_) * s;
    const S fx = v(mu_) * fz * sin(v(C_) * atan(bs - v(E_) * (bs - atan(bs))));
    r.flow(hub) += v(J_) * v.der(hub) + v(r_) * fx;
    r.flow(road) -= fx;
    r.flow(heat_port) -= fx * v_slip;
    r.output(F_x, fx);
    r.output(slip, s);
    r.output(P_loss, fx * v_slip);
  }

 private:
  bool use_fz_input_;
  ParamRef r_, J_, mu_, B_, C_, E_, v_min_, F_z_;
};

}  // namespace edrive
