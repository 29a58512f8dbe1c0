#include "components/losses/seal_iso_tr14179.h"

#include "lib/effect.h"
#include "lib/model.h"
#include "lib/registry.h"

namespace edrive {

// Diagnosis effects this component owns (diagnosis.md catalogue; plausible ranges: published spreads of each law).
EDRIVE_DECLARE_EFFECT({.id = "seal_scale",
                       .component = "seal (SealIsoTr14179)",
                       .mechanism = "lip-seal friction level (scale)",
                       .source = "ISO/TR 14179-2 is a rough estimate (physics.md 8)",
                       .beta_min = -0.7,
                       .beta_max = 2.0,
                       .expected_sign = 0,
                       .admissible = Range::at_least(-0.95),
                       .law = "lip friction level: P (1 + beta)",
                       .scope = ::edrive::EffectScope::LossMap,
                       .time_series_candidate = true})

EDRIVE_DECLARE_EFFECT({.id = "seal_temp",
                       .component = "seal (SealIsoTr14179)",
                       .mechanism = "temperature law: lip friction rises when cold",
                       .source = "FKM lip seals stiffen when cold",
                       .beta_min = 0.0,
                       .beta_max = 1.5,
                       .expected_sign = 1,
                       .admissible = Range::closed(-2.0, 2.0),
                       .law = "lip friction rises when cold: P (1 - beta (T - T_ref)/40 K)",
                       .scope = ::edrive::EffectScope::LossMap,
                       .time_series_candidate = true})

SealIsoTr14179::SealIsoTr14179(const ComponentContext& ctx, double d_sh_m, SealContact contact,
                               double c_P_W_per_mm2_rpm, double w_eps_rad_s)
    : Element(ctx), contact_(contact) {
  d_sh_ = parameter("d_sh", "m", d_sh_m, Range::positive(), "shaft (seal inner) diameter");
  if (contact == SealContact::ContactLip) {
    c_P_ = parameter("c_P", "W/(mm2.rpm)", c_P_W_per_mm2_rpm, Range::non_negative(),
                     "seal loss constant of P = c_P d_sh^2 n (ISO/TR 14179-2, physics.md 8 and 1 #1)");
    loss_scale_ = parameter("loss_scale", "1", 1.0, Range::non_negative(), "calibration factor on the seal torque (1 = nominal)");
    fx_scale_ = effect("seal_scale");
    fx_temp_ = effect("seal_temp");
    fx_T_ref_ = parameter("effect.T_ref", "K", 313.15, Range::positive(), "reference temperature of the seal effect");
    w_eps_ = parameter("w_eps", "rad/s", w_eps_rad_s, Range::positive(), "zero-speed regularisation width");
  }
  flange = rotary_port("flange");
  heat_port = optional_heat_port("heat_port", 313.15);
}

std::string SealIsoTr14179::type_name() const { return "SealIsoTr14179"; }

}  // namespace edrive

// eRAD2450 S01: lip seal on the 38 mm input shaft (erad2450.md, physics.md 8).
EDRIVE_REGISTER_COMPONENT(SealIsoTr14179, [](edrive::System& s) -> edrive::Component& {
  return s.add<edrive::SealIsoTr14179>("S01", 0.038);
})
