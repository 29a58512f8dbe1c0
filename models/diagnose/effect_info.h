// One catalogued physical effect as the diagnosis sees it: the declaration its component registered
// (lib/effect.h; diagnosis.md "Building blocks" 3-4), beta = 0 the nominal model.
#pragma once

#include "lib/effect.h"

namespace edrive::diagnose {

using EffectInfo = EffectDeclaration;

// beta within [beta_min, beta_max] and with the expected sign.
inline bool in_plausible_range(const EffectInfo& e, double beta) { return beta >= e.beta_min && beta <= e.beta_max; }
inline bool sign_as_expected(const EffectInfo& e, double beta) { return e.expected_sign == 0 || e.expected_sign * beta >= 0.0; }
inline bool plausible(const EffectInfo& e, double beta) { return in_plausible_range(e, beta) && sign_as_expected(e, beta); }

}  // namespace edrive::diagnose
