// Net grey-body radiation between a surface (port_a) and large surroundings (port_b) (physics.md 9 and
// correction 12 of its table 1):
//
//   Q_flow = (scale + beta) eps sigma A (T_a^4 - T_b^4)   [W] from a to b,  T [K]
//
// sigma = 5.670374419e-8 W/(m2 K4) (CODATA 2018; physics.md 9 quotes 5.670374e-8). beta is the diagnosis
// effect "effect.radiation" (diagnosis.md catalogue: housing radiation missing, + beta eps sigma A (T^4 - T_amb^4)).
// Built with nominal_on = true (default), scale = 1: the nominal model radiates, the effect scales it by
// (1 + beta). Built with nominal_on = false, scale = 0: a hook for radiation the nominal model lacks; it
// contributes beta eps sigma A (T_a^4 - T_b^4) only, exactly zero at beta = 0.
#pragma once

#include "lib/component.h"

namespace edrive {

inline constexpr double kStefanBoltzmann = 5.670374419e-8;  // W/(m2 K4), CODATA 2018 (exact in the 2019 SI)

class Radiation final : public Element<Radiation> {
 public:
  // Parameters: eps, A, scale (1 if nominal_on, else 0), effect.radiation.
  Radiation(const ComponentContext& ctx, double emissivity, double area_m2, bool nominal_on = true);
  std::string type_name() const override;

  ThermalPort port_a;  // the radiating surface
  ThermalPort port_b;  // the surroundings

  // Q_flow from a to b [W] at temperatures T_a, T_b with the model's current parameter values.
  double heat_flow(double T_a_K, double T_b_K) const;

  template <class S>
  void residual(const LocalView<S>& v, LocalResidual<S>& r) const {
    const S Ta2 = v(port_a) * v(port_a);
    const S Tb2 = v(port_b) * v(port_b);
    const S Q = (v(scale_) + v(effect_)) * v(eps_) * kStefanBoltzmann * v(area_) * (Ta2 * Ta2 - Tb2 * Tb2);
    r.flow(port_a) += Q;
    r.flow(port_b) -= Q;
  }

 private:
  ParamRef eps_, area_, scale_, effect_;
};

}  // namespace edrive
