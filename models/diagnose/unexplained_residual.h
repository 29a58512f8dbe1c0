// Stage 6 of the diagnosis (diagnosis.md step 6): is anything left that no catalogued effect explains? Yes
// when reduced chi^2 stays above its band after the selection, or when the best remaining candidate gains less
// than the gate while the remaining residual is structured (its region scores above o.structured_score with
// permutation p < o.region_alpha). Then the region is reported and two empirical laws are fitted to the
// remaining residual, only to quantify what is learnable.
#pragma once

#include "models/diagnose/selection_context.h"
#include "models/diagnose/selection_refit.h"
#include "models/diagnose/selection_steps.h"

namespace edrive::diagnose {

Unexplained find_unexplained(const SelectionContext& ctx, const SelectionOutcome& selection, const RefitOutcome& refit);

}  // namespace edrive::diagnose
