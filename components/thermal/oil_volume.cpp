#include "components/thermal/oil_volume.h"

#include <fmt/format.h>

#include "components/thermal/thermal_capacity.h"
#include "lib/effect.h"
#include "lib/error.h"
#include "lib/model.h"
#include "lib/registry.h"

namespace edrive {

OilVolume::OilVolume(const ComponentContext& ctx, double T_start_K, const OilFill& fill) : Element(ctx) {
  V_fill_ = parameter("V_fill", "m3", fill.V_fill_m3, Range::positive(), "oil fill volume, measured at T_fill");
  T_fill_ = parameter("T_fill", "K", fill.T_fill_K, Range::closed(233.15, 423.15), "temperature at which V_fill is measured");
  rho15_ = parameter("rho15", "kg/m3", fill.rho15_kg_per_m3, Range::positive(), "density at 15 degC (physics.md 2.2)");
  a_rho_ = parameter("a_rho", "1/K", fill.a_rho_per_K, Range::closed(0.0, 2e-3),
                     "density expansion coefficient: rho = rho15 (1 - a_rho (T_degC - 15)) (physics.md 2.2)");
  c_p0_ = parameter("c_p0", "J/(kg.K)", fill.c_p0_J_per_kgK, Range::positive(), "specific heat at T_ref (physics.md 2.4)");
  a_cp_ = parameter("a_cp", "1/K", fill.a_cp_per_K, Range::closed(-0.01, 0.01),
                    "relative slope of c_p: c_p = c_p0 (1 + a_cp (T - T_ref))");
  T_ref_ = parameter("T_ref", "K", fill.T_ref_K, Range::positive(), "reference temperature of c_p0");
  // diagnosis.md catalogue "extra_mass": missing thermal mass, C (1 + beta).
  extra_mass_ = effect("extra_mass");
  if (!(T_start_K > 0.0)) throw ModelError(fmt::format("component '{}': start temperature must be > 0 K", name()));
  port = thermal_port("port", T_start_K);
}


double OilVolume::density(double T_K) const { return value(rho15_) * (1.0 - value(a_rho_) * (T_K - kT15)); }

double OilVolume::mass() const { return density(value(T_fill_)) * value(V_fill_); }

double OilVolume::volume(double T_K) const { return mass() / density(T_K); }

double OilVolume::heat_capacity(double T_K) const {
  return mass() * value(c_p0_) * (1.0 + value(a_cp_) * (T_K - value(T_ref_))) * (1.0 + value(extra_mass_));
}

double OilVolume::stored_heat_change(double T0_K, double T1_K) const {
  return stored_heat_linear_cp(mass() * value(c_p0_) * (1.0 + value(extra_mass_)), value(a_cp_), value(T_ref_), T0_K, T1_K);
}

std::string OilVolume::type_name() const { return "OilVolume"; }

}  // namespace edrive

// eRAD2450 oil fill, with an illustrative c_p slope so the Jacobian test sees the T dependence.
EDRIVE_REGISTER_COMPONENT(OilVolume, [](edrive::System& s) -> edrive::Component& {
  edrive::OilFill fill;
  fill.a_cp_per_K = 1.5e-3;
  return s.add<edrive::OilVolume>("oil", 313.15, fill);
})
