// Convection whose coefficient grows with oil splash from a shaft speed signal w [rad/s]
// (diagnosis.md catalogue "h_speed": alpha0 (1 + beta sqrt(w)), made dimensionless with w_ref):
//
//   alpha  = alpha0 (1 + (k_w + beta) r(w) / sqrt(w_ref))    [W/(m2 K)]
//   Q_flow = alpha A (T_solid - T_fluid)                      [W] from solid to fluid
//
// r(w) = w^2 (w^2 + w_eps^2)^(-3/4) is a smooth sqrt(|w|): C-infinity, r = 0 and dr/dw = 0 at w = 0
// (sqrt(|w|) has an infinite slope there), relative error (1 + w_eps^2/w^2)^(-3/4) - 1 ~ -0.75 (w_eps/w)^2
// (-7.5e-7 at w = 100 rad/s with w_eps = 0.1 rad/s). k_w = 0 (nominal): plain convection alpha0; beta is the
// diagnosis effect "effect.h_speed" (nominal 0).
#pragma once

#include "lib/component.h"
#include "lib/scalar_math.h"

namespace edrive {

class SpeedDependentConvection final : public Element<SpeedDependentConvection> {
 public:
  // Parameters: alpha0, A, k_w, w_ref, w_eps, effect.h_speed.
  SpeedDependentConvection(const ComponentContext& ctx, double alpha0_W_per_m2K, double area_m2, double k_w = 0.0,
                           double w_ref_rad_s = 100.0, double w_eps_rad_s = 0.1);
  std::string type_name() const override;

  ThermalPort solid, fluid;
  SignalInput w;  // shaft speed [rad/s]; only |w| matters

  // alpha(w) [W/(m2 K)] with the model's current parameter values.
  double coefficient(double w_rad_s) const { return alpha(w_rad_s, value(alpha0_), value(k_w_), value(effect_), value(w_ref_), value(w_eps_)); }

  template <class S>
  void residual(const LocalView<S>& v, LocalResidual<S>& r) const {
    const S Q = alpha(S(v(w)), v(alpha0_), v(k_w_), v(effect_), v(w_ref_), v(w_eps_)) * v(area_) * (v(solid) - v(fluid));
    r.flow(solid) += Q;
    r.flow(fluid) -= Q;
  }

 private:
  template <class S>
  static S alpha(const S& w_, const S& alpha0, const S& k_w, const S& beta, const S& w_ref, const S& w_eps) {
    using namespace smath;
    const S w2 = w_ * w_;
    const S root_w = w2 * pow(w2 + w_eps * w_eps, -0.75);  // smooth sqrt(|w|) [sqrt(rad/s)]
    return alpha0 * (1.0 + (k_w + beta) * root_w / sqrt(w_ref));
  }

  ParamRef alpha0_, area_, k_w_, w_ref_, w_eps_, effect_;
};

}  // namespace edrive
