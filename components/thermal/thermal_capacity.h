// Lumped thermal capacity (Modelica.Thermal.HeatTransfer.Components.HeatCapacitor):
//
//   C(T) dT/dt = Q_flow into the port   [W],  T [K]
//   C(T) = C                                      (constant capacity [J/K]), or
//   C(T) = m c_p0 (1 + a_cp (T - T_ref))          (mass [kg], linear specific heat [J/(kg K)])
//   times (1 + beta_extra_mass)                   (diagnosis.md catalogue "extra_mass": C (1 + beta), nominal 0)
//
// Energy: C(T) dT/dt = Q is the rate form of dU/dt = Q with the stored energy U(T) = integral of C(T) dT, so a
// temperature-dependent C conserves energy exactly (no "C dT + T dC" term: the state is T, the stored energy a
// function of it). For the linear law the change is closed-form (stored_heat_linear_cp below).
#pragma once

#include "lib/component.h"

namespace edrive {

// Stored-heat change U(T1) - U(T0) [J] of a capacity C(T) = C_ref (1 + a_cp (T - T_ref)) [J/K]:
//   integral_T0^T1 C dT = C_ref (T1 - T0) (1 + a_cp ((T0 + T1)/2 - T_ref))   (exact: C is linear in T).
double stored_heat_linear_cp(double C_ref_J_per_K, double a_cp_per_K, double T_ref_K, double T0_K, double T1_K);

// Mass and linear specific heat c_p(T) = c_p0 (1 + a_cp (T - T_ref)) of a capacity.
struct LinearSpecificHeat {
  double m_kg = 1.0;
  double c_p0_J_per_kgK = 1991.0;  // default: BOT350M3 oil at 40 degC (physics.md 2.4)
  double a_cp_per_K = 0.0;         // relative slope of c_p; 0 = constant c_p
  double T_ref_K = 313.15;         // temperature at which c_p = c_p0
};

class ThermalCapacity final : public Element<ThermalCapacity> {
 public:
  // Constant capacity C [J/K]. Parameters: C, effect.extra_mass.
  ThermalCapacity(const ComponentContext& ctx, double C_J_per_K, double T_start_K);
  // Mass with a linear specific heat. Parameters: m, c_p0, a_cp, T_ref, effect.extra_mass.
  ThermalCapacity(const ComponentContext& ctx, const LinearSpecificHeat& mass, double T_start_K);
  std::string type_name() const override;

  ThermalPort port;

  bool temperature_dependent() const { return linear_cp_; }
  // C(T) [J/K] and U(T1) - U(T0) [J] with the model's current parameter values (effect included).
  double heat_capacity(double T_K) const;
  double stored_heat_change(double T0_K, double T1_K) const;

  template <class S>
  S capacity(const LocalView<S>& v) const {
    const S C_ref = linear_cp_ ? S(v(m_) * v(c_p0_)) : S(v(C_));
    const S k_T = linear_cp_ ? S(1.0 + v(a_cp_) * (v(port) - v(T_ref_))) : S(1.0);
    return C_ref * k_T * (1.0 + v(extra_mass_));
  }

  template <class S>
  void residual(const LocalView<S>& v, LocalResidual<S>& r) const {
    r.flow(port) += capacity(v) * v.der(port);
  }

 private:
  void declare_common(double T_start_K);

  bool linear_cp_ = false;
  ParamRef C_;                        // constant capacity
  ParamRef m_, c_p0_, a_cp_, T_ref_;  // mass and linear specific heat
  ParamRef extra_mass_;               // diagnosis effect
};

}  // namespace edrive
