#include <algorithm>

#include <fmt/format.h>

#include "lib/effect.h"
#include "lib/error.h"

namespace edrive {

EffectCatalogue& EffectCatalogue::instance() {
  static EffectCatalogue catalogue;
  return catalogue;
}

const EffectDeclaration& EffectCatalogue::declare(EffectDeclaration d) {
  if (find(d.id) != nullptr) throw ModelError(fmt::format("effect '{}' is declared twice", d.id));
  entries_.push_back(std::move(d));
  return entries_.back();
}

const EffectDeclaration* EffectCatalogue::find(const std::string& id) const {
  for (const auto& e : entries_)
    if (e.id == id) return &e;
  return nullptr;
}

const EffectDeclaration& EffectCatalogue::at(const std::string& id) const {
  if (const auto* e = find(id)) return *e;
  std::string known;
  for (const auto& k : ids()) known += (known.empty() ? "" : ", ") + k;
  throw InputError(fmt::format("unknown effect '{}' (the catalogue has: {})", id, known));
}

std::vector<std::string> EffectCatalogue::ids() const {
  std::vector<std::string> out;
  for (const auto& e : entries_) out.push_back(e.id);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace edrive
