// The consistency checks of a diagnosis input (sizes, positive sigma and measured loss, finite values, a
// well-formed catalogue and options), run before any stage so that no stage has to guard against them.
#pragma once

#include "models/diagnose/effect_selection.h"

namespace edrive::diagnose {

// Throws edrive::InputError naming the first inconsistent point, effect or option.
void validate_diagnosis_input(const Input& in);

}  // namespace edrive::diagnose
