// IDAS's absolute tolerance per unknown from TransientOptions: atol * nominal, overridden per unit
// (unit_absolute_tolerances) and then per name (absolute_tolerances).
#pragma once

#include <vector>

#include "lib/model.h"
#include "solver/transient_solver.h"

namespace edrive {

// One tolerance per unknown, in the unknown's own unit. Throws ModelError for a tolerance that is not
// positive and finite, or a name the model has no unknown of.
std::vector<double> absolute_tolerances(const Model& model, const TransientOptions& options);

}  // namespace edrive
