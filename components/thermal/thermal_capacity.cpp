#include "components/thermal/thermal_capacity.h"

#include <fmt/format.h>

#include "lib/effect.h"
#include "lib/error.h"
#include "lib/model.h"
#include "lib/registry.h"

namespace edrive {

// Diagnosis effects this component owns (diagnosis.md catalogue; plausible ranges: published spreads of each law).
EDRIVE_DECLARE_EFFECT({.id = "extra_mass",
                       .component = "thermal (capacities)",
                       .mechanism = "missing thermal mass: C (1 + beta) on the steel, oil and housing",
                       .source = "lumped masses of erad2450.md; flanges, the rotor and fixtures add mass",
                       .beta_min = -0.5,
                       .beta_max = 1.0,
                       .expected_sign = 0,
                       .admissible = Range::closed(-0.5, 2.0),
                       .law = "missing thermal mass: C (1 + beta)",
                       .scope = ::edrive::EffectScope::ThermalTransient,
                       .time_series_candidate = true})

double stored_heat_linear_cp(double C_ref_J_per_K, double a_cp_per_K, double T_ref_K, double T0_K, double T1_K) {
  return C_ref_J_per_K * (T1_K - T0_K) * (1.0 + a_cp_per_K * (0.5 * (T0_K + T1_K) - T_ref_K));
}

ThermalCapacity::ThermalCapacity(const ComponentContext& ctx, double C_J_per_K, double T_start_K) : Element(ctx) {
  C_ = parameter("C", "J/K", C_J_per_K, Range::positive(), "heat capacity");
  declare_common(T_start_K);
}

ThermalCapacity::ThermalCapacity(const ComponentContext& ctx, const LinearSpecificHeat& mass, double T_start_K)
    : Element(ctx), linear_cp_(true) {
  m_ = parameter("m", "kg", mass.m_kg, Range::positive(), "mass");
  c_p0_ = parameter("c_p0", "J/(kg.K)", mass.c_p0_J_per_kgK, Range::positive(), "specific heat at T_ref");
  a_cp_ = parameter("a_cp", "1/K", mass.a_cp_per_K, Range::closed(-0.01, 0.01),
                    "relative slope of c_p: c_p = c_p0 (1 + a_cp (T - T_ref))");
  T_ref_ = parameter("T_ref", "K", mass.T_ref_K, Range::positive(), "reference temperature of c_p0");
  declare_common(T_start_K);
}

void ThermalCapacity::declare_common(double T_start_K) {
  // diagnosis.md catalogue "extra_mass": missing thermal mass, C (1 + beta).
  extra_mass_ = effect("extra_mass");
  if (!(T_start_K > 0.0)) throw ModelError(fmt::format("component '{}': start temperature must be > 0 K", name()));
  port = thermal_port("port", T_start_K);
}


double ThermalCapacity::heat_capacity(double T_K) const {
  const double k = 1.0 + value(extra_mass_);
  if (!linear_cp_) return value(C_) * k;
  return value(m_) * value(c_p0_) * (1.0 + value(a_cp_) * (T_K - value(T_ref_))) * k;
}

double ThermalCapacity::stored_heat_change(double T0_K, double T1_K) const {
  const double k = 1.0 + value(extra_mass_);
  if (!linear_cp_) return value(C_) * k * (T1_K - T0_K);
  return stored_heat_linear_cp(value(m_) * value(c_p0_) * k, value(a_cp_), value(T_ref_), T0_K, T1_K);
}

std::string ThermalCapacity::type_name() const { return "ThermalCapacity"; }

}  // namespace edrive

EDRIVE_REGISTER_COMPONENT(ThermalCapacity, [](edrive::System& s) -> edrive::Component& {
  return s.add<edrive::ThermalCapacity>("cap", 450.0, 313.15);
})
namespace {
// eRAD2450 steel parts, 20 kg (erad2450.md "Thermal model"), with an illustrative c_p = 460 J/(kg K), slope 1e-3 1/K.
const bool edrive_registered_ThermalCapacityLinearCp = edrive::ComponentRegistry::instance().add(
    {"ThermalCapacityLinearCp", [](edrive::System& s) -> edrive::Component& {
       return s.add<edrive::ThermalCapacity>("cap_cp", edrive::LinearSpecificHeat{20.0, 460.0, 1e-3, 313.15}, 313.15);
     }});
}  // namespace
