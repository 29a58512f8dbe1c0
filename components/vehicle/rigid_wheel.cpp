#include "components/vehicle/rigid_wheel.h"

#include <cmath>

#include "lib/error.h"
#include <fmt/format.h>

#include "lib/model.h"
#include "lib/registry.h"

namespace edrive {

RigidWheel::RigidWheel(const ComponentContext& ctx, double r_m, double J_kg_m2) : Element(ctx), r_(r_m) {
  if (!(std::isfinite(r_m) && r_m > 0.0))
    throw ModelError(fmt::format("component '{}': rolling radius r must be > 0 m (got {})", name(), r_m));
  J_ = parameter("J", "kg.m2", J_kg_m2, Range::non_negative(), "wheel rotational inertia (erad2450.md: 1.8 kg m2)");
  hub = rotary_port("hub");
  road = translational_port("road");
  F = variable("F", "N", VarKind::Algebraic, 1000.0, 0.0);
  kinematic_ratio(road, hub, r_m);
}

std::string RigidWheel::type_name() const { return "RigidWheel"; }

std::optional<Component::KineticEnergyStorage> RigidWheel::kinetic_energy_storage() const {
  return KineticEnergyStorage{J_, hub};
}

}  // namespace edrive

EDRIVE_REGISTER_COMPONENT(RigidWheel, [](edrive::System& s) -> edrive::Component& {
  return s.add<edrive::RigidWheel>("wheel", 0.336, 1.8);
})
