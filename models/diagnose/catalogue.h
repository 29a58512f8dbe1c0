// The effects a model can be diagnosed for (diagnosis.md "Catalogue"). Each effect is declared once by the
// component that carries it (lib/effect.h); a model's catalogue is what its components carry, in the order of
// their parameters. An effect that several components carry (every bearing, both meshes) moves them together.
#pragma once

#include <string>
#include <vector>

#include "lib/model.h"
#include "models/diagnose/effect_info.h"

namespace edrive::diagnose {

// The effects of `model` that show in a steady-state loss map (scope LossMap), in model order.
std::vector<EffectInfo> map_effects(const Model& model);
// The declaration of `id` among all linked components; throws InputError listing the ids.
const EffectInfo& catalogue_entry(const std::string& id);

}  // namespace edrive::diagnose
