// IDAS's absolute tolerance per unknown from TransientOptions: atol * nominal, overridden per unit
// (unit_absolute_tolerances) and then per name (absolute_tolerances).
#pragma once

#include <vector>

#include "lib/model.h"
#include "solver/transient_solver.h"

namespace edrive {

// One tolerance per unknown, in the unknown's own unit. Throws ModelError for a tolerance that is not
// positive and finite, or a name the model has no unknown or quadrature of.
std::vector<double> absolute_tolerances(const Model& model, const TransientOptions& options);
// The same rules for the model's quadratures (Model::quadratures(): the energy meters IDAS integrates outside
// the DAE), for IDAQuadSVtolerances.
std::vector<double> quadrature_absolute_tolerances(const Model& model, const TransientOptions& options);

}  // namespace edrive
