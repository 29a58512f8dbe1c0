#include "components/rotary/inertia.h"

#include "lib/registry.h"
#include "lib/model.h"

namespace edrive {

Inertia::Inertia(const ComponentContext& ctx, double J_kg_m2, std::optional<double> w_start_rad_s) : Element(ctx) {
  J_ = parameter("J", "kg.m2", J_kg_m2, Range::positive(), "moment of inertia");
  flange_a = rotary_port("flange_a", w_start_rad_s);
  flange_b = rotary_port("flange_b");
  rigid(flange_a, flange_b);
}

std::string Inertia::type_name() const { return "Inertia"; }

std::optional<Component::KineticEnergyStorage> Inertia::kinetic_energy_storage() const {
  return KineticEnergyStorage{J_, flange_a};
}

}  // namespace edrive

EDRIVE_REGISTER_COMPONENT(Inertia, [](edrive::System& s) -> edrive::Component& { return s.add<edrive::Inertia>("J", 0.7); })
