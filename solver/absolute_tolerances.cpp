#include "solver/absolute_tolerances.h"

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "lib/error.h"

namespace edrive {

namespace {

int index_in(const std::vector<UnknownInfo>& list, const std::string& name) {
  for (std::size_t i = 0; i < list.size(); ++i)
    if (list[i].name == name) return static_cast<int>(i);
  return -1;
}

void check_tolerance(double tol, const std::string& what) {
  if (!(tol > 0.0) || !std::isfinite(tol))
    throw ModelError(fmt::format("absolute tolerance for {} must be positive and finite, got {}", what, tol));
}

// atol * nominal, then per unit, then per name, for one list of variables (unknowns or quadratures).
std::vector<double> tolerances_of(const std::vector<UnknownInfo>& list, const TransientOptions& options) {
  std::vector<double> atol(list.size());
  for (std::size_t i = 0; i < list.size(); ++i) atol[i] = options.atol * list[i].nominal;
  for (const auto& [unit, tol] : options.unit_absolute_tolerances) {
    check_tolerance(tol, fmt::format("unit '{}'", unit));
    for (std::size_t i = 0; i < list.size(); ++i)
      if (list[i].unit == unit) atol[i] = tol;
  }
  for (const auto& [name, tol] : options.absolute_tolerances) {
    const int i = index_in(list, name);
    if (i < 0) continue;
    check_tolerance(tol, fmt::format("'{}'", name));
    atol[static_cast<std::size_t>(i)] = tol;
  }
  return atol;
}

}  // namespace

std::vector<double> absolute_tolerances(const Model& model, const TransientOptions& options) {
  for (const auto& [name, tol] : options.absolute_tolerances)
    if (index_in(model.unknowns(), name) < 0 && index_in(model.quadratures(), name) < 0)
      throw ModelError(fmt::format("absolute tolerance for '{}': model '{}' has no such unknown", name, model.name()));
  return tolerances_of(model.unknowns(), options);
}

std::vector<double> quadrature_absolute_tolerances(const Model& model, const TransientOptions& options) {
  return tolerances_of(model.quadratures(), options);
}

}  // namespace edrive
