// Rigid wheel: rolling without slip at a fixed rolling radius r, with the wheel's rotational inertia J.
//   v_road = r w_hub                       (kinematic: one cluster unknown, no equation, index-1)
//   T_hub + r F_road = J dw/dt             (torque balance of the wheel; F_road is the own unknown `F`)
// F is the force INTO the wheel at the road port: a driving wheel pushes the body, so F < 0 when driving.
// Lossless (rolling resistance is the body's F_roll). r is topology (the cluster's ratio), fixed at
// construction like IdealGear's ratio, so it is not a model parameter. See docs/components/vehicle.md.
#pragma once

#include "lib/component.h"

namespace edrive {

class RigidWheel final : public Element<RigidWheel> {
 public:
  // r_m: rolling radius [m] (erad2450.md "Full vehicle": tyre radius 0.336 m); J_kg_m2: wheel inertia
  // (erad2450.md: 1.8 kg m2 each).
  RigidWheel(const ComponentContext& ctx, double r_m = 0.336, double J_kg_m2 = 1.8);
  std::string type_name() const override;
  std::optional<KineticEnergyStorage> kinetic_energy_storage() const override;  // J at the hub speed
  double radius() const { return r_; }

  RotaryPort hub;
  TranslationalPort road;
  VarRef F;  // contact force into the wheel at the road port [N]

  template <class S>
  void residual(const LocalView<S>& v, LocalResidual<S>& r) const {
    r.flow(road) += v(F);
    r.flow(hub) += v(J_) * v.der(hub) - r_ * v(F);
  }

 private:
  double r_;
  ParamRef J_;
};

}  // namespace edrive
