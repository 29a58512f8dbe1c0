#include "components/losses/bearing_schaeffler.h"

#include <fmt/format.h>

#include "components/lubricant/lubricant_presets.h"
#include "lib/effect.h"
#include "lib/error.h"
#include "lib/model.h"
#include "lib/registry.h"

namespace edrive {

// Diagnosis effects this component owns (diagnosis.md catalogue; plausible ranges: published spreads of each law).
EDRIVE_DECLARE_EFFECT({.id = "bearing_f0_scale",
                       .component = "bearing (BearingSchaeffler)",
                       .mechanism = "no-load drag level f0 (scale)",
                       .source = "Schaeffler HR1: f0 up to 3x with oil level, 2-5x freshly greased",
                       .beta_min = -0.7,
                       .beta_max = 3.0,
                       .expected_sign = 0,
                       .admissible = Range::at_least(-0.95),
                       .law = "no-load drag level: M0 (1 + beta)",
                       .scope = ::edrive::EffectScope::LossMap,
                       .time_series_candidate = true})

EDRIVE_DECLARE_EFFECT({.id = "bearing_f0_visc_law",
                       .component = "bearing (BearingSchaeffler)",
                       .mechanism = "no-load drag viscosity law: exponent of nu n",
                       .source = "Palmgren (nu n)^(2/3) vs SKF (nu n)^0.6 rolling term",
                       .beta_min = -0.5,
                       .beta_max = 0.5,
                       .expected_sign = 0,
                       .admissible = Range::closed(-2.0, 2.0),
                       .law = "exponent change of nu n in M0: M0 (nu n / ref)^beta",
                       .scope = ::edrive::EffectScope::LossMap,
                       .time_series_candidate = false})

EDRIVE_DECLARE_EFFECT({.id = "bearing_f1_scale",
                       .component = "bearing (BearingSchaeffler)",
                       .mechanism = "load friction level f1 (scale)",
                       .source = "Schaeffler HR1 f1 scatter",
                       .beta_min = -0.7,
                       .beta_max = 2.0,
                       .expected_sign = 0,
                       .admissible = Range::at_least(-0.95),
                       .law = "load friction level: M1 (1 + beta)",
                       .scope = ::edrive::EffectScope::LossMap,
                       .time_series_candidate = false})

EDRIVE_DECLARE_EFFECT({.id = "bearing_preload_temp",
                       .component = "bearing (BearingSchaeffler, tapered)",
                       .mechanism = "preload: tapered-pair preload changes with temperature",
                       .source = "thermal expansion of steel shaft vs aluminium housing",
                       .beta_min = -5.0,
                       .beta_max = 5.0,
                       .expected_sign = 0,
                       .admissible = Range::closed(-10.0, 10.0),
                       .law = "axial preload change with temperature: + beta F_ref (T - T_ref) / 40 K",
                       .scope = ::edrive::EffectScope::LossMap,
                       .time_series_candidate = true})

BearingSchaeffler::BearingSchaeffler(const ComponentContext& ctx, BearingType type, const BearingSchaefflerSpec& spec,
                                     const LubricantSpec& lubricant)
    : Element(ctx), type_(type) {
  d_ = parameter("d", "m", spec.d_bore_m, Range::positive(), "bore diameter");
  D_ = parameter("D", "m", spec.D_outer_m, Range::positive(), "outside diameter (d_M = (d + D)/2)");
  if (!(spec.D_outer_m > spec.d_bore_m)) {
    throw ModelError(fmt::format("component '{}': parameter 'D' ({} m) must exceed the bore 'd' ({} m)", name(),
                                 spec.D_outer_m, spec.d_bore_m));
  }
  f0_ = parameter("f0", "1", spec.f0, Range::non_negative(),
                  "Schaeffler speed/lubrication factor f_0 (HR1 2006, physics.md 7.2)");
  if (type == BearingType::DeepGrooveBall) {
    f1_ = parameter("f1", "1", spec.f1, Range::non_negative(),
                    "coefficient z of the load factor f_1 = z (P_0/C_0)^0.5 (HR1 2006, physics.md 7.2)");
    C0_ = parameter("C0", "N", spec.C0_N, Range::positive(), "basic static load rating");
  } else {
    f1_ = parameter("f1", "1", spec.f1, Range::non_negative(), "Schaeffler load factor f_1 (HR1 2006, physics.md 7.2)");
  }
  if (type == BearingType::TaperedRoller || type == BearingType::TaperedRollerPair) {
    Y_ = parameter("Y", "1", spec.Y, Range::positive(), "tapered roller bearing axial load factor Y");
  }
  loss_scale_ = parameter("loss_scale", "1", 1.0, Range::non_negative(), "calibration factor on the friction torque (1 = nominal)");
  fx_f0_ = effect("bearing_f0_scale");
  fx_f0_visc_ = effect("bearing_f0_visc_law");
  fx_f1_ = effect("bearing_f1_scale");
  fx_preload_ = effect("bearing_preload_temp");
  fx_nun_ref_ = parameter("effect.nu_n_ref", "mm2/s.rpm", 1e5, Range::positive(), "reference nu n of the f0 law effect");
  fx_F_ref_ = parameter("effect.F_ref", "N", type == BearingType::TaperedRoller || type == BearingType::TaperedRollerPair ? 1000.0 : 0.0,
                        Range::non_negative(), "preload scale of the preload effect (tapered bearings only)");
  fx_T_ref_ = parameter("effect.T_ref", "K", 313.15, Range::positive(), "reference temperature of the preload effect");
  // Handbook linear expansion coefficients: steel 11.5e-6 1/K, cast aluminium 23e-6 1/K (20-100 degC).
  fx_alpha_s_ = parameter("effect.alpha_shaft", "1/K", 11.5e-6, Range::positive(), "thermal expansion of the shaft (preload effect)");
  fx_alpha_h_ = parameter("effect.alpha_housing", "1/K", 23e-6, Range::positive(), "thermal expansion of the housing (preload effect)");
  w_eps_ = parameter("w_eps", "rad/s", spec.w_eps_rad_s, Range::positive(), "zero-speed regularisation width");
  F_eps_ = parameter("F_eps", "N", spec.F_eps_N, Range::positive(), "smoothing width of |F| and of the P_1/P_0 rules");
  low_speed_term_ = parameter("low_speed_term", "(mm2/s.rpm)^(2/3)", spec.low_speed_term, Range::positive(),
                              "catalogue substitute for (nu n)^(2/3) below nu n = 2000 (eq. 2.34: 160)");
  nu_n_eps_ = parameter("nu_n_eps", "mm2/s.rpm", spec.nu_n_eps, Range::non_negative(),
                        "smoothing width of the nu n floor (0: exact max)");
  T_min_ = parameter("T_min", "K", spec.T_min_K, Range::positive(),
                     "lowest temperature the viscosity is evaluated at (guard of the Walther law)");
  lube_ = declare_lubricant(*this, "oil", lubricant);

  flange = rotary_port("flange");
  load = load_input("load");
  heat_port = optional_heat_port("heat_port", 313.15);
  housing_port = optional_heat_port("housing_port", 313.15);
}

std::string BearingSchaeffler::type_name() const { return "BearingSchaeffler"; }

}  // namespace edrive

// eRAD2450 B12: deep groove ball bearing 6308 in gearbox oil (erad2450.md, physics.md 7.2(a)).
EDRIVE_REGISTER_COMPONENT(BearingSchaeffler, [](edrive::System& s) -> edrive::Component& {
  return s.add<edrive::BearingSchaeffler>("B12", edrive::BearingType::DeepGrooveBall, edrive::BearingSchaefflerSpec{},
                                          edrive::lubricants::bot350m3());
})
