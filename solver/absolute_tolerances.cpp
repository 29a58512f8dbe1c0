#include "solver/absolute_tolerances.h"

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "lib/error.h"

namespace edrive {

namespace {

int unknown_index(const Model& model, const std::string& name) {
  const auto& us = model.unknowns();
  for (std::size_t i = 0; i < us.size(); ++i)
    if (us[i].name == name) return static_cast<int>(i);
  throw ModelError(fmt::format("absolute tolerance for '{}': model '{}' has no such unknown", name, model.name()));
}

}  // namespace

std::vector<double> absolute_tolerances(const Model& model, const TransientOptions& options) {
  const auto& us = model.unknowns();
  std::vector<double> atol(us.size());
  for (std::size_t i = 0; i < us.size(); ++i) atol[i] = options.atol * us[i].nominal;
  for (const auto& [unit, tol] : options.unit_absolute_tolerances) {
    if (!(tol > 0.0) || !std::isfinite(tol))
      throw ModelError(fmt::format("absolute tolerance for unit '{}' must be positive and finite, got {}", unit, tol));
    for (std::size_t i = 0; i < us.size(); ++i)
      if (us[i].unit == unit) atol[i] = tol;
  }
  for (const auto& [name, tol] : options.absolute_tolerances) {
    const int i = unknown_index(model, name);
    if (!(tol > 0.0) || !std::isfinite(tol))
      throw ModelError(fmt::format("absolute tolerance for '{}' must be positive and finite, got {}", name, tol));
    atol[static_cast<std::size_t>(i)] = tol;
  }
  return atol;
}

}  // namespace edrive
