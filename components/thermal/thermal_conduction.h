// Fourier conduction through a plane wall (physics.md 9: q_x/A = -lambda dT/dx, integrated over the
// thickness at constant lambda):
//
//   Q_flow = lambda A / s (T_a - T_b)   [W] from a to b;  lambda [W/(m K)], A [m2], s [m]
//
// A ThermalConductance with G = lambda A / s, kept separate so the wall data are the parameters.
#pragma once

#include "lib/component.h"

namespace edrive {

class ThermalConduction final : public Element<ThermalConduction> {
 public:
  // Parameters: lambda, A, s.
  ThermalConduction(const ComponentContext& ctx, double lambda_W_per_mK, double area_m2, double thickness_m);
  std::string type_name() const override;

  ThermalPort port_a, port_b;

  template <class S>
  void residual(const LocalView<S>& v, LocalResidual<S>& r) const {
    const S Q = v(lambda_) * v(area_) / v(s_) * (v(port_a) - v(port_b));
    r.flow(port_a) += Q;
    r.flow(port_b) -= Q;
  }

 private:
  ParamRef lambda_, area_, s_;
};

}  // namespace edrive
