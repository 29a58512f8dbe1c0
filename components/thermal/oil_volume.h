// The oil fill as a lumped thermal capacity (physics.md 2.2, 2.4; erad2450.md "Thermal model"):
//
//   rho(T) = rho15 (1 - a_rho (T_degC - 15))                 [kg/m3]  (physics.md 2.2)
//   m      = rho(T_fill) V_fill                              [kg]     fill volume V_fill measured at T_fill
//   c_p(T) = c_p0 (1 + a_cp (T - T_ref))                     [J/(kg K)]
//   C(T)   = m c_p(T) (1 + beta_extra_mass)                  [J/K]
//   C(T) dT/dt = Q_flow into the port                        [W]
//
// The fill is a closed mass: as it warms the volume V(T) = m / rho(T) expands, and rho(T) c_p V(T) = m c_p
// exactly, so the capacity does not depend on the density law except through the fill mass.
#pragma once

#include "lib/component.h"

namespace edrive {

// Data of an oil fill. Defaults: eRAD2450 with BOT350M3 oil.
struct OilFill {
  double V_fill_m3 = 1.2e-3;        // 1.2 dm3 (erad2450.md "Thermal model"; physics.md 2.4: 1200 +- 60 ml)
  double T_fill_K = 288.15;         // 15 degC: assumption, the sources give no fill temperature
  double rho15_kg_per_m3 = 852.0;   // physics.md 2.2 (Table 3-5)
  double a_rho_per_K = 9.742e-4;    // physics.md 2.2 (thesis-consistent value)
  double c_p0_J_per_kgK = 1991.0;   // physics.md 2.4, at 40 degC
  double a_cp_per_K = 0.0;          // no temperature slope given in the sources
  double T_ref_K = 313.15;          // 40 degC: where c_p0 holds
};

class OilVolume final : public Element<OilVolume> {
 public:
  // Parameters: V_fill, T_fill, rho15, a_rho, c_p0, a_cp, T_ref, effect.extra_mass.
  OilVolume(const ComponentContext& ctx, double T_start_K, const OilFill& fill = OilFill{});
  std::string type_name() const override;

  ThermalPort port;

  // With the model's current parameter values:
  double density(double T_K) const;        // rho(T) [kg/m3]
  double mass() const;                     // m = rho(T_fill) V_fill [kg]
  double volume(double T_K) const;         // V(T) = m / rho(T) [m3] (thermal expansion of the fill)
  double heat_capacity(double T_K) const;  // C(T) [J/K], effect included
  double stored_heat_change(double T0_K, double T1_K) const;  // U(T1) - U(T0) [J]

  template <class S>
  S capacity(const LocalView<S>& v) const {
    const S rho_fill = v(rho15_) * (1.0 - v(a_rho_) * (v(T_fill_) - kT15));
    const S c_p = v(c_p0_) * (1.0 + v(a_cp_) * (v(port) - v(T_ref_)));
    return rho_fill * v(V_fill_) * c_p * (1.0 + v(extra_mass_));
  }

  template <class S>
  void residual(const LocalView<S>& v, LocalResidual<S>& r) const {
    r.flow(port) += capacity(v) * v.der(port);
  }

 private:
  static constexpr double kT15 = 288.15;  // 15 degC [K], reference of rho15

  ParamRef V_fill_, T_fill_, rho15_, a_rho_, c_p0_, a_cp_, T_ref_, extra_mass_;
};

}  // namespace edrive
