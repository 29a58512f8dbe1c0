#include "models/vehicle/kinetic_work_meters.h"

#include <algorithm>

#include "models/vehicle/energy_meters.h"
#include "models/vehicle/handle_names.h"

namespace edrive::vehicle {

std::vector<KineticMeter> add_kinetic_work_meters(Model& model) {
  // The bodies first: adding the meters grows the component list.
  std::vector<const Component*> bodies;
  for (const auto& c : model.components())
    if (c->kinetic_energy_storage()) bodies.push_back(c.get());
  std::vector<KineticMeter> meters;
  for (const Component* body : bodies) {
    using Motion = KineticWorkMeter::Motion;
    const Component::KineticEnergyStorage storage = *body->kinetic_energy_storage();
    const bool rotary = body->port(storage.speed.index).kind == PortKind::Rotary;
    std::string local = body->name().substr(body->name().find('.') + 1);  // without the model's name
    std::replace(local.begin(), local.end(), '.', '_');
    const int body_inertia = body->param_base() + storage.inertia.local;
    auto& k = model.add<KineticWorkMeter>("e_kinetic_" + local, rotary ? Motion::Rotary : Motion::Translational,
                                          model.parameters().value(body_inertia));
    if (rotary)
      model.connect(k.flange, RotaryPort{storage.speed});
    else
      model.connect(k.road, TranslationalPort{storage.speed});
    meters.push_back({body_inertia, k.param_base() + k.inertia().local, unknown_name(k.E)});
  }
  return meters;
}

void copy_inertias_into_meters(ParameterSet& parameters, const std::vector<KineticMeter>& meters) {
  for (const KineticMeter& k : meters) parameters.set(k.meter_inertia, parameters.value(k.body_inertia));
}

}  // namespace edrive::vehicle
