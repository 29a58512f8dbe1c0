// Ideal open differential (lossless, no spider inertia): the carrier speed is the mean of the wheel-side
// speeds and each side gets half the carrier torque (erad2450.md "Full vehicle": "each driven wheel gets
// half the gearbox output torque").
//   w_carrier = (w_left + w_right) / 2                   (own equation; three speeds, so no kinematic cluster)
//   carrier.tau = 2 tau,  left.tau = right.tau = -tau     (tau: torque delivered to each side, own unknown)
// Power: 2 tau w_c - tau w_l - tau w_r = 0 by the constraint. The constraint is index-1 only if the side
// speeds are algebraic (a compliant, damped side shaft on each side: SideShaft with d > 0) or the carrier
// speed is; a rigid inertia on all three ports would make it index-2. See docs/components/vehicle.md.
#pragma once

#include "lib/component.h"

namespace edrive {

class OpenDifferential final : public Element<OpenDifferential> {
 public:
  explicit OpenDifferential(const ComponentContext& ctx);
  std::string type_name() const override;

  RotaryPort carrier, left, right;
  VarRef tau;  // torque delivered to each side [N m]

  template <class S>
  void residual(const LocalView<S>& v, LocalResidual<S>& r) const {
    r[constraint_] = v(carrier) - 0.5 * (v(left) + v(right));
    r.flow(carrier) += 2.0 * v(tau);
    r.flow(left) -= v(tau);
    r.flow(right) -= v(tau);
  }

 private:
  EqRef constraint_;
};

}  // namespace edrive
