// Forward parameter sensitivities of a transient run: s_j(t_k) = dy/dp_j at each recorded time t_k (the same
// samples as the Result of the run, t0 included), for each parameter p_j selected with
// TransientSolver::enable_sensitivities(). Header-only container.
//
// Layout: sample k, parameter position j (0 .. num_parameters()-1, in the order given to enable_sensitivities),
// unknown i (0 .. size()-1, the model's unknown order, as Result columns). Units: [unit of y_i] / [unit of p_j].
//
// Not included: the jumps of s at mode events caused by the dependence of the event times on p (s is carried
// through an event continuously for the differential unknowns; the algebraic part is re-made consistent).
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "lib/error.h"

namespace edrive {

struct SensitivityStats {
  long residual_calls = 0;        // calls of the sensitivity residual (each covers all parameters)
  long jacobian_evaluations = 0;  // pairs of Jacobian evaluations (F_y, F_y') made for them (cached per state)
  long error_test_fails = 0;      // IDAS: local error test failures caused by the sensitivities
  long nonlinear_iters = 0;       // IDAS: sensitivity Newton iterations (staggered)
};

class SensitivityResult {
 public:
  SensitivityResult() = default;
  SensitivityResult(std::vector<std::string> unknown_names, std::vector<int> param_indices, std::vector<std::string> param_names)
      : unknowns_(std::move(unknown_names)), indices_(std::move(param_indices)), params_(std::move(param_names)) {}

  bool empty() const { return times_.empty(); }
  std::size_t num_samples() const { return times_.size(); }
  int num_parameters() const { return static_cast<int>(indices_.size()); }
  int size() const { return static_cast<int>(unknowns_.size()); }
  const std::vector<double>& times() const { return times_; }
  // Global parameter indices (Model::parameters()) and full names, by position j.
  const std::vector<int>& parameter_indices() const { return indices_; }
  const std::vector<std::string>& parameter_names() const { return params_; }
  const std::vector<std::string>& unknown_names() const { return unknowns_; }

  // Position j of a parameter given by full name; throws ModelError naming it.
  int parameter_position(const std::string& param_name) const {
    for (std::size_t j = 0; j < params_.size(); ++j)
      if (params_[j] == param_name) return static_cast<int>(j);
    throw ModelError(fmt::format("no sensitivities with respect to parameter '{}' were computed (enabled: {})", param_name,
                                 fmt::join(params_, ", ")));
  }
  int unknown_index(const std::string& unknown_name) const {
    for (std::size_t i = 0; i < unknowns_.size(); ++i)
      if (unknowns_[i] == unknown_name) return static_cast<int>(i);
    throw ModelError(fmt::format("sensitivity result has no unknown '{}'", unknown_name));
  }

  // dy/dp_j at sample k: pointer to size() values.
  const double* at(std::size_t sample, int j) const {
    return data_.data() + (sample * indices_.size() + static_cast<std::size_t>(j)) * unknowns_.size();
  }
  std::vector<double> vector(std::size_t sample, int j) const {
    check_parameter(j);
    if (sample >= times_.size()) throw ModelError(fmt::format("sensitivity result: sample {} out of range ({} samples)", sample, times_.size()));
    const double* p = at(sample, j);
    return std::vector<double>(p, p + unknowns_.size());
  }
  // d y_i / d p_j at sample k.
  double value(std::size_t sample, int j, int unknown) const { return at(sample, j)[unknown]; }
  // d y_i / d p_j over all samples.
  std::vector<double> series(int unknown, int j) const {
    if (unknown < 0 || unknown >= size()) throw ModelError(fmt::format("sensitivity result: unknown index {} out of range (size {})", unknown, size()));
    check_parameter(j);
    std::vector<double> out(times_.size());
    for (std::size_t k = 0; k < times_.size(); ++k) out[k] = value(k, j, unknown);
    return out;
  }
  // By names: an unknown's full name (as a Result column) and a parameter's full name.
  std::vector<double> series(const std::string& unknown_name, const std::string& param_name) const {
    return series(unknown_index(unknown_name), parameter_position(param_name));
  }

  // Used by the solver: appends one sample, `s[j]` points to the size() values of dy/dp_j.
  void append(double t, const double* const* s) {
    times_.push_back(t);
    for (std::size_t j = 0; j < indices_.size(); ++j) data_.insert(data_.end(), s[j], s[j] + unknowns_.size());
  }

  SensitivityStats stats;

 private:
  void check_parameter(int j) const {
    if (j < 0 || j >= num_parameters())
      throw ModelError(fmt::format("sensitivity result: parameter position {} out of range ({} parameters)", j, num_parameters()));
  }

  std::vector<std::string> unknowns_;
  std::vector<int> indices_;
  std::vector<std::string> params_;
  std::vector<double> times_;
  std::vector<double> data_;  // sample x parameter x unknown
};

}  // namespace edrive
