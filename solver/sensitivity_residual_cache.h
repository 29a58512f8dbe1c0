// The pieces of the exact forward-sensitivity residual F_y s_j + F_y' s_j' + dF/dp_j, cached per state.
// IDAS asks for all Ns residuals in one call, and in the staggered corrector several times at the same
// (t, y, y'), so F_y, F_y' (CSC data on the fixed Jacobian pattern) and dF/dp_j are evaluated once per state.
// IDAS's own parameter array p is not used (IDASetSensParams gets p = NULL): our residual derivative is exact
// from dual numbers, there is no difference quotient that would perturb p. The model reads its parameters
// from its ParameterSet; pbar only scales the sensitivity tolerances (see SensitivityOptions).
#pragma once

#include <vector>

#include "lib/model.h"

namespace edrive {

class SensitivityResidualCache {
 public:
  SensitivityResidualCache() = default;
  // Evaluates in `ws`, the run's workspace (it must outlive the cache).
  SensitivityResidualCache(const Model& model, Workspace& ws, std::vector<int> params);

  // Evaluates F_y, F_y' and dF/dp_j at (t, y, y') unless they are cached for exactly that state.
  void update(double t, const double* y, const double* yp);
  // resS_j = F_y s_j + F_y' s_j' + dF/dp_j at the cached state into `r` (size n); false if not finite.
  bool residual(int j, const double* s, const double* sp, double* r) const;
  // The Jacobian depends on the modes: forget the cached state at a restart.
  void invalidate() { valid_ = false; }

  long calls = 0;        // sensitivity residual calls (each covers all parameters)
  long evaluations = 0;  // pairs of Jacobian evaluations made for them

 private:
  // F_y' = (J(cj = c) - J(cj = 0)) / c. A large power of two keeps the cancellation against F_y small where
  // both are non-zero in one entry (relative error ~ eps (1 + |F_y| / (c |F_y'|))); division by 2^k is exact.
  static constexpr double kCj = 1048576.0;  // 2^20

  bool cached_at(double t, const double* y, const double* yp) const;

  const Model* model_ = nullptr;
  Workspace* ws_ = nullptr;
  std::vector<int> params_;  // global parameter indices
  std::size_t n_ = 0;
  bool valid_ = false;
  double t_ = 0.0;
  std::vector<double> y_, yp_;    // state of the cached values
  std::vector<double> Fy_, Fyp_;  // CSC data (jacobian_pattern())
  std::vector<double> Fp_;        // Ns x n, dF/dp_j
};

}  // namespace edrive
