#include "models/vehicle/stored_energy.h"

#include "models/vehicle/handle_names.h"

namespace edrive::vehicle {

StoredEnergy::StoredEnergy(const Model& model, const std::vector<const SideShaft*>& springs) : model_(&model) {
  for (const auto& c : model.components())
    if (const auto storage = c->kinetic_energy_storage()) {
      const auto [col, f] = model.across(across_name(storage->speed));
      kinetic_.push_back({col, f, c->param_base() + storage->inertia.local});
    }
  for (const SideShaft* s : springs)
    spring_.push_back({model.index_of(unknown_name(*s, s->phi)), 1.0, s->param_base() + s->stiffness().local});
}

double StoredEnergy::sum(const std::vector<QuadraticTerm>& terms, const double* y) const {
  double E = 0.0;
  for (const auto& q : terms) {
    const double x = q.factor * y[q.column];
    E += 0.5 * model_->parameters().value(q.parameter) * x * x;
  }
  return E;
}

}  // namespace edrive::vehicle
