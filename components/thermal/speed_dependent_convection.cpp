#include "components/thermal/speed_dependent_convection.h"

#include "lib/effect.h"
#include "lib/model.h"
#include "lib/registry.h"

namespace edrive {

// Diagnosis effects this component owns (diagnosis.md catalogue; plausible ranges: published spreads of each law).
EDRIVE_DECLARE_EFFECT({.id = "h_speed",
                       .component = "thermal (steel -> oil convection)",
                       .mechanism = "speed law: convection grows with splash, alpha0 (1 + beta sqrt(w/w_ref))",
                       .source = "splash-lubricated gearboxes: Changenet et al. 2011 heat-transfer correlations",
                       .beta_min = 0.0,
                       .beta_max = 3.0,
                       .expected_sign = 1,
                       .admissible = Range::closed(-1.0, 5.0),
                       .law = "splash effect: alpha0 (1 + (k_w + beta) sqrt(|w|/w_ref))",
                       .scope = ::edrive::EffectScope::ThermalTransient,
                       .time_series_candidate = true})

SpeedDependentConvection::SpeedDependentConvection(const ComponentContext& ctx, double alpha0_W_per_m2K, double area_m2,
                                                   double k_w, double w_ref_rad_s, double w_eps_rad_s)
    : Element(ctx) {
  alpha0_ = parameter("alpha0", "W/(m2.K)", alpha0_W_per_m2K, Range::non_negative(), "heat transfer coefficient at rest");
  area_ = parameter("A", "m2", area_m2, Range::positive(), "heat transfer area");
  k_w_ = parameter("k_w", "1", k_w, Range::non_negative(), "splash gain: alpha0 (1 + k_w sqrt(|w|/w_ref))");
  w_ref_ = parameter("w_ref", "rad/s", w_ref_rad_s, Range::positive(), "reference speed of the splash law");
  w_eps_ = parameter("w_eps", "rad/s", w_eps_rad_s, Range::positive(), "zero-speed regularisation width of sqrt(|w|)");
  // diagnosis.md catalogue "h_speed": convection grows with splash, alpha0 (1 + beta sqrt(w)).
  effect_ = effect("h_speed");
  solid = thermal_port("solid");
  fluid = thermal_port("fluid");
  w = signal_input("w", "rad/s", 100.0);
}


std::string SpeedDependentConvection::type_name() const { return "SpeedDependentConvection"; }

}  // namespace edrive

// eRAD2450 steel parts to oil: 320 W/(m2 K) on 0.75 m2 (erad2450.md "Thermal model"); illustrative k_w = 0.2.
EDRIVE_REGISTER_COMPONENT(SpeedDependentConvection, [](edrive::System& s) -> edrive::Component& {
  return s.add<edrive::SpeedDependentConvection>("conv_w", 320.0, 0.75, 0.2);
})
