#include "components/losses/churning_iso_tr14179.h"

#include <fmt/format.h>

#include "lib/model.h"
#include "lib/registry.h"

namespace edrive {

ChurningIsoTr14179::ChurningIsoTr14179(const ComponentContext& ctx, const ChurningIsoTr14179Spec& spec)
    : Element(ctx) {
  const std::string R = " (physics.md 6.1, ISO/TR 14179-2) [R: not verified against the standard]";
  r_p_ = parameter("r_p", "m", spec.pitch_radius_m, Range::positive(), "pitch radius of the immersed gear (v_t = |w| r_p)");
  R_t_ = parameter("R_t", "m", spec.tip_radius_m, Range::positive(), "tip radius of the immersed gear");
  b_ = parameter("b", "m", spec.face_width_m, Range::positive(), "face width b");
  h_e1_ = parameter("h_e1", "m", spec.mating_gear_depth_m, Range::non_negative(), "immersion depth of the mating gear");
  h_c_ = parameter("h_c", "m", spec.contact_height_m, Range::positive(),
                   "height of the mesh contact point above the immersed gear's lowest point" + R);
  A_G_ = parameter("A_G", "m2", spec.housing_side_area_m2, Range::positive(), "housing side face area" + R);
  U_M_ = parameter("U_M", "m", spec.housing_circumference_m, Range::positive(), "housing inner circumference" + R);
  k_ref_ = parameter("omega_ref_ratio", "1", spec.omega_ref_ratio, Range::positive(),
                     "omega_ref / omega of the immersed gear (1: this gear; u: its pinion)" + R);
  w_eps_ = parameter("w_eps", "rad/s", spec.w_eps_rad_s, Range::positive(), "zero-speed regularisation speed");
  loss_scale_ = parameter("loss_scale", "1", 1.0, Range::non_negative(), "calibration factor on the churning torque (1 = nominal)");
  k1_ = parameter("C_Sp.k1", "1", 4.0 / 3.0, Range::positive(), "factor 4/3 of C_Sp" + R);
  ke_ = parameter("C_Sp.exponent", "1", 1.5, Range::any(), "exponent 1.5 of C_Sp" + R);
  k2_ = parameter("C_Sp.k2", "1", 2.0, Range::positive(), "factor 2 of C_Sp" + R);
  c1_h_ = parameter("C_1.immersion", "1", 0.063, Range::non_negative(), "immersion coefficient 0.063 of C_1" + R);
  c1_b_ = parameter("C_1.width", "1", 0.0128, Range::non_negative(), "face-width coefficient 0.0128 of C_1" + R);
  c1_exp_ = parameter("C_1.width_exponent", "1", 3.0, Range::any(), "face-width exponent 3 of C_1" + R);
  h_e0_ = parameter("h_e0", "m", 0.010, Range::positive(), "reference immersion depth 10 mm" + R);
  b0_ = parameter("b_0", "m", 0.010, Range::positive(), "reference face width 10 mm" + R);
  c2_div_ = parameter("C_2.divisor", "1", 80.0, Range::positive(), "divisor 80 of C_2" + R);
  c2_0_ = parameter("C_2.offset", "1", 0.2, Range::any(), "offset 0.2 of C_2" + R);
  v_t0_ = parameter("v_t0", "m/s", 10.0, Range::positive(), "reference pitch-line speed 10 m/s" + R);
  imm_ = declare_immersion(*this, "immersion", spec.immersion);
  flange = rotary_port("flange");
  heat_port = optional_heat_port("heat_port", 313.15);
}

std::string ChurningIsoTr14179::type_name() const { return "ChurningIsoTr14179"; }

void ChurningIsoTr14179::check_validity(double h_geo, double h_min) const {
  if (h_geo < h_min)
    warn("immersion depth below h_min (gear not immersed); the depth is floored at h_min", "h_e = {:.6g} m, h_min = {:.6g} m",
         h_geo, h_min);
}

}  // namespace edrive

// eRAD2450 stage-2 wheel with a 20 mm immersion depth, and the same wheel in a cylindrical housing segment.
EDRIVE_REGISTER_COMPONENT(ChurningIsoTr14179, [](edrive::System& s) -> edrive::Component& {
  return s.add<edrive::ChurningIsoTr14179>("churn_iso");
})
EDRIVE_REGISTER_COMPONENT(ChurningIsoTr14179CylindricalSump, [](edrive::System& s) -> edrive::Component& {
  edrive::ChurningIsoTr14179Spec spec;
  spec.immersion = edrive::ImmersionSpec::cylindrical_sump(1.2e-3, edrive::CylindricalSump{});
  return s.add<edrive::ChurningIsoTr14179>("churn_iso_cyl", spec);
})
