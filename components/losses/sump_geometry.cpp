#include "components/losses/sump_geometry.h"

#include "lib/effect.h"

namespace edrive {

// The diagnosis effect of every churning component that dips through this geometry.
EDRIVE_DECLARE_EFFECT({.id = "churn_immersion",
                       .component = "churning (ChurningChangenet)",
                       .mechanism = "immersion: depth / oil level error",
                       .source = "immersion depth not published (erad2450.md)",
                       .beta_min = -0.7,
                       .beta_max = 2.0,
                       .expected_sign = 0,
                       .admissible = Range::closed(-0.9, 3.0),
                       .law = "immersion depth / oil level error: h_e (1 + beta) (diagnosis.md)",
                       .scope = ::edrive::EffectScope::LossMap,
                       .time_series_candidate = false})

ImmersionParams declare_immersion(Component& c, const std::string& prefix, const ImmersionSpec& s) {
  ImmersionParams p;
  p.kind = s.kind;
  const std::string q = prefix + ".";
  p.oil_volume = c.parameter(q + "V_oil", "m3", s.oil_volume_m3, Range::positive(), "oil fill volume V_oil (= V_0)");
  p.depth_floor = c.parameter(q + "h_min", "m", s.depth_floor_m, Range::positive(),
                              "smooth floor of the immersion depth (numerical guard)");
  p.immersion_effect = c.effect("churn_immersion");
  switch (s.kind) {
    case ImmersionSpec::Kind::GivenDepth:
      p.depth = c.parameter(q + "h_e", "m", s.depth_m, Range::non_negative(), "immersion depth h_e of the gear");
      break;
    case ImmersionSpec::Kind::RectangularSump:
      p.length = c.parameter(q + "sump_length", "m", s.rectangular.length_m, Range::positive(),
                             "rectangular sump: horizontal length in the wheel plane");
      p.width = c.parameter(q + "sump_width", "m", s.rectangular.width_m, Range::positive(),
                            "rectangular sump: axial width");
      p.floor_below_axis = c.parameter(q + "floor_below_axis", "m", s.rectangular.floor_below_axis_m,
                                       Range::positive(), "rectangular sump: floor depth below the wheel axis");
      break;
    case ImmersionSpec::Kind::CylindricalSump:
      p.radius = c.parameter(q + "housing_radius", "m", s.cylindrical.radius_m, Range::positive(),
                             "cylindrical housing segment: shell radius");
      p.cyl_length = c.parameter(q + "housing_length", "m", s.cylindrical.length_m, Range::positive(),
                                 "cylindrical housing segment: axial length");
      p.axis_offset = c.parameter(q + "axis_offset", "m", s.cylindrical.axis_offset_m, Range::any(),
                                  "cylindrical housing segment: housing axis below the wheel axis");
      break;
  }
  return p;
}

}  // namespace edrive
