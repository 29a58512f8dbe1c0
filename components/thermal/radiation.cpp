#include "components/thermal/radiation.h"

#include "lib/effect.h"
#include "lib/model.h"
#include "lib/registry.h"

namespace edrive {

// Diagnosis effects this component owns (diagnosis.md catalogue; plausible ranges: published spreads of each law).
EDRIVE_DECLARE_EFFECT({.id = "radiation",
                       .component = "thermal (housing -> ambient)",
                       .mechanism = "housing radiation missing: + beta eps sigma A (T^4 - T_amb^4)",
                       .source = "physics.md 9 (eps sigma A (T^4 - T_amb^4))",
                       .beta_min = 0.0,
                       .beta_max = 1.2,
                       .expected_sign = 1,
                       .admissible = Range::closed(-1.0, 5.0),
                       .law = "radiation effect: Q = (scale + beta) eps sigma A (T_a^4 - T_b^4)",
                       .scope = ::edrive::EffectScope::ThermalTransient,
                       .time_series_candidate = true})

Radiation::Radiation(const ComponentContext& ctx, double emissivity, double area_m2, bool nominal_on) : Element(ctx) {
  eps_ = parameter("eps", "1", emissivity, Range::closed(0.0, 1.0), "emissivity of the surface (grey body)");
  area_ = parameter("A", "m2", area_m2, Range::positive(), "radiating area");
  scale_ = parameter("scale", "1", nominal_on ? 1.0 : 0.0, Range::non_negative(),
                     "nominal factor on the radiation (1 = physics.md 9; 0 = not in the nominal model)");
  // diagnosis.md catalogue "radiation": housing radiation missing, + beta eps sigma A (T^4 - T_amb^4).
  effect_ = effect("radiation");
  port_a = thermal_port("port_a");
  port_b = thermal_port("port_b");
}


double Radiation::heat_flow(double T_a_K, double T_b_K) const {
  const double Ta2 = T_a_K * T_a_K, Tb2 = T_b_K * T_b_K;
  return (value(scale_) + value(effect_)) * value(eps_) * kStefanBoltzmann * value(area_) * (Ta2 * Ta2 - Tb2 * Tb2);
}

std::string Radiation::type_name() const { return "Radiation"; }

}  // namespace edrive

// eRAD2450 housing: 0.6 m2 to ambient (erad2450.md "Thermal model"), illustrative emissivity 0.9.
EDRIVE_REGISTER_COMPONENT(Radiation, [](edrive::System& s) -> edrive::Component& {
  return s.add<edrive::Radiation>("rad", 0.9, 0.6);
})
