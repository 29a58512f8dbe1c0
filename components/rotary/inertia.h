// Rotating rigid body (Modelica.Mechanics.Rotational.Components.Inertia).
//   J dw/dt = tau_a + tau_b   [N m], both flanges at the same speed w [rad/s]
// The two flanges are one node; the inertia adds J dw/dt to that node's torque balance, so the speed is
// the node's unknown and becomes differential.
#pragma once

#include <optional>

#include "lib/component.h"

namespace edrive {

class Inertia final : public Element<Inertia> {
 public:
  // J_kg_m2 > 0; w_start_rad_s: initial speed (fixed), if given.
  Inertia(const ComponentContext& ctx, double J_kg_m2, std::optional<double> w_start_rad_s = std::nullopt);
  std::string type_name() const override;
  std::optional<KineticEnergyStorage> kinetic_energy_storage() const override;  // J at the flanges' speed

  RotaryPort flange_a, flange_b;

  template <class S>
  void residual(const LocalView<S>& v, LocalResidual<S>& r) const {
    r.flow(flange_a) += v(J_) * v.der(flange_a);
  }

 private:
  ParamRef J_;
};

}  // namespace edrive
