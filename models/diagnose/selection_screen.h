// Stage 2 of the diagnosis (diagnosis.md step 2): every effect alone against the nominal model. Its weighted
// least-squares beta = (a . z) / (a . a) with the standard error 1 / |a| inflated by the Birge ratio of the
// one-effect fit, the explained share of chi^2, the cross-validated error and CV-MAPE, delta-BIC, plausibility
// and the smallest detectable |beta| = sqrt(detectable_chi2 / (a . a)). Ranked by cross-validated error;
// effects without a signature on these points come last with rank 0.
#pragma once

#include <vector>

#include "models/diagnose/selection_context.h"

namespace edrive::diagnose {

std::vector<EffectScreen> screen_effects(const SelectionContext& ctx);

}  // namespace edrive::diagnose
