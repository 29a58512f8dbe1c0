#include "components/thermal/thermal_conduction.h"

#include "lib/model.h"
#include "lib/registry.h"

namespace edrive {

ThermalConduction::ThermalConduction(const ComponentContext& ctx, double lambda_W_per_mK, double area_m2,
                                     double thickness_m)
    : Element(ctx) {
  lambda_ = parameter("lambda", "W/(m.K)", lambda_W_per_mK, Range::non_negative(), "thermal conductivity of the wall");
  area_ = parameter("A", "m2", area_m2, Range::positive(), "wall area");
  s_ = parameter("s", "m", thickness_m, Range::positive(), "wall thickness");
  port_a = thermal_port("port_a");
  port_b = thermal_port("port_b");
}

std::string ThermalConduction::type_name() const { return "ThermalConduction"; }

}  // namespace edrive

// Illustrative aluminium housing wall: lambda 160 W/(m K), 0.6 m2 (erad2450.md), 6 mm.
EDRIVE_REGISTER_COMPONENT(ThermalConduction, [](edrive::System& s) -> edrive::Component& {
  return s.add<edrive::ThermalConduction>("wall", 160.0, 0.6, 0.006);
})
