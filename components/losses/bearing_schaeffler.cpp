#include "components/losses/bearing_schaeffler.h"

#include <fmt/format.h>

#include "components/lubricant/lubricant_presets.h"
#include "lib/error.h"
#include "lib/model.h"
#include "lib/registry.h"

namespace edrive {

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
  fx_f0_ = parameter("effect.bearing_f0_scale", "1", 0.0, Range::at_least(-0.95), "no-load drag level: M0 (1 + beta)");
  fx_f0_visc_ = parameter("effect.bearing_f0_visc_law", "1", 0.0, Range::closed(-2.0, 2.0), "exponent change of nu n in M0: M0 (nu n / ref)^beta");
  fx_f1_ = parameter("effect.bearing_f1_scale", "1", 0.0, Range::at_least(-0.95), "load friction level: M1 (1 + beta)");
  fx_preload_ = parameter("effect.bearing_preload_temp", "1", 0.0, Range::closed(-10.0, 10.0),
                          "axial preload change with temperature: + beta F_ref (T - T_ref) / 40 K");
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
