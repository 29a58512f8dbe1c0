#include "components/vehicle/open_differential.h"

#include "lib/model.h"
#include "lib/registry.h"

namespace edrive {

OpenDifferential::OpenDifferential(const ComponentContext& ctx) : Element(ctx) {
  carrier = rotary_port("carrier");
  left = rotary_port("left");
  right = rotary_port("right");
  tau = variable("tau", "N.m", VarKind::Algebraic, 1000.0, 0.0);
  constraint_ = equation("differential speed constraint");
}

std::string OpenDifferential::type_name() const { return "OpenDifferential"; }

}  // namespace edrive

EDRIVE_REGISTER_COMPONENT(OpenDifferential, [](edrive::System& s) -> edrive::Component& {
  return s.add<edrive::OpenDifferential>("diff");
})
