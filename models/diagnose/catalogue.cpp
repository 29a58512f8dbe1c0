#include "models/diagnose/catalogue.h"

namespace edrive::diagnose {

std::vector<EffectInfo> map_effects(const Model& model) {
  std::vector<EffectInfo> out;
  for (const EffectDeclaration* e : model.parameters().effects())
    if (e->scope == EffectScope::LossMap) out.push_back(*e);
  return out;
}

const EffectInfo& catalogue_entry(const std::string& id) { return EffectCatalogue::instance().at(id); }

}  // namespace edrive::diagnose
