#include "lib/parameter_set.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "lib/effect.h"
#include "lib/error.h"

namespace edrive {

bool Range::contains(double x) const {
  if (!std::isfinite(x)) return false;
  if (lo_open ? !(x > lo) : !(x >= lo)) return false;
  if (hi_open ? !(x < hi) : !(x <= hi)) return false;
  return true;
}

std::string Range::describe() const {
  return fmt::format("{}{}, {}{}", lo_open ? "(" : "[", lo, hi, hi_open ? ")" : "]");
}

int ParameterSet::add(ParameterInfo info, double value) {
  if (by_name_.count(info.name) != 0) {
    throw ModelError(fmt::format("parameter '{}' is declared twice", info.name));
  }
  const int index = static_cast<int>(values_.size());
  by_name_.emplace(info.name, index);
  infos_.push_back(std::move(info));
  values_.push_back(0.0);
  set(index, value);
  return index;
}

void ParameterSet::set(int index, double value) {
  const ParameterInfo& p = infos_.at(static_cast<std::size_t>(index));
  if (!p.range.contains(value)) {
    // The component is everything before the last dot of the parameter's full name.
    // (An effect's beta "<component>.effect.<id>" names its component without the "effect." group.)
    const auto dot = p.effect != nullptr ? p.name.rfind(".effect.") : p.name.rfind('.');
    const std::string component = dot == std::string::npos ? std::string("<model>") : p.name.substr(0, dot);
    const std::string local = dot == std::string::npos ? p.name : p.name.substr(dot + 1);
    throw ModelError(fmt::format("component '{}': parameter '{}' = {} {} is outside its valid range {}", component,
                                 local, value, p.unit, p.range.describe()));
  }
  values_[static_cast<std::size_t>(index)] = value;
}

int ParameterSet::index_of(const std::string& name) const {
  auto it = by_name_.find(name);
  if (it == by_name_.end()) throw ModelError(fmt::format("unknown parameter '{}'", name));
  return it->second;
}

std::vector<int> ParameterSet::effect_sites(const std::string& id) const {
  std::vector<int> out;
  for (std::size_t p = 0; p < infos_.size(); ++p)
    if (infos_[p].effect != nullptr && infos_[p].effect->id == id) out.push_back(static_cast<int>(p));
  return out;
}

std::vector<const EffectDeclaration*> ParameterSet::effects() const {
  std::vector<const EffectDeclaration*> out;
  for (const auto& info : infos_)
    if (info.effect != nullptr && std::find(out.begin(), out.end(), info.effect) == out.end()) out.push_back(info.effect);
  return out;
}

}  // namespace edrive
