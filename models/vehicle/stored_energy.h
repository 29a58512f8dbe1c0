// The energy a vehicle stores at a state, each term 1/2 k x^2 at the current parameter values: kinetic, over every
// component that reports Component::kinetic_energy_storage (1/2 J w^2 of inertias and wheels, 1/2 m v^2 of the
// body), summed in component order; spring, 1/2 c phi^2 of the side shafts. For the energy balance's state-based
// change of kinetic energy and the effective mass.
#pragma once

#include <vector>

#include "components/vehicle/side_shaft.h"
#include "lib/model.h"

namespace edrive::vehicle {

class StoredEnergy {
 public:
  StoredEnergy() = default;
  // After assembly: the bodies' speeds and the springs' twists are unknowns of `model` then.
  StoredEnergy(const Model& model, const std::vector<const SideShaft*>& springs);

  double kinetic_J(const double* y) const { return sum(kinetic_, y); }
  double spring_J(const double* y) const { return sum(spring_, y); }

 private:
  // 1/2 k (factor y[column])^2 with k = parameter `parameter` (global index).
  struct QuadraticTerm {
    int column;
    double factor;
    int parameter;
  };
  double sum(const std::vector<QuadraticTerm>& terms, const double* y) const;

  const Model* model_ = nullptr;
  std::vector<QuadraticTerm> kinetic_, spring_;
};

}  // namespace edrive::vehicle
