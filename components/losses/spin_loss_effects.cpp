#include "components/losses/spin_loss_effects.h"

#include "components/lubricant/lubricant_presets.h"
#include "lib/effect.h"
#include "lib/model.h"
#include "lib/registry.h"

namespace edrive {

// Diagnosis effects this component owns (diagnosis.md catalogue; plausible ranges: published spreads of each law).
EDRIVE_DECLARE_EFFECT({.id = "windage_w3",
                       .component = "windage (SpinLossEffects, input)",
                       .mechanism = "speed law: windage of the fast input gear / rotor (drag torque ~ w^2)",
                       .source = "Dawson; Seetharaman & Kahraman",
                       .beta_min = 0.0,
                       .beta_max = 20.0,
                       .expected_sign = 1,
                       .admissible = Range::closed(-5.0, 50.0),
                       .law = "windage: P = beta c_w w^3",
                       .scope = ::edrive::EffectScope::LossMap,
                       .time_series_candidate = true})

EDRIVE_DECLARE_EFFECT({.id = "pump_loss",
                       .component = "pump (SpinLossEffects, input)",
                       .mechanism = "speed law with viscosity: spin losses ~ w sqrt(nu)",
                       .source = "oil pumping / squeezing, Seetharaman & Kahraman",
                       .beta_min = 0.0,
                       .beta_max = 20.0,
                       .expected_sign = 1,
                       .admissible = Range::closed(-5.0, 50.0),
                       .law = "spin loss: P = beta c_p w sqrt(nu)",
                       .scope = ::edrive::EffectScope::LossMap,
                       .time_series_candidate = true})

EDRIVE_DECLARE_EFFECT({.id = "const_drag_torque",
                       .component = "input drag (SpinLossEffects, input)",
                       .mechanism = "speed law linear: constant drag at the input (coupling, grease bearings)",
                       .source = "seal friction of 2RS bearings, coupling",
                       .beta_min = 0.0,
                       .beta_max = 20.0,
                       .expected_sign = 1,
                       .admissible = Range::closed(-5.0, 50.0),
                       .law = "constant drag: P = beta c_c w",
                       .scope = ::edrive::EffectScope::LossMap,
                       .time_series_candidate = false})

EDRIVE_DECLARE_EFFECT({.id = "sensor_offset_out",
                       .component = "sensor (output torque flange)",
                       .mechanism = "offset: output torque-flange zero offset (measurement, not physics)",
                       .source = "flange zero drift, +-0.05 % of range",
                       .beta_min = -5.0,
                       .beta_max = 5.0,
                       .expected_sign = 0,
                       .admissible = Range::closed(-50.0, 50.0),
                       .law = "output flange offset: P = beta c_o w",
                       .scope = ::edrive::EffectScope::LossMap,
                       .time_series_candidate = false})

SpinLossEffects::SpinLossEffects(const ComponentContext& ctx, Site site, const LubricantSpec& oil) : Element(ctx), site_(site) {
  flange = rotary_port("flange");
  heat_port = optional_heat_port("heat_port", 313.15);
  w_eps_ = parameter("w_eps", "rad/s", 0.1, Range::positive(), "zero-speed regularisation width");
  if (site == Site::Input) {
    windage_ = effect("windage_w3");
    pump_ = effect("pump_loss");
    drag_ = effect("const_drag_torque");
    // c_w: 2e-7 W/(rad/s)^3 gives 118 W at 838 rad/s (8000 rpm); c_p: 0.02 gives 95 W at 838 rad/s and 32 mm2/s;
    // c_c: 0.1 N m gives 84 W at 838 rad/s.
    c_w_ = parameter("effect.c_w", "N.m.s2/rad2", 2e-7, Range::positive(), "windage coefficient for beta = 1");
    c_p_ = parameter("effect.c_p", "N.m/(mm2/s)^0.5", 0.02, Range::positive(), "pump-loss coefficient for beta = 1");
    c_c_ = parameter("effect.c_c", "N.m", 0.1, Range::positive(), "drag torque for beta = 1");
    oil_ = declare_lubricant(*this, "oil", oil);
  } else {
    offset_ = effect("sensor_offset_out");
    c_o_ = parameter("effect.c_o", "N.m", 1.0, Range::positive(), "offset torque for beta = 1");
  }
}

std::string SpinLossEffects::type_name() const { return "SpinLossEffects"; }

}  // namespace edrive

namespace {
edrive::Component& make_spin_effects(edrive::System& s) {
  auto& c = s.add<edrive::SpinLossEffects>("spin_effects", edrive::SpinLossEffects::Site::Input, edrive::lubricants::bot350m3());
  // The registry probes the Jacobian at beta = 0.3 so every term is exercised.
  for (const char* p : {"windage_w3", "pump_loss", "const_drag_torque"})
    c.model().parameters().set(c.name() + ".effect." + p, 0.3);
  return c;
}
}  // namespace
EDRIVE_REGISTER_COMPONENT(SpinLossEffects, make_spin_effects)
